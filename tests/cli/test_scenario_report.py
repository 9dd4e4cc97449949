"""scenario_report.py on synthetic runner output: the report figures for a good run, and one
clear stderr line with exit status 2 (no traceback) for each kind of bad input."""
import json
import math
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

SCRIPT = Path(__file__).resolve().parents[2] / "src/veer_cli/scripts/scenario_report.py"
HEADER = "t,x,y,yaw,x_est,y_est,yaw_est,v_cmd,w_cmd,v,w"


def wall(x0, y0, x1, y1):
    """An axis-aligned wall as a polygon."""
    return {"type": "polygon", "points": [[x0, y0], [x1, y0], [x1, y1], [x0, y1]]}


def write_scenario(out):
    """Write trajectory.csv, result.json and world.json of a 10 x 6 m run into `out`.

    The robot drives 6 s straight along y = 1, turns left through 90 degrees and drives on
    up to the goal; the estimate drifts slowly away from the ground truth.
    """
    out = Path(out)
    world = {
        "name": "synthetic_corridor",
        "bounds": {"xmin": 0, "ymin": 0, "xmax": 10, "ymax": 6},
        "static_obstacles": [
            wall(0, 0, 10, 0.1), wall(0, 5.9, 10, 6), wall(0, 0, 0.1, 6), wall(9.9, 0, 10, 6),
            {"type": "circle", "x": 4.0, "y": 2.2, "radius": 0.5},
            {"type": "polygon", "points": [[7.6, 1.4], [8.8, 1.4], [8.8, 2.4], [8.0, 3.0]]},
        ],
        "dynamic_obstacles": [{
            "type": "rectangle", "width": 0.6, "height": 0.4,
            "track": [[round(0.1 * k, 1), 9.0 - 0.05 * k, 3.8] for k in range(121)],
        }],
        "start": {"x": 1.0, "y": 1.0, "yaw": 0.0},
        "goal": {"x": 6.3, "y": 5.0, "yaw": math.pi / 2, "xy_tolerance": 0.3},
        "footprint": [[0.25, 0.0], [0.15, 0.2], [-0.2, 0.2], [-0.2, -0.2], [0.15, -0.2]],
        "collision": None,
    }
    rows, x, y, yaw, dt = [], 1.0, 1.0, 0.0, 0.05
    for k in range(241):  # 12 s at 20 Hz
        t = k * dt
        v, w = min(0.8, 0.4 * t), (0.6 if 6.0 <= t < 8.6 else 0.0)
        drift = 0.004 * t
        wrapped = math.atan2(math.sin(yaw), math.cos(yaw))
        rows.append([t, x, y, wrapped, x + drift, y - drift, wrapped + 0.2 * drift,
                     v + 0.02, w, v, w])
        x, y, yaw = x + v * math.cos(yaw) * dt, y + v * math.sin(yaw) * dt, yaw + w * dt
    rows[10][9] = "nan"  # a missing actual speed must not break anything
    lines = [HEADER + ",extra"] + [",".join(str(c) for c in r) + ",0" for r in rows]
    (out / "trajectory.csv").write_text("\n".join(lines) + "\n")
    result = {
        "outcome": "succeeded", "time_to_goal_s": 11.9, "path_length_m": 9.1,
        "min_clearance_m": 0.42, "collisions": 0, "mean_speed_mps": 0.71,
        "max_speed_mps": 0.8, "barn_score": 0.734, "seed": 7, "world_name": world["name"],
        "reason": "", "sim_time_s": 12.0, "extra_key": [1, 2],
    }
    (out / "result.json").write_text(json.dumps(result))
    (out / "world.json").write_text(json.dumps(world))


def run(out, *args):
    """Run the script on `out` and return the completed process."""
    return subprocess.run([sys.executable, str(SCRIPT), str(out), *args],
                          capture_output=True, text=True, timeout=120)


class ScenarioReportTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.out = Path(self.tmp.name)
        write_scenario(self.out)

    def tearDown(self):
        self.tmp.cleanup()

    def assert_figures(self):
        png, svg = self.out / "report.png", self.out / "report.svg"
        self.assertTrue(png.is_file() and svg.is_file())
        self.assertEqual(png.read_bytes()[:8], b"\x89PNG\r\n\x1a\n")
        self.assertGreater(png.stat().st_size, 10000)
        self.assertIn("<svg", svg.read_text()[:2000])
        self.assertGreater(svg.stat().st_size, 10000)

    def assert_bad_input(self, result, filename):
        self.assertEqual(result.returncode, 2, result.stdout + result.stderr)
        self.assertIn(filename, result.stderr)
        self.assertNotIn("Traceback", result.stderr)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)

    def test_report_written(self):
        result = run(self.out)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertNotIn("Traceback", result.stderr)
        self.assert_figures()

    def test_collision_and_empty_trajectory(self):
        world = json.loads((self.out / "world.json").read_text())
        world["collision"] = {"t": 0.0, "x": 1.2, "y": 1.0, "yaw": 0.0}
        (self.out / "world.json").write_text(json.dumps(world))
        (self.out / "trajectory.csv").write_text(HEADER + "\n")
        result = run(self.out, "--title", "empty run")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assert_figures()

    def test_missing_trajectory(self):
        (self.out / "trajectory.csv").unlink()
        self.assert_bad_input(run(self.out), "trajectory.csv")

    def test_missing_column(self):
        text = (self.out / "trajectory.csv").read_text().replace(HEADER, HEADER[:-2] + ",q", 1)
        (self.out / "trajectory.csv").write_text(text)
        result = run(self.out)
        self.assert_bad_input(result, "trajectory.csv")
        self.assertIn("'w'", result.stderr)

    def test_result_not_json(self):
        (self.out / "result.json").write_text("{outcome: succeeded")
        self.assert_bad_input(run(self.out), "result.json")


if __name__ == "__main__":
    unittest.main()
