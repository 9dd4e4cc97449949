#!/usr/bin/env python3
"""Plots `veer bench pubsub --out results.json` as docs/images/pubsub_latency.png.

Usage: /usr/bin/python3 docs/plots/plot_pubsub.py results.json docs/images/pubsub_latency.png
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(src, dst):
    rows = [r for r in json.load(open(src)) if r["phase"] == "latency"]
    groups = []
    for r in rows:
        key = (r["transport"], r["type"])
        if key not in groups:
            groups.append(key)
    fig, ax = plt.subplots(figsize=(8, 4))
    width = 0.38
    for i, impl in enumerate(["plain", "veer"]):
        med = [next(r["median_us"] for r in rows if (r["transport"], r["type"]) == g
                    and r["impl"] == impl) for g in groups]
        p99 = [next(r["p99_us"] for r in rows if (r["transport"], r["type"]) == g
                    and r["impl"] == impl) for g in groups]
        xs = [k + (i - 0.5) * width for k in range(len(groups))]
        label = "plain Fast DDS pair" if impl == "plain" else "Veer runtime"
        ax.bar(xs, med, width, label=label + " (median)", color="#999999" if impl == "plain"
               else "#2a7ab0")
        ax.scatter(xs, p99, marker="_", s=300, color="black",
                   label="p99" if impl == "veer" else None)
    ax.set_xticks(range(len(groups)))
    ax.set_xticklabels(["%s\n%s" % (t, "LaserScan 1440" if ty == "scan" else "Twist")
                        for t, ty in groups])
    ax.set_ylabel("one-way latency (µs)")
    ax.set_yscale("log")
    ax.set_title("veer bench pubsub: one-way latency at 1 kHz (median of 3 rounds)")
    ax.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    fig.savefig(dst, dpi=110)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
