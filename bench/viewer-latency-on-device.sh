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
# One tool call runs both this and the sweeps: keep the latency part short.
LATENCY_TIMEOUT=${LATENCY_TIMEOUT:-85}
LATENCY_EDITS=${LATENCY_EDITS:-30}
LATENCY_EDITS_OFF=${LATENCY_EDITS_OFF:-10}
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
  { cat "$RES/gpu.txt" "$RES/smoke.log"; for f in "$RES"/preview-*/grid*.txt; do echo "== $f"; cat "$f"; done;
    cat "$RES/grid64-1080p.txt" "$RES/sweeps/summary.txt" "$RES/sweeps.log"; } \
    > "$OUT/summary.txt" 2>/dev/null
}
pack
# Each latency run within LATENCY_TIMEOUT (the whole call has a limit).
RUN_TIMEOUT=${LATENCY_TIMEOUT:-${RUN_TIMEOUT:-200}}
for preview in ${PREVIEWS:-on off}; do
  work=/tmp/lat-$preview
  mkdir -p "$work"
  cp -r .device/lat/scenes "$work/"
  edits=${LATENCY_EDITS:-${EDITS:-50}}
  [ "$preview" = off ] && edits=${LATENCY_EDITS_OFF:-${EDITS_OFF:-$edits}}
  SDFVIEW=.device/bin/sdfview timeout "${RUN_TIMEOUT:-200}" bash bench/viewer-latency.sh "$work" --edits "$edits" --size "${SIZE:-512x512}" \
    --counts "${COUNTS:-10 100 1000}" --offscreen --device "${DEVICE:-gpu}" --preview "$preview" > "$RES/run-$preview.log" 2>&1
  echo "preview $preview: exit status $?" >> "$RES/run-$preview.log"
  mkdir -p "$RES/preview-$preview"
  cp "$work"/grid*.latency.json "$work"/grid*.txt "$RES/preview-$preview/" 2>/dev/null
  pack
done
# Then the quality sweeps (bench/sweeps.sh; the sdfc-bench beside sdfview in
# .device/bin), within SWEEP_TIMEOUT seconds: each group's table is written
# as it finishes, so a stopped run keeps what it measured. SWEEP_TIMEOUT=0 skips.
if [ "${SWEEP_TIMEOUT:-170}" != 0 ] && [ -x .device/bin/sdfc-bench ]; then
  # The presets on the 64-object grid at 1080p (the draft preset's target).
  .device/bin/sdfc-bench --write-scenes --scenes grid64 --out "$RES/grid64-1080p" > /dev/null
  timeout 60 .device/bin/sdfc-bench sweep "$RES/grid64-1080p/scenes/grid64.sdf" --device gpu --size 1920x1080 \
    --frames 30 --warmup 5 --quality draft,balanced,exact --out "$RES/grid64-1080p" > "$RES/grid64-1080p.txt" 2>&1
  rm -rf "$RES/grid64-1080p/images"
  EXAMPLES=${EXAMPLES:-0} SDFC_BENCH=.device/bin/sdfc-bench timeout "${SWEEP_TIMEOUT:-170}" bash bench/sweeps.sh "$RES/sweeps" --device gpu \
    --size "${SWEEP_SIZE:-1280x720}" --frames 20 --warmup 5 > "$RES/sweeps.log" 2>&1
  echo "sweeps: exit status $?" >> "$RES/sweeps.log"
  rm -rf "$RES"/sweeps/*/*/images  # the pictures stay here; the tables and JSON come back
  pack
fi
cat "$OUT/summary.txt"
