#!/usr/bin/env python3
"""The stack on its own map: each world run with SLAM (no map given), then with AMCL on the
map that SLAM run saved (scenario_amcl_slam_map.launch.yaml), then with fake localization
(scenario_nav.launch.yaml), one `veer scenario run` at a time; prints the markdown table of
docs/slam.md (outcome, time to goal, localization error against ground truth).

    scripts/slam_scenario_table.py --data ../shared/data --out runs/slam_scenarios

`veer` must be on PATH (source install/setup.bash). Runs are niced (nice -n 10).
"""
import argparse
import json
import os
import subprocess
import sys

# (label, world relative to --data, parameter files relative to the repository)
WORLDS = [
    ("paper case 1", "scenarios/paper_case1.yaml", ["params/robot_paper.yaml", "params/paper_case1.yaml"]),
    ("paper case 2", "scenarios/paper_case2.yaml", ["params/robot_paper.yaml", "params/paper_case2.yaml"]),
    ("paper case 3", "scenarios/paper_case3.yaml", ["params/robot_paper.yaml", "params/paper_case3.yaml"]),
    ("barn_000", "barn/barn_000.yaml", ["params/robot_barn.yaml"]),
    ("barn_012", "barn/barn_012.yaml", ["params/robot_barn.yaml"]),
    ("barn_024", "barn/barn_024.yaml", ["params/robot_barn.yaml"]),
]

STACKS = [
    ("SLAM", "slam", "launch-scripts/scenario_slam.launch.yaml"),
    ("AMCL on SLAM's map", "amcl_slam_map", "launch-scripts/scenario_amcl_slam_map.launch.yaml"),
    ("fake localization", "fake", "launch-scripts/scenario_nav.launch.yaml"),
]


def run(world, params, stack, out):
    cmd = ["nice", "-n", "10", "veer", "scenario", "run", world, "--params", *params,
           "--stack", stack, "--out", out, "--quiet", "--no-report"]
    print(" ".join(cmd), file=sys.stderr)
    rc = subprocess.run(cmd).returncode
    result = os.path.join(out, "result.json")
    if rc not in (0, 3) or not os.path.exists(result):
        sys.exit(f"slam_scenario_table: {world}: veer scenario run failed (exit status {rc})")
    with open(result) as f:
        return json.load(f)


def metres(v):
    return "n/a" if v is None else f"{v:.3f} m"


def radians(v):
    return "n/a" if v is None else f"{v:.3f} rad"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", required=True, help="the folder holding scenarios/ and barn/")
    ap.add_argument("--out", required=True, help="one folder per world and stack goes here")
    a = ap.parse_args()
    rows = []
    for label, world, params in WORLDS:
        world_path = os.path.join(a.data, world)
        if not os.path.exists(world_path):
            sys.exit(f"slam_scenario_table: {world_path}: no such world")
        name = os.path.splitext(os.path.basename(world))[0]
        slam_out = None
        for stack_label, key, stack in STACKS:
            out = os.path.join(a.out, f"{key}_{name}")
            extra = []
            if key == "amcl_slam_map":
                map_params = os.path.join(slam_out, "map_params.yaml")
                if not os.path.exists(map_params):
                    sys.exit(f"slam_scenario_table: {map_params}: the SLAM run saved no map")
                extra = [map_params]
            r = run(world_path, params + extra, stack, out)
            if key == "slam":
                slam_out = out
            time = r.get("time_to_goal_s")
            outcome = r["outcome"] + (f", {time:.1f} s" if r["outcome"] == "succeeded" and time else "")
            rows.append((label, stack_label, outcome, metres(r.get("localization_rmse_m")),
                         metres(r.get("localization_max_m")), radians(r.get("localization_rmse_yaw_rad"))))
    print("| world | localization | outcome, time to goal | position RMS | position max | heading RMS |")
    print("| --- | --- | --- | ---: | ---: | ---: |")
    for row in rows:
        print("| " + " | ".join(row) + " |")


if __name__ == "__main__":
    main()
