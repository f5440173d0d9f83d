#!/bin/bash
# Runs sdfc-bench on the GPU machine lent by the `device` tool.
#
# There, as the device tool's command (carry: .gl .device):
#   bash bench/run-on-device.sh [more sdfc-bench flags, e.g. --scenes grid1024]
# Here, first (see bench/README.md): build the carried binaries into .device/bin
#   bash bench/build-for-device.sh
#
# What comes back under $OUT (the tool returns at most 8 files, 2 folders deep):
#   bench.log                     everything printed (smoke run, progress, the table)
#   bench/results.json, bench/results.csv (plot them here: bench/plot-bench.py)
#   bench/scenes.tar              the scenes' .sdf files and PNGs
set -u
cd "$(dirname "$0")/.."
OUT=${OUT:-/tmp/sdfc-bench-out}
mkdir -p "$OUT"
# Stop the measurement before the tool's 10-minute limit; results.json/csv are
# rewritten after every scene and variant, so a stopped run keeps what it measured.
BENCH_TIMEOUT=${BENCH_TIMEOUT:-540}
BENCH_DEVICE=${BENCH_DEVICE:-gpu}  # cpu: to try this script on a machine without a GPU
# Several runs in one call (each tool call costs a machine start): give each
# its own BENCH_NAME (results in $OUT/<name>, log $OUT/<name>.log), and
# BENCH_SMOKE=0 to skip the validation smoke run after the first.
BENCH_NAME=${BENCH_NAME:-bench}
BENCH_SMOKE=${BENCH_SMOKE:-1}

{
  . tools/device-env.sh
  # Honest pipeline-creation times: no NVIDIA shader disk cache between runs.
  export __GL_SHADER_DISK_CACHE=0
  command -v nvidia-smi >/dev/null &&
    nvidia-smi --query-gpu=name,driver_version,clocks.sm,clocks.max.sm,temperature.gpu --format=csv
  if [ "$BENCH_SMOKE" = 1 ]; then
    echo "== validation smoke run (seed, grid16; the validation layer on; any message fails it)"
    .device/bin/sdfc-bench --device "$BENCH_DEVICE" --quick --validation --scenes seed,grid16 --sizes 256x256 \
      --out /tmp/sdfc-bench-smoke > /tmp/sdfc-bench-smoke.log 2>&1
    smoke=$?
    tail -n 20 /tmp/sdfc-bench-smoke.log
    echo "smoke run exit status: $smoke"
  fi
  echo "== benchmark (timeout ${BENCH_TIMEOUT}s): sdfc-bench --device $BENCH_DEVICE --out $OUT/$BENCH_NAME $*"
  timeout "$BENCH_TIMEOUT" .device/bin/sdfc-bench --device "$BENCH_DEVICE" --out "$OUT/$BENCH_NAME" "$@"
  status=$?
  [ "$status" = 124 ] && echo "benchmark stopped after ${BENCH_TIMEOUT}s: the results hold what was measured"
  echo "benchmark exit status: $status"
  if [ -d "$OUT/$BENCH_NAME/scenes" ]; then
    tar -C "$OUT/$BENCH_NAME" -cf "$OUT/$BENCH_NAME/scenes.tar" scenes && rm -rf "$OUT/$BENCH_NAME/scenes"
  fi
  rm -f "$OUT/$BENCH_NAME"/*.tmp
  exit "$status"
} 2>&1 | tee "$OUT/$BENCH_NAME.log"
exit "${PIPESTATUS[0]}"
