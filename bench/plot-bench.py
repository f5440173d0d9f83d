#!/usr/bin/python3
"""Plots a benchmark run (sdfc-bench --out DIR): median GPU time against the
number of primitives for the grid* scenes, one line per variant, one panel per
image size, log-log. Writes DIR/gpu_time_vs_primitives.png (or --out FILE).

    bench/plot-bench.py DIR/results.json [--out FILE]

Needs matplotlib (Debian: python3-matplotlib). The GPU machine has no Python:
plot its results.json here after the run comes back."""
import argparse
import json
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("results")
    parser.add_argument("--out")
    args = parser.parse_args()
    with open(args.results) as f:
        doc = json.load(f)
    run = doc["run"]
    rows = [r for r in doc["results"] if r["ok"] and r["grid"] and r["gpu_ms"]["median"] is not None]
    if not rows:
        raise SystemExit("plot-bench: no grid scene with a GPU time in " + args.results)
    sizes = [s for s in run["sizes"] if any(f"{r['width']}x{r['height']}" == s for r in rows)]
    variants = list(dict.fromkeys(r["variant"] for r in rows))
    fig, axes = plt.subplots(1, len(sizes), figsize=(6 * len(sizes), 4.6), squeeze=False)
    for ax, size in zip(axes[0], sizes):
        for variant in variants:
            points = sorted((r["primitives"], r["gpu_ms"]["median"]) for r in rows
                            if r["variant"] == variant and f"{r['width']}x{r['height']}" == size)
            if points:
                ax.plot([p[0] for p in points], [p[1] for p in points], "-o", ms=4, label=variant)
        ax.set_xscale("log", base=2)
        ax.set_yscale("log")
        ax.set_title(size)
        ax.set_xlabel("primitives in the scene")
        ax.set_ylabel("GPU time, ms (median)")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(f"GPU time vs primitives (grid scenes)\n{run['device']} ({run['device_type']}), "
                 f"median of {run['frames']} frames, {run['started_at']}", fontsize=9)
    fig.tight_layout()
    out = args.out or os.path.join(os.path.dirname(os.path.abspath(args.results)), "gpu_time_vs_primitives.png")
    fig.savefig(out, dpi=110)
    print("wrote", out)


if __name__ == "__main__":
    main()
