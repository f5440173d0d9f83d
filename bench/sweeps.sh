#!/bin/bash
# The sweeps behind the presets and grammar/reference.md's measured effects:
# for each scene, one sweep per group of knobs (the march, the step cap, the
# normals, the lighting, the presets), each into OUT/<scene>/<group>/, then
# one plot per group over all scenes (OUT/<group>.png) and OUT/summary.txt.
#   bench/sweeps.sh OUT [sdfc-bench sweep flags, e.g. --device cpu --size 256x256]
# Env: SDFC_BENCH (default build/bench/sdfc-bench), SCENES (default: the seed's
# figure-3 and blend examples, the distortions example and a 64-object grid),
# SWEEP_GROUPS (default all: "presets march normals steps lighting precision") to rerun some;
# the summary and plots cover every group whose results are in OUT.
set -u
cd "$(dirname "$0")/.."
out=$1
shift
bench=${SDFC_BENCH:-build/bench/sdfc-bench}
mkdir -p "$out/scenes"
"$bench" --write-scenes --scenes grid64 --out "$out" > /dev/null || exit 1
scenes=${SCENES:-"examples/phong_shadows.sdf examples/blends.sdf examples/distortions.sdf $out/scenes/grid64.sdf"}
declare -A groups=(
  [march]="--epsilon 1e-2,1e-3,1e-4 --epsilon-pixels 0,0.5,2 --omega 1,1.5"
  [steps]="--max-steps 64,128,256,512"
  [normals]="--normals central,forward,tetrahedral,analytic"
  [lighting]="--shadows hard,soft --ambient-occlusion 0,5"
  [presets]="--quality draft,balanced,exact"
  [precision]="--precision fp32,fp16 --normals central,analytic"
)
all_groups="presets march normals steps lighting precision"
order=${SWEEP_GROUPS:-$all_groups}
status=0
for scene in $scenes; do
  name=$(basename "$scene" .sdf)
  mkdir -p "$out/$name"
  for group in $order; do
    echo "== $name: $group (${groups[$group]})" >&2
    # shellcheck disable=SC2086
    "$bench" sweep "$scene" --out "$out/$name/$group" ${groups[$group]} "$@" > "$out/$name/$group.txt" 2> "$out/$name/$group.log" ||
      status=1
    tail -n +1 "$out/$name/$group.txt" | sed -n '/^  #/,$p' >&2
  done
done
# The presets on every bundled example (the `balanced` target: depth error
# within half a pixel footprint at p99 and nothing visibly wrong, everywhere).
if [ "${EXAMPLES:-1}" = 1 ]; then
  for scene in examples/*.sdf; do
    name=$(basename "$scene" .sdf)
    mkdir -p "$out/examples"
    "$bench" sweep "$scene" --out "$out/examples/$name" ${groups[presets]} "$@" > "$out/examples/$name.txt" \
      2> "$out/examples/$name.log" || status=1
  done
fi
{
  if [ "${EXAMPLES:-1}" = 1 ]; then
    echo "== every example: presets"
    for f in "$out"/examples/*.txt; do
      echo "-- $(basename "$f" .txt)"
      sed -n '/^  [0-9]/p' "$f"
    done
  fi
  for group in $all_groups; do
    for scene in $scenes; do
      name=$(basename "$scene" .sdf)
      [ -f "$out/$name/$group.txt" ] || continue
      echo "== $name: $group"
      sed -n '/^device/p;/^  #/,/^\*/p' "$out/$name/$group.txt" 2>/dev/null
    done
  done
} > "$out/summary.txt"
if /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
  for group in $all_groups; do
    jsons=""
    for scene in $scenes; do
      json="$out/$(basename "$scene" .sdf)/$group/sweep.json"
      [ -f "$json" ] && jsons="$jsons $json"
    done
    # shellcheck disable=SC2086
    [ -n "$jsons" ] && { /usr/bin/python3 bench/plot-sweep.py $jsons --out "$out/$group.png" || status=1; }
  done
fi
exit $status
