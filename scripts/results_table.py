#!/usr/bin/env python3
"""Writes the Markdown tables of docs/results.md from `veer scenario suite` summary files.

Each row is a label and a summary.json (a suite run, with --seeds or without), and, for the
moving-obstacle sets, the oracle run of the same worlds and seeds beside it:

    /usr/bin/python3 scripts/results_table.py \\
        "moving_solid=runs/solid/summary.json:runs/solid_oracle/summary.json" \\
        "BARN=runs/barn/summary.json"

prints one table: runs, success and collision rates with their 95 % (Wilson) intervals,
collisions while the robot drove towards what it hit faster than 0.1 m/s, the runs in which
the safety layer acted, the mean time of the successes and the mean BARN score, and, where
an oracle summary is given, the oracle's success rate and the tracked run's share of it.
"""
import json
import sys


def pct(x):
    return f"{100.0 * x:.1f} %"


def interval(pair):
    return f"[{100.0 * pair[0]:.1f}, {100.0 * pair[1]:.1f}]"


def load(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def row(label, summary, oracle):
    s = summary
    cells = [
        label,
        str(s["runs"]),
        f"{pct(s['success_rate'])} {interval(s['success_rate_95'])}",
        f"{pct(s['collision_rate'])} {interval(s['collision_rate_95'])}",
        str(s.get("collisions_approaching", "")),
        str(s.get("safety_layer_runs", "")),
        "" if s.get("mean_time_s") is None else f"{s['mean_time_s']:.1f}",
        "" if s.get("mean_barn_score") is None else f"{s['mean_barn_score']:.3f}",
    ]
    if oracle is None:
        cells += ["", ""]
    else:
        share = s["success_rate"] / oracle["success_rate"] if oracle["success_rate"] > 0 else 0.0
        cells += [f"{pct(oracle['success_rate'])} ({oracle['collided']} coll.)", pct(share)]
    return "| " + " | ".join(cells) + " |"


def main(argv):
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    print("| set | runs | success [95 %] | collisions [95 %] | approaching | safety layer acted "
          "(runs) | mean time (s) | BARN score | oracle success | of the oracle |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for arg in argv[1:]:
        if "=" not in arg:
            print(f"results_table: '{arg}' is not LABEL=SUMMARY[:ORACLE_SUMMARY]", file=sys.stderr)
            return 2
        label, files = arg.split("=", 1)
        parts = files.split(":")
        try:
            summary = load(parts[0])
            oracle = load(parts[1]) if len(parts) > 1 and parts[1] else None
        except (OSError, ValueError) as e:
            print(f"results_table: {label}: {e}", file=sys.stderr)
            return 1
        print(row(label, summary, oracle))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
