#!/usr/bin/python3
"""Plots a sweep (sdfc-bench sweep ... --out DIR): GPU time against each error
metric, one point per combination of knobs, the Pareto front of each panel
joined and its points labelled. Writes DIR/sweep.png (or --out FILE).

    bench/plot-sweep.py DIR/sweep.json [more sweep.json ...] [--out FILE]

Several sweeps (scenes) give one row of panels each. Needs matplotlib
(Debian: python3-matplotlib)."""
import argparse
import json
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

METRICS = [
    ("visible_percent", "pixels off by > 8/255 (%)"),
    ("depth_error_p99_px", "depth error p99 (pixel footprints)"),
    ("normal_error_mean_deg", "normal error mean (degrees)"),
    ("hit_mismatch_percent", "hit/miss mismatch (%)"),
]


def pareto_front(points):
    """Indices of the points no other point beats in both coordinates (lower is better)."""
    front = []
    for i, (x, y) in enumerate(points):
        dominated = any(
            (x2 <= x and y2 <= y) and (x2 < x or y2 < y) for j, (x2, y2) in enumerate(points) if j != i
        )
        if not dominated:
            front.append(i)
    return sorted(front, key=lambda i: points[i][0])


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("sweeps", nargs="+")
    parser.add_argument("--out")
    args = parser.parse_args()
    sweeps = []
    for path in args.sweeps:
        with open(path) as f:
            sweeps.append(json.load(f))
    fig, axes = plt.subplots(len(sweeps), len(METRICS), figsize=(5 * len(METRICS), 4.2 * len(sweeps)), squeeze=False)
    for row, sweep in enumerate(sweeps):
        rows = [r for r in sweep["rows"] if "error" not in r and r.get("gpu_ms") is not None]
        scene = os.path.basename(sweep["scene"])
        for col, (key, label) in enumerate(METRICS):
            ax = axes[row][col]
            points = [(r["gpu_ms"], r[key]) for r in rows]
            ax.scatter([p[0] for p in points], [p[1] for p in points], s=14, color="0.6", label="combination")
            front = pareto_front(points)
            ax.plot([points[i][0] for i in front], [points[i][1] for i in front], "-o", color="tab:red", ms=4,
                    label="Pareto front")
            for i in front:
                ax.annotate(rows[i]["knobs"] or "(file)", points[i], fontsize=6, xytext=(3, 3), textcoords="offset points")
            positive = [p[1] for p in points if p[1] > 0]
            if positive and max(positive) / min(positive) > 50:
                ax.set_yscale("symlog", linthresh=min(positive))
            ax.set_xlabel("GPU time, median (ms)")
            ax.set_ylabel(label)
            ax.set_title(f"{scene}: {sweep['device']}, {sweep['size']}", fontsize=8)
            ax.grid(True, alpha=0.3)
            if row == 0 and col == 0:
                ax.legend(fontsize=7)
    fig.tight_layout()
    out = args.out or os.path.join(os.path.dirname(args.sweeps[0]), "sweep.png")
    fig.savefig(out + ".tmp.png", dpi=110)
    os.replace(out + ".tmp.png", out)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
