#!/usr/bin/env bash
# examples/consumer as its users build it: sdfc installed into a fresh prefix,
# the consumer configured against that prefix alone, built, and run on the
# Vulkan device (lavapipe here). Then the build's dependencies: a second build
# does nothing; touching the include rebuilds the scenes that include it,
# touching one scene only that one, and a new sdfc every scene. Last, the
# project's own shells (sdfr, sdfview) built from their CMakeLists against the
# installed package alone (tests/shells), and run. Usage: tools/test-consumer.sh BUILD_DIR [WORK_DIR]
set -euo pipefail
build=$(cd "$1" && pwd)
source_dir=$(cd "$(dirname "$0")/.." && pwd)
work=${2:-$(mktemp -d)}
mkdir -p "$work"
rm -rf "$work/prefix" "$work/consumer" "$work/consumer-src" "$work/shells"
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
test -x "$work/prefix/bin/sdfc" && test -f "$work/prefix/include/sdfc/sdfc.h" && test -f "$work/prefix/lib/cmake/sdfc/sdfcConfig.cmake"
# A copy of the sources, so that touching its scenes leaves the repository alone.
cp -r "$source_dir/examples/consumer" "$work/consumer-src"
cmake -S "$work/consumer-src" -B "$work/consumer" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release > "$work/configure.log"
cmake --build "$work/consumer" > "$work/build.log"
(cd "$work/consumer" && ./render_scenes && ./compile_at_runtime)
test -s "$work/consumer/lantern.ppm" && test -s "$work/consumer/ring.ppm" && test -s "$work/consumer/field.ppm"

# Nothing to do on a second build; the include touched: both scenes' outputs (they include it).
if ninja -C "$work/consumer" -n | grep -q "sdfc "; then echo "FAIL: a second build recompiles a scene"; exit 1; fi
sleep 1
touch "$work/consumer-src/scenes/lib/palette.sdf"
rebuilt=$(ninja -C "$work/consumer" -n | grep -c "sdfc " || true)
[ "$rebuilt" -eq 4 ] || { echo "FAIL: touching the include rebuilt $rebuilt scene outputs, not 4 (lantern .spv and .inc, ring, field)"; exit 1; }
cmake --build "$work/consumer" > /dev/null
sleep 1
touch "$work/consumer-src/scenes/ring.sdf"
only_ring=$(ninja -C "$work/consumer" -n | grep "sdfc " || true)
if echo "$only_ring" | grep -q lantern || ! echo "$only_ring" | grep -q ring; then
  echo "FAIL: touching ring.sdf rebuilt: $only_ring"; exit 1
fi
cmake --build "$work/consumer" > /dev/null
# A new sdfc recompiles every scene.
sleep 1
touch "$work/prefix/bin/sdfc"
rebuilt=$(ninja -C "$work/consumer" -n | grep -c "sdfc " || true)
[ "$rebuilt" -eq 4 ] || { echo "FAIL: a new sdfc rebuilt $rebuilt scene outputs, not 4"; exit 1; }
echo "consumer: built from $work/prefix, rendered, and rebuilt only what changed"

# The shells over the package: a shell that includes a compiler header does not build here.
cmake -S "$source_dir/tests/shells" -B "$work/shells" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release \
  > "$work/shells-configure.log"
cmake --build "$work/shells" > "$work/shells-build.log" || { tail -30 "$work/shells-build.log"; exit 1; }
"$work/shells/runtime/sdfr" "$source_dir/examples/phong_shadows.sdf" -o "$work/shells/sdfr.png" --size 64x48 > /dev/null
test -s "$work/shells/sdfr.png"
if [ -x "$work/shells/viewer/sdfview" ]; then
  "$work/shells/viewer/sdfview" "$source_dir/examples/phong_shadows.sdf" --offscreen --size 64x48 \
    --screenshot "$work/shells/sdfview.png" > /dev/null
  test -s "$work/shells/sdfview.png"
fi
echo "shells: sdfr and sdfview built from $work/prefix alone and rendered"
