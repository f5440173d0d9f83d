#pragma once
#include "ir/ir.h"

namespace sdfc::passes {

// The length knobs a scene leaves unset — the hit tolerance `epsilon`,
// `max_distance` and the occlusion reach `ao_distance` — scale with its
// viewing distance S = |camera position - target|: the presets' values hold
// at the default camera's distance (sqrt(26)) and grow or shrink with S, so
// a scene modelled in millimetres or kilometres (everything and its camera
// scaled alike) renders the picture it does in metres. `max_distance` also
// reaches 1.25 times past the far side of everything bounded. A value the
// file or a flag sets is kept as it is.
ir::Module fit_to_view(const ir::Module& module);

// The viewing distance at which the presets' lengths are the ones they name.
double unit_view_distance();

}  // namespace sdfc::passes
