#!/usr/bin/env bash
# The long differential run (README, Tests: Differential testing): generated
# scenes FIRST..LAST-1 in every form against the reference, in chunks of 500
# so that a stopped run resumes where it left off (a chunk whose JSON exists
# is not rerun), then one agreement table over every chunk: printed, and
# written to OUT/agreement.json and OUT/agreement.csv. Failing scenes go to
# OUT/failures/ with the command that reproduces each.
#   tools/differential-run.sh                 # seeds 0-10000 into differential-run/
#   tools/differential-run.sh 0-2000 out/     # a shorter one
#   tools/differential-run.sh table out/      # only the table, over the chunks already in out/
# DIFFTEST=path runs that sdfc-difftest binary instead of building one (a
# snapshot, so that rebuilding the tree during a long run changes nothing).
set -euo pipefail
cd "$(dirname "$0")/.."
range=${1:-0-10000}
out=${2:-differential-run}
build=${BUILD_DIR:-build}
first=${range%-*}
last=${range#*-}
chunk=500
difftest=${DIFFTEST:-$build/tests/differential/sdfc-difftest}
[[ -n "${DIFFTEST:-}" || "$range" == table ]] || cmake --build "$build" --target sdfc-difftest >/dev/null
mkdir -p "$out"
[[ "$range" == table ]] && first=0 last=0
for ((a = first; a < last; a += chunk)); do
  b=$((a + chunk < last ? a + chunk : last))
  [[ -s "$out/chunk-$a-$b.json" ]] && continue
  echo "seeds $a-$b" >&2
  "$difftest" --seeds "$a-$b" --out "$out/failures" \
    --json "$out/chunk-$a-$b.json" --csv "$out/chunk-$a-$b.csv" >"$out/chunk-$a-$b.txt" || true
done
python3 - "$out" <<'PY'
import csv, glob, json, os, sys
out = sys.argv[1]
chunks = [json.load(open(f)) for f in sorted(glob.glob(os.path.join(out, "chunk-*.json")))]
total = {"scenes": 0, "failed": 0, "seconds": 0.0, "invalid": 0, "invalid_refused": 0, "forms": {}, "pairs": {}}
sums = ["points", "field_failures", "normals_checked", "normal_failures", "materials_checked", "material_failures", "scenes_failed"]
maxima = ["max_difference", "max_field_error", "max_of_tolerance", "max_image_off_fraction", "max_image_exhausted_fraction"]
for c in chunks:
    for k in ["scenes", "failed", "seconds", "invalid", "invalid_refused"]:
        total[k] += c.get(k, 0)
    for form, r in c.get("forms", {}).items():
        t = total["forms"].setdefault(form, {k: 0 for k in sums + maxima})
        for k in sums: t[k] += r[k]
        # null: not a number (a NaN distance was seen), the worst there is
        for k in maxima: t[k] = max(t[k], float("inf") if r.get(k, 0) is None else r.get(k, 0))
    for pair, d in c.get("pairs", {}).items():
        total["pairs"][pair] = max(total["pairs"].get(pair, 0), float("inf") if d is None else d)
print(f"{total['scenes']} scenes in {total['seconds'] / 60:.0f} min ({len(chunks)} chunks), {total['failed']} failed")
print(f"{'form':<10} {'max|d-ref|':>11} {'beyond nbhd':>12} {'of tol.':>9} {'points off':>11} {'normals off':>16} {'materials off':>18} {'image off':>9} {'no steps':>9}")
for form, t in total["forms"].items():
    print(f"{form:<10} {t['max_difference']:11.3g} {t['max_field_error']:12.3g} {t['max_of_tolerance']:9.3g} "
          f"{t['field_failures']:>5}/{t['points']:<7} {t['normal_failures']:>5}/{t['normals_checked']:<10} "
          f"{t['material_failures']:>5}/{t['materials_checked']:<12} {100 * t['max_image_off_fraction']:8.2f}% {100 * t['max_image_exhausted_fraction']:8.2f}%")
for pair, d in total["pairs"].items():
    print(f"{pair:<22} max |d_a - d_b| {d:.3g}")
json.dump(total, open(os.path.join(out, "agreement.json"), "w"), indent=2)
with open(os.path.join(out, "agreement.csv"), "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["form"] + maxima + sums)
    for form, t in total["forms"].items():
        w.writerow([form] + [t[k] for k in maxima + sums])
PY
