#!/usr/bin/env bash
# The whole test suite again, built by clang with AddressSanitizer and
# UndefinedBehaviorSanitizer (-DSDFC_SANITIZE=ON), then each libFuzzer target
# for FUZZ_SECONDS (default 60) from the same build (tools/fuzz.sh).
# tools/test.sh runs this after the plain suite; alone it needs tools/install-deps.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${SANITIZER_BUILD_DIR:-build-asan}
# -O1 and line tables only: ASan's recommended level, and half the build time of -O2 -g.
CXX=clang++ cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" -DSDFC_SANITIZE=ON -DSDFC_FUZZ=ON > /dev/null
cmake --build "$build" -j"$(nproc)"
export SDFC_DEVICE=${SDFC_DEVICE:-cpu}
# Any report fails its test: UBSan stops at the first, LeakSanitizer checks every exit.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# Leaks inside the Vulkan driver are suppressed by module name, nothing else
# (tools/sanitizers/lsan.supp; tests/sanitizers/ checks it).
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tools/sanitizers/lsan.supp:print_suppressions=0}
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" --timeout 900
SANITIZER_BUILD_DIR="$build" ./tools/fuzz.sh "${FUZZ_SECONDS:-60}"
