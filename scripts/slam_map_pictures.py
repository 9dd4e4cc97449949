#!/usr/bin/python3
"""Puts each log's SLAM map (a `veer slam replay` run's map.png: the map, the corrected
trajectory in blue, the estimate in red) beside the picture that ships with the log
(LOG-corrected.png) in one small png a log, for docs/slam.md.

    scripts/slam_map_pictures.py --runs runs/slam --data ../shared/data/carmen --out docs/images/slam

RUNS/LOG/map.png and RUNS/LOG/error.json come from scripts/slam_logs_table.py (or
`veer slam replay DATA/LOG-corrected.log.gz --out RUNS/LOG`). Needs matplotlib (Debian's
python3-matplotlib).
"""
import argparse
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

LOGS = ["intel", "aces", "acapulco", "belgioioso", "edmonton", "infinite-corridor"]
MAX_BYTES = 200 * 1024


def picture(runs, data, out, name):
    ours = os.path.join(runs, name, "map.png")
    theirs = os.path.join(data, f"{name}-corrected.png")
    for path in (ours, theirs):
        if not os.path.exists(path):
            sys.exit(f"slam_map_pictures: {path}: no such picture")
    with open(os.path.join(runs, name, "error.json")) as f:
        ate = json.load(f)["ate_rmse_m"]
    target = os.path.join(out, f"{name}.png")
    # Smaller until the file fits.
    for dpi in (110, 90, 75, 60, 50):
        fig, axes = plt.subplots(1, 2, figsize=(9, 4.5))
        for ax, path, title in ((axes[0], ours, f"veer_slam, ATE {ate:.3f} m (red: estimate, blue: corrected)"),
                                (axes[1], theirs, "the picture shipped with the log")):
            ax.imshow(mpimg.imread(path), interpolation="antialiased")
            ax.set_title(title, fontsize=8)
            ax.axis("off")
        fig.suptitle(name, fontsize=10)
        fig.tight_layout()
        fig.savefig(target, dpi=dpi)
        plt.close(fig)
        if os.path.getsize(target) <= MAX_BYTES:
            return target, os.path.getsize(target)
    sys.exit(f"slam_map_pictures: {target}: over {MAX_BYTES} bytes even at {dpi} dpi")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", required=True, help="the folder of the replays' LOG/ folders")
    ap.add_argument("--data", required=True, help="the folder of LOG-corrected.png")
    ap.add_argument("--out", required=True, help="where LOG.png goes")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    for name in LOGS:
        target, size = picture(a.runs, a.data, a.out, name)
        print(f"{target}: {size} bytes")


if __name__ == "__main__":
    main()
