#!/bin/bash
# Builds the binaries carried to the GPU machine (static libstdc++/libgcc, no
# tests) and copies them into .device/bin (git-ignored). Then, with the device
# tool: command `bash bench/run-on-device.sh`, carry [".gl", ".device"].
set -eu
cd "$(dirname "$0")/.."
cmake -S . -B build-device -G Ninja -DCMAKE_BUILD_TYPE=Release -DSDFC_STATIC_RUNTIME=ON -DSDFC_BUILD_TESTS=OFF
cmake --build build-device -j "${JOBS:-2}" --target sdfc sdfr sdfc-bench
mkdir -p .device/bin
cp build-device/compiler/sdfc build-device/runtime/sdfr build-device/bench/sdfc-bench .device/bin/
strip .device/bin/sdfc .device/bin/sdfr .device/bin/sdfc-bench
ls -l .device/bin
[ -n "$(ls .gl/*.deb 2>/dev/null)" ] || echo "warning: .gl/*.deb (the Vulkan loader) is missing; see tools/device-env.sh" >&2
[ -n "$(ls .device/*.deb 2>/dev/null)" ] || echo "warning: .device/*.deb (the validation layer) is missing" >&2
