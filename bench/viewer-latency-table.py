#!/usr/bin/env python3
"""The table of bench/viewer-latency.sh: OUT/gridN.latency.json (sdfview
--latency-json) for each N given -> OUT/viewer_latency.csv and .md, printed.

    bench/viewer-latency-table.py OUT 10 100 1000
"""
import json
import sys


def cell(summary):
    return "—" if summary["edits"] == 0 else f"{summary['p50_ms']:.1f} / {summary['p95_ms']:.1f}"


def main():
    out, counts = sys.argv[1], sys.argv[2:]
    rows = []
    for n in counts:
        with open(f"{out}/grid{n}.latency.json") as f:
            j = json.load(f)
        rows.append((n, j["preview"], j["specialized"], j["frames_idle"], j["frames_compiling"]))
    with open(f"{out}/viewer_latency.csv", "w") as f:
        f.write("primitives,edits,preview_p50_ms,preview_p95_ms,specialized_p50_ms,specialized_p95_ms,"
                "frame_idle_p50_ms,frame_compiling_p50_ms,frame_compiling_p95_ms\n")
        for n, p, s, idle, busy in rows:
            f.write(f"{n},{s['edits']},{p['p50_ms']:.1f},{p['p95_ms']:.1f},{s['p50_ms']:.1f},{s['p95_ms']:.1f},"
                    f"{idle['p50_ms']:.1f},{busy['p50_ms']:.1f},{busy['p95_ms']:.1f}\n")
    with open(f"{out}/viewer_latency.md", "w") as f:
        f.write("| primitives | saves | save → preview frame, p50 / p95 ms | save → specialized frame, p50 / p95 ms "
                "| frame ms, idle p50 | frame ms while compiling, p50 / p95 |\n|---|---|---|---|---|---|\n")
        for n, p, s, idle, busy in rows:
            f.write(f"| {n} | {s['edits']} | {cell(p)} | {cell(s)} | {idle['p50_ms']:.1f} "
                    f"| {busy['p50_ms']:.1f} / {busy['p95_ms']:.1f} |\n")
    with open(f"{out}/viewer_latency.md") as f:
        print(f.read())


if __name__ == "__main__":
    main()
