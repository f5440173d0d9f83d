#!/bin/bash
# Builds the binaries carried to the GPU machine (static libstdc++/libgcc, no
# tests) and copies them into .device/bin (git-ignored). Then, with the device
# tool: command `bash bench/run-on-device.sh`, carry [".gl", ".device"].
set -eu
cd "$(dirname "$0")/.."
cmake -S . -B build-device -G Ninja -DCMAKE_BUILD_TYPE=Release -DSDFC_STATIC_RUNTIME=ON -DSDFC_BUILD_TESTS=OFF
cmake --build build-device -j "${JOBS:-2}" --target sdfc sdfr sdfc-bench sdfview
mkdir -p .device/bin .device/lib
cp build-device/compiler/sdfc build-device/runtime/sdfr build-device/bench/sdfc-bench build-device/viewer/sdfview .device/bin/
strip .device/bin/sdfc .device/bin/sdfr .device/bin/sdfc-bench .device/bin/sdfview
# sdfview links GLFW, and GLFW X11 (even --offscreen loads them): their
# libraries from this machine (tools/device-env.sh puts them on the path).
for lib in libglfw.so.3 libX11.so.6 libxcb.so.1 libXau.so.6 libXdmcp.so.6 libbsd.so.0 libmd.so.0; do
  cp -L "$(ldconfig -p | awk -v l="$lib" '$1 == l && /x86-64/ {print $NF; exit}')" .device/lib/
done
ls -l .device/bin
[ -n "$(ls .gl/*.deb 2>/dev/null)" ] || echo "warning: .gl/*.deb (the Vulkan loader) is missing; see tools/device-env.sh" >&2
[ -n "$(ls .device/*.deb 2>/dev/null)" ] || echo "warning: .device/*.deb (the validation layer) is missing" >&2
