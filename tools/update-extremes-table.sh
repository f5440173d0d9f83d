#!/usr/bin/env bash
# Regenerates tests/extremes/README.md from one run of the extremes suite on
# lavapipe (the table is measured, not written by hand). Review `git diff`.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${BUILD_DIR:-build}
cmake --build "$build" --target extremes_tests >/dev/null
table=$(mktemp)
trap 'rm -f "$table"' EXIT
SDFC_DEVICE=cpu SDFC_EXTREMES_TABLE="$table" "$build/tests/extremes/extremes_tests" >/dev/null
device=$(SDFC_DEVICE=cpu "$build/runtime/sdfr" examples/phong_shadows.sdf -o /dev/null --size 8x8 2>/dev/null | sed -n 's/^device: //p' || true)
{
  cat <<'TEXT'
# The extremes suite

Scenes at the edges of what 32-bit floats and sphere tracing handle, each
rendered at 96×96 on lavapipe with the Khronos validation layer and compared
with the CPU reference: the scene as written (world coordinates, no
camera-relative shift), evaluated in double precision and traced *converged*
(no step cap that matters; a reference ray that runs out fails a case that
must match). The cases are `extreme_cases.cpp`; the checks `extremes_test.cpp`
(part of `ctest`, so CI runs them). This page is generated:

```sh
tools/update-extremes-table.sh     # reruns the suite and rewrites this file
```

Each case expects one of:

* **match** — no NaN/Inf pixel; at most the stated share of pixels *more than
  one pixel off* the reference; for offsets, the same at most against the
  shaded picture of the scene at the origin; at most 0.1 % of primary rays
  out of steps; and the reference converged.
* **warning** — the compiler warns at the responsible line with the quoted
  text (the picture is measured but not held to a bound); no NaN/Inf pixel.
* **refusal** — a compile error at the object, with the quoted text.

A pixel is *more than one pixel off* when no pixel within one pixel of it
(its 3×3 neighbourhood) in the other image agrees: against the reference,
hit or miss alike, depth within 1 % + 4 ε, normal within 18° (the GPU's
`--view normal`); against the origin render, hit or miss alike and every
colour channel within 0.05. A silhouette moved by less than a pixel is not a
difference; banding, speckle and wrong shadows are.

The "(absolute coords)" columns are the same render compiled with
`sdfc --absolute-coordinates` (no camera-relative shift): what the shader did
before this suite existed. "exhausted" is the share of GPU primary rays that
ran out of steps (they are shaded at their closest approach, never drawn as
background).

Reading the offset rows: camera-relative compilation keeps a scene within one
pixel of its render at the origin as far as the scene file's own
double-precision numbers can place it; in world coordinates the same shader
degrades from about 1e3 on. From about 1e13 the file's doubles are coarser than
epsilon (the compiler warns); by 1e15 (doubles 0.125 apart) the objects
themselves have moved, and the world-coordinate reference, whose own
arithmetic there is that coarse, no longer agrees with anything.

TEXT
  echo "Measured on: ${device:-lavapipe}."
  echo
  cat "$table"
} > tests/extremes/README.md
echo "wrote tests/extremes/README.md"
