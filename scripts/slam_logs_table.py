#!/usr/bin/env python3
"""`veer slam replay` over the six CARMEN logs, one at a time and niced; prints the markdown
table of docs/slam.md's memory section (ATE, CPU, peak RSS and what global SLAM holds, from
each run's error.json). Arguments after `--` go to every replay.

    scripts/slam_logs_table.py --data ../shared/data/carmen --out runs/slam
    scripts/slam_logs_table.py --data ../shared/data/carmen --out runs/slam_unbounded -- --max-cached-matcher-mb 100000

`veer` must be on PATH (source install/setup.bash).
"""
import argparse
import json
import os
import subprocess
import sys

LOGS = [("Intel", "intel"), ("ACES", "aces"), ("Acapulco", "acapulco"), ("Belgioioso", "belgioioso"),
        ("Edmonton", "edmonton"), ("Infinite Corridor", "infinite-corridor")]


def main():
    argv = sys.argv[1:]
    extra = []
    if "--" in argv:
        extra = argv[argv.index("--") + 1:]
        argv = argv[:argv.index("--")]
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", required=True, help="the folder of LOG-corrected.log.gz")
    ap.add_argument("--out", required=True, help="one folder per log goes here")
    a = ap.parse_args(argv)
    print("| log | ATE RMSE | CPU | peak RSS: SLAM, with the map written | finished submaps | "
          "search grids: at the end, peak (built) | node points |")
    print("| --- | ---: | ---: | ---: | ---: | ---: | ---: |")
    for label, name in LOGS:
        log = os.path.join(a.data, f"{name}-corrected.log.gz")
        if not os.path.exists(log):
            sys.exit(f"slam_logs_table: {log}: no such log")
        out = os.path.join(a.out, name)
        cmd = ["nice", "-n", "10", "veer", "slam", "replay", log, "--out", out, "--quiet", *extra]
        print(" ".join(cmd), file=sys.stderr)
        if subprocess.run(cmd, stdout=subprocess.DEVNULL).returncode != 0:
            sys.exit(f"slam_logs_table: {log}: the replay failed")
        with open(os.path.join(out, "error.json")) as f:
            e = json.load(f)
        m = e["memory_mb"]
        print(f"| {label} | {e['ate_rmse_m']:.3f} m | {e['cpu_seconds']:.1f} s | "
              f"{e['peak_rss_mb_slam']:.0f} MB, {e['peak_rss_mb']:.0f} MB | {m['finished_submaps']:.0f} MB "
              f"({e['submaps']}) | {m['search_grids']:.0f} MB, {m['search_grids_peak']:.0f} MB "
              f"({m['search_grid_builds']}) | {m['node_points']:.1f} MB |", flush=True)


if __name__ == "__main__":
    main()
