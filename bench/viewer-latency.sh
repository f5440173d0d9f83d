#!/usr/bin/env bash
# Edit -> frame latency of sdfview. For the bench's grid10, grid100 and
# grid1000 scenes, EDITS saves (default 50), each one changing the first
# sphere's radius (two versions, alternating), saved as editors save (a
# temporary file renamed over the scene); each waits for the specialized
# shader before the next. sdfview's own log times every save to the first
# frame showing it, as the interpreter preview and as the specialized shader.
#
#   bench/viewer-latency.sh OUT [--edits N] [--size WxH] [--counts "10 100 1000"] [sdfview flags...]
#
# Writes OUT/gridN.latency.json (sdfview --latency-json) and OUT/gridN.txt
# (its table), then OUT/viewer_latency.csv and .md over all of them. A window
# needs a display: run under `xvfb-run -a -s "-screen 0 1280x1024x24"` on a
# headless machine, or pass --offscreen (the same compile and render path,
# without the swapchain).
set -euo pipefail
build=${BUILD_DIR:-build}
sdfview=${SDFVIEW:-$build/viewer/sdfview}
bench=${SDFC_BENCH:-$build/bench/sdfc-bench}
out=${1:?usage: bench/viewer-latency.sh OUT [--edits N] [--size WxH] [--counts LIST] [sdfview flags...]}
shift
edits=50
size=512x512
counts="10 100 1000"
extra=()
while [ $# -gt 0 ]; do
  case $1 in
    --edits) edits=$2; shift 2 ;;
    --size) size=$2; shift 2 ;;
    --counts) counts=$2; shift 2 ;;
    *) extra+=("$1"); shift ;;
  esac
done
mkdir -p "$out"
out=$(cd "$out" && pwd)
# The scenes from sdfc-bench, unless OUT/scenes holds them already (a machine
# that carries only sdfview).
scenes=$(for n in $counts; do [ -f "$out/scenes/grid$n.sdf" ] || printf 'grid%s,' "$n"; done)
[ -z "$scenes" ] || "$bench" --write-scenes --scenes "${scenes%,}" --out "$out" >/dev/null

for n in $counts; do
  dir="$out/grid$n"
  mkdir -p "$dir"
  cp "$out/scenes/grid$n.sdf" "$dir/a.sdf"
  sed '0,/^sphere {/s/radius [0-9.]*/radius 0.500/' "$dir/a.sdf" > "$dir/b.sdf"
  cmp -s "$dir/a.sdf" "$dir/b.sdf" && { echo "error: grid$n has no sphere to edit" >&2; exit 1; }
  cp "$dir/a.sdf" "$dir/scene.sdf"
  {
    echo "wait-compile 600"
    for ((i = 0; i < edits; i++)); do
      version=$([ $((i % 2)) -eq 0 ] && echo b || echo a)
      echo "write-file $dir/scene.sdf $dir/$version.sdf"
      echo "wait-compile 600"
      echo "wait-frames 2"
    done
    echo quit
  } > "$dir/script.txt"
  echo "grid$n: $edits saves at $size ..." >&2
  "$sdfview" "$dir/scene.sdf" --size "$size" --script "$dir/script.txt" --latency-json "$out/grid$n.latency.json" \
    "${extra[@]}" | tee "$out/grid$n.txt"
done

if command -v python3 >/dev/null; then
  python3 "$(dirname "$0")/viewer-latency-table.py" "$out" $counts
fi
