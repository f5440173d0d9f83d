#!/usr/bin/env bash
# Regenerates every golden file from the current compiler. Review `git diff`
# before committing: a golden changes only when the change is intended.
#   examples/NAME.sdf                → NAME.expected.glsl, NAME.expected.ir
#   tests/compiler/diagnostics/X.sdf → X.expected.txt
set -euo pipefail
cd "$(dirname "$0")/.."
build=${BUILD_DIR:-build}
cmake --build "$build" --target sdfc >/dev/null
sdfc="$build/compiler/sdfc"
for f in examples/*.sdf; do
  stem=${f%.sdf}
  "$sdfc" "$f" --emit glsl -o "$stem.expected.glsl"
  "$sdfc" "$f" --emit ir -o "$stem.expected.ir"
done
for f in tests/compiler/diagnostics/*.sdf; do
  # These inputs are meant to fail; their stderr is the golden.
  if "$sdfc" "$f" --emit glsl -o /dev/null 2>"${f%.sdf}.expected.txt"; then
    echo "error: $f compiled without errors" >&2
    exit 1
  fi
done
git status --short -- examples tests/compiler/diagnostics
