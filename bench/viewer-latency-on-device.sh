#!/bin/bash
# The viewer latency benchmark on the GPU machine lent by the `device` tool,
# which has no display: sdfview --offscreen (the same compile and render
# path, without a swapchain). First, here:
#   bash bench/build-for-device.sh      # .device/bin/sdfview and .device/lib
#   build/bench/sdfc-bench --write-scenes --scenes grid10,grid100,grid1000 --out .device/lat
# Then there, as the tool's command (carry .gl and .device):
#   bash bench/viewer-latency-on-device.sh
# $OUT gets results.tar (per preview setting gridN.latency.json and
# gridN.txt; smoke.log, a validated screenshot run; gpu.txt) and summary.txt
# (the tables), as the tool returns at most 8 files.
set -u
cd "$(dirname "$0")/.."
. tools/device-env.sh
export __GL_SHADER_DISK_CACHE=0  # every pipeline built afresh, as after an edit
OUT=${OUT:-/tmp/viewer-latency-out}
RES=/tmp/viewer-latency-res
mkdir -p "$OUT" "$RES"
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader > "$RES/gpu.txt" 2>&1
echo "== validated smoke run" | tee "$RES/smoke.log"
.device/bin/sdfview examples/showcase.sdf --offscreen --device "${DEVICE:-gpu}" --validation --size 512x512 \
  --screenshot "$RES/showcase.png" >> "$RES/smoke.log" 2>&1
echo "exit status: $?" >> "$RES/smoke.log"
# Packed after every run: a call stopped at its time limit still returns what was measured.
pack() {
  tar -C "$RES" -cf "$OUT/results.tar" .
  { cat "$RES/gpu.txt" "$RES/smoke.log"; for f in "$RES"/preview-*/grid*.txt; do echo "== $f"; cat "$f"; done; } \
    > "$OUT/summary.txt" 2>/dev/null
}
pack
for preview in ${PREVIEWS:-on off}; do
  work=/tmp/lat-$preview
  mkdir -p "$work"
  cp -r .device/lat/scenes "$work/"
  edits=${EDITS:-50}
  [ "$preview" = off ] && edits=${EDITS_OFF:-$edits}
  SDFVIEW=.device/bin/sdfview timeout "${RUN_TIMEOUT:-200}" bash bench/viewer-latency.sh "$work" --edits "$edits" --size "${SIZE:-512x512}" \
    --counts "${COUNTS:-10 100 1000}" --offscreen --device "${DEVICE:-gpu}" --preview "$preview" > "$RES/run-$preview.log" 2>&1
  echo "preview $preview: exit status $?" >> "$RES/run-$preview.log"
  mkdir -p "$RES/preview-$preview"
  cp "$work"/grid*.latency.json "$work"/grid*.txt "$RES/preview-$preview/" 2>/dev/null
  pack
done
cat "$OUT/summary.txt"
