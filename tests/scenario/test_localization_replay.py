"""`veer localization replay` on the first part of the Intel log (issue 7, "Bad input" and
"Real data"): a line that does not parse is reported with its number and the replay goes on,
or stops with --stop-on-error; a map whose image does not match its YAML is an error naming
it; global localization finds the robot on the real scans."""
import gzip
import json
import os
import shutil
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "cli"))
from veer_test_support import REPO, veer  # noqa: E402

INTEL = os.path.join(REPO, "..", "shared", "data", "carmen", "intel-corrected.log.gz")
SCANS = 120  # the first 120 scans: about 60 m of travel through the lab's first rooms
BAD_LINE = "FLASER 3 1.0 2.0\n"  # three beams announced, two given, no pose


class LocalizationReplayTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        if not os.path.exists(INTEL):
            raise unittest.SkipTest("no shared CARMEN logs at " + INTEL)
        cls.tmp = tempfile.TemporaryDirectory(prefix="veer-loc-replay-")
        cls.env = dict(os.environ)
        lines, scans = [], 0
        with gzip.open(INTEL, "rt") as f:
            for line in f:
                lines.append(line)
                scans += line.startswith("FLASER")
                if scans == SCANS:
                    break
        cls.lines = lines
        cls.log = cls.write_log("excerpt.log", lines)
        # The map: the excerpt's scans at its corrected poses (SLAM's tool, --reference-poses).
        proc = veer(["slam", "replay", cls.log, "--reference-poses", "--out",
                     os.path.join(cls.tmp.name, "map")], cls.env, timeout=300)
        if proc.returncode != 0:
            raise RuntimeError("slam replay failed: " + proc.stderr[-2000:])
        cls.map = os.path.join(cls.tmp.name, "map", "map.yaml")

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    @classmethod
    def write_log(cls, name, lines):
        path = os.path.join(cls.tmp.name, name)
        with open(path, "w") as f:
            f.writelines(lines)
        return path

    def replay(self, log, *args, map_yaml=None):
        out = tempfile.mkdtemp(dir=self.tmp.name)
        proc = veer(["localization", "replay", log, "--map", map_yaml or self.map, "--out", out,
                     "--laser-model", "likelihood_field_product"] + list(args),
                    self.env, timeout=300)
        result = None
        if os.path.exists(os.path.join(out, "error.json")):
            with open(os.path.join(out, "error.json")) as f:
                result = json.load(f)
        return proc, result

    def corrupted(self):
        """The excerpt with a bad line after its 40th scan; returns the path and its line number."""
        lines, scans = list(self.lines), 0
        for i, line in enumerate(lines):
            scans += line.startswith("FLASER")
            if scans == 40:
                lines.insert(i + 1, BAD_LINE)
                return self.write_log("corrupted.log", lines), i + 2
        raise AssertionError("the excerpt has fewer than 40 scans")

    def test_the_excerpt_tracks_with_the_error_keys(self):
        proc, r = self.replay(self.log)
        self.assertEqual(proc.returncode, 0, proc.stderr[-2000:])
        for key in ["ate_rmse_m", "rpe_trans_m", "rpe_rot_rad", "scans"]:
            self.assertIn(key, r)
        self.assertEqual(r["scans"], SCANS)
        self.assertLess(r["ate_rmse_m"], 0.15)  # 0.10 m measured (0.097 m over the whole log)
        self.assertEqual(r["localized_from_scan"], 0)
        self.assertEqual(r["lost_updates"], 0, "a tracking filter never judged itself lost")

    def test_a_bad_line_is_reported_with_its_number_and_the_replay_goes_on(self):
        log, number = self.corrupted()
        proc, r = self.replay(log)
        self.assertEqual(proc.returncode, 0, proc.stderr[-2000:])
        self.assertIn("%s:%d:" % (log, number), proc.stderr)
        self.assertIn("FLASER", proc.stderr)
        self.assertEqual(r["parse_issues"], 1)
        self.assertEqual(r["scans"], SCANS, "every good scan is used")
        self.assertLess(r["ate_rmse_m"], 0.15)

    def test_stop_on_error_stops_at_the_bad_line(self):
        log, number = self.corrupted()
        proc, r = self.replay(log, "--stop-on-error")
        self.assertEqual(proc.returncode, 1)
        self.assertIn(":%d:" % number, proc.stderr)
        self.assertIsNone(r, "no result for a replay that stopped")

    def test_a_map_image_that_does_not_match_its_yaml_is_named(self):
        d = tempfile.mkdtemp(dir=self.tmp.name)
        with open(self.map) as f:
            meta = f.read()
        with open(os.path.join(os.path.dirname(self.map), "map.pgm"), "rb") as f:
            image = f.read()
        cases = {
            "truncated": (image[: len(image) // 2], "truncated PGM"),
            "longer": (image + b"\x00" * 100, "100 more bytes follow"),
        }
        for name, (data, reason) in cases.items():
            with open(os.path.join(d, name + ".pgm"), "wb") as f:
                f.write(data)
            yaml_path = os.path.join(d, name + ".yaml")
            with open(yaml_path, "w") as f:
                f.write(meta.replace("image: map.pgm", "image: %s.pgm" % name))
            proc, r = self.replay(self.log, map_yaml=yaml_path)
            self.assertEqual(proc.returncode, 1, name)
            self.assertIn(yaml_path, proc.stderr)
            self.assertIn(name + ".pgm", proc.stderr)
            self.assertIn(reason, proc.stderr)
            self.assertIsNone(r)
        shutil.rmtree(d)

    def test_global_localization_finds_the_robot(self):
        # Spread over the excerpt's map, the filter judges itself lost and draws its random
        # particles from the scan; it must find the robot early and track it from there.
        proc, r = self.replay(self.log, "--global")
        self.assertEqual(proc.returncode, 0, proc.stderr[-2000:])
        self.assertTrue(r["global_start"])
        self.assertGreaterEqual(r["localized_from_scan"], 0, "never found")
        self.assertLess(r["localized_from_scan"], 30)
        self.assertLess(r["localized_rmse_m"], 0.15)
        # Without the lost detection (nav2_amcl's behaviour) it does not find it in the excerpt.
        proc, r = self.replay(self.log, "--global", "--lost-fit", "0")
        self.assertEqual(proc.returncode, 0, proc.stderr[-2000:])
        self.assertTrue(r["localized_from_scan"] < 0 or r["localized_from_scan"] > 30, r)


if __name__ == "__main__":
    unittest.main()
