#!/usr/bin/env bash
# Runs each libFuzzer target for a bounded time:
#   tools/fuzz.sh [SECONDS] [TARGET...]      (defaults: 60 s; frontend glsl spirv)
# Builds build-asan (clang, ASan + UBSan, -DSDFC_FUZZ=ON) if needed. The seed
# corpus is examples/*.sdf plus fuzz/regressions/; what a run discovers stays
# in $FUZZ_WORK/corpus-TARGET (not in the repository), a crashing input in
# $FUZZ_WORK/crash-*. Prints each target's execution count; exits non-zero
# when a target finds a crash, a leak or a broken promise (fuzz/fuzz_oracle.h).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(frontend glsl spirv)
build=${SANITIZER_BUILD_DIR:-build-asan}
work=${FUZZ_WORK:-$build/fuzz-work}
if [ ! -f "$build/CMakeCache.txt" ]; then
  CXX=clang++ cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSDFC_SANITIZE=ON -DSDFC_FUZZ=ON
fi
cmake --build "$build" -j"$(nproc)" --target sdfc-fuzz-dictionary $(printf 'sdfc-fuzz-%s ' "${targets[@]}")
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tools/sanitizers/lsan.supp:print_suppressions=0}
mkdir -p "$work"
status=0
for target in "${targets[@]}"; do
  corpus="$work/corpus-$target"
  mkdir -p "$corpus"
  cp examples/*.sdf "$corpus"/
  cp fuzz/regressions/*.sdf "$corpus"/ 2>/dev/null || true
  echo "== fuzz $target for ${seconds} s"
  # -max_len: a scene of 4 KiB reaches every construct; longer inputs only run slower.
  if "$build/fuzz/sdfc-fuzz-$target" "$corpus" -dict="$build/fuzz/sdf.dict" \
      -max_total_time="$seconds" -max_len=4096 -timeout=20 -rss_limit_mb=4096 -print_final_stats=1 \
      -artifact_prefix="$work/" > "$work/$target.log" 2>&1; then
    :
  else
    status=1
    echo "fuzz $target: FAILED (input in $work/, log $work/$target.log)"
    tail -40 "$work/$target.log"
  fi
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$work/$target.log" | grep -o '[0-9]*$' || echo "?")
  echo "fuzz $target: $runs executions in ${seconds} s, corpus $(ls "$corpus" | wc -l) inputs"
done
exit $status
