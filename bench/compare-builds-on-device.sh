#!/bin/bash
# Runs two builds of the carried binaries on the GPU machine, one after the
# other in the same call (same card, same clocks): every example through sdfr
# at 1920x1080 (median GPU time of 20 frames, rays out of steps where the
# build reports them) and sdfc-bench's -O variant on the standard scenes.
#
# Here: bash bench/build-for-device.sh (the new build, into .device/bin) and
# copy an older build's sdfc/sdfr/sdfc-bench into .device/old. There, as the
# device tool's command (carry: .gl .device):
#   bash bench/compare-builds-on-device.sh [EXTRA_SDF...]
# EXTRA_SDF: more scene files to time with both builds.
# Back under $OUT: {old,new}-examples.log, {old,new}-bench.log, {old,new}-results.csv.
set -u
cd "$(dirname "$0")/.."
OUT=${OUT:-/tmp/sdfc-compare-out}
mkdir -p "$OUT"
. tools/device-env.sh
export __GL_SHADER_DISK_CACHE=0
command -v nvidia-smi >/dev/null && nvidia-smi --query-gpu=name,driver_version,clocks.max.sm --format=csv
for build in old new; do
  bin=.device/$build
  [ "$build" = new ] && bin=.device/bin
  for f in examples/*.sdf "$@"; do
    echo "== $f"
    timeout 60 "$bin/sdfr" "$f" -o /tmp/compare.png --size 1920x1080 --frames 20 --device gpu 2>&1 |
      grep -E "gpu time|exhausted|error|warning"
  done > "$OUT/$build-examples.log"
  timeout 200 "$bin/sdfc-bench" --device gpu --variants O --sizes 1920x1080 \
    --scenes seed,grid16,grid64,grid1024,repetition,smooth_blobs --out /tmp/compare-$build > "$OUT/$build-bench.log" 2>&1
  cp /tmp/compare-$build/results.csv "$OUT/$build-results.csv" 2>/dev/null
  echo "$build done"
done
