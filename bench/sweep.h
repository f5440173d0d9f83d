// `sdfc-bench sweep SCENE.sdf --epsilon 1e-2,1e-3 --omega 1,1.5 ...`: every
// combination of the quality knobs given, each rendered on the GPU (time,
// steps and evaluations per pixel, rays out of steps) and compared with the
// CPU double-precision reference (hit mismatches, depth error in pixel
// footprints, normal error in degrees, PSNR and visibly wrong pixels).
// Writes a table, sweep.json and sweep.csv; bench/plot-sweep.py draws time
// against error with the Pareto front.
#pragma once

namespace sdfc::bench {

// argv[0] is "sweep". Returns the exit status (as sdfc-bench's).
int sweep_main(int argc, char** argv);

}  // namespace sdfc::bench
