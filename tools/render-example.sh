#!/usr/bin/env bash
# Installs what is needed, builds, and renders a bundled example to a PNG.
#   tools/render-example.sh [examples/NAME.sdf] [out.png]
set -euo pipefail
cd "$(dirname "$0")/.."
scene=${1:-examples/materials.sdf}
out=${2:-out/$(basename "${scene%.sdf}").png}
./tools/install-deps.sh
build=${BUILD_DIR:-build}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build "$build" -j"$(nproc)" --target sdfc sdfr
mkdir -p "$(dirname "$out")"
"$build/runtime/sdfr" "$scene" -o "$out" --size 512x512
echo "wrote $out"
