#!/usr/bin/env bash
# Installs what is needed, builds, and runs the whole test suite (ctest),
# then again under ASan + UBSan with the fuzz targets (tools/test-sanitizers.sh).
# GPU tests run on Mesa's lavapipe with the Khronos validation layer on.
set -euo pipefail
cd "$(dirname "$0")/.."
./tools/install-deps.sh
build=${BUILD_DIR:-build}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build "$build" -j"$(nproc)"
# Tests pick lavapipe and fail on any validation-layer message.
export SDFC_DEVICE=${SDFC_DEVICE:-cpu}
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" --timeout 600
# Then the same suite under ASan + UBSan, and each fuzz target for a minute
# (SDFC_SANITIZERS=0 skips both, for a quick local run).
if [ "${SDFC_SANITIZERS:-1}" != 0 ]; then
  ./tools/test-sanitizers.sh
fi
