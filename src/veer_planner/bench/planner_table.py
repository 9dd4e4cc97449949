#!/usr/bin/env python3
"""Prints the Markdown table of docs/planner.md from veer_planner_bench JSON files.

    planner_table.py RESULT.json [RESULT.json ...]

One row per map and planner: hybrid, astar, then OMPL's planners.
"""
import json
import os
import sys


ORDER = ["hybrid", "astar", "rrtconnect", "rrtstar", "informed_rrtstar", "prmstar",
         "lazyprmstar", "bitstar", "abitstar"]


def rank(planner):
    return ORDER.index(planner) if planner in ORDER else len(ORDER)


def fmt(value, spec):
    return "-" if value is None else format(value, spec)


def main(paths):
    print("| map | planner | queries | success | median ratio | p95 ratio "
          "| median time (ms) | p95 time (ms) |")
    print("| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |")
    for path in paths:
        with open(path) as f:
            run = json.load(f)
        name = os.path.basename(run["map"])
        for planner in sorted(run["planners"], key=rank):
            s = run["planners"][planner]
            ms = lambda v: None if v is None else 1000.0 * v
            print(f"| {name} | {planner} | {s['queries']} | {100.0 * s['success_rate']:.1f} % "
                  f"| {fmt(s['median_ratio'], '.4f')} | {fmt(s['p95_ratio'], '.4f')} "
                  f"| {fmt(ms(s['median_time_s']), '.2f')} | {fmt(ms(s['p95_time_s']), '.2f')} |")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
