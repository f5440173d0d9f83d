#include "driver/view_checks.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include <fmt/format.h>

#include "ir/node_fields.h"
#include "analysis/bounds.h"
#include "analysis/field.h"
#include "ir/affine.h"
#include "ir/camera_rays.h"
#include "ir/op_info.h"

namespace sdfc {

namespace {

constexpr std::size_t kMaxWarningsPerKind = 8;  // a 1000-object scene says it 8 times, then counts

// The operands of the union tree at the root, in source order: the scene's
// objects, each in the root's frame. An explicit stack: at -O0 the tree is a
// chain as long as the object list.
std::vector<ir::NodeId> collect_objects(const ir::Module& m) {
  std::vector<ir::NodeId> out, stack{m.root};
  while (!stack.empty()) {
    ir::NodeId id = stack.back();
    stack.pop_back();
    const ir::Node& n = m.node(id);
    if (n.op != ir::Op::Union) {
      out.push_back(id);
      continue;
    }
    stack.push_back(n.operands[1]);
    stack.push_back(n.operands[0]);
  }
  return out;
}

// What the user wrote: the shape under the object's transforms.
const char* object_name(const ir::Module& m, ir::NodeId id) {
  while (m.node(id).op == ir::Op::Transform) id = m.node(id).operands[0];
  return m.node(id).op == ir::Op::Union ? "group" : ir::op_name(m.node(id).op);
}

class Limited {
 public:
  // Every warning of one kind, so one code; the count at the end shares it.
  Limited(Diagnostics& d, DiagnosticCode code) : d_(d), code_(code) {}
  void warning(Span at, std::string message) {
    if (++count_ <= kMaxWarningsPerKind) d_.warning(code_, at, std::move(message));
  }
  void summarize(const char* what) {
    if (count_ > kMaxWarningsPerKind)
      d_.warning(code_, {}, fmt::format("{} more objects {}", count_ - kMaxWarningsPerKind, what));
  }

 private:
  Diagnostics& d_;
  DiagnosticCode code_;
  std::size_t count_ = 0;
};

void check_camera_position(const ir::Module& m, const std::vector<ir::NodeId>& objects, Diagnostics& diagnostics) {
  const ir::Vec3& eye = m.camera.position;
  double d = analysis::field_distance(m, eye);
  if (std::isfinite(d) && d >= m.settings.epsilon) return;
  // Blame the object the camera is deepest in, or (on a surface) nearest to.
  ir::NodeId blame = m.root;
  double best = INFINITY;
  ir::Module one = m;  // one copy, re-rooted at each object: the evaluator reads module.root
  for (ir::NodeId id : objects) {
    one.root = id;
    double own = analysis::field_distance(one, eye);
    double score = d < 0 ? own : std::abs(own);
    if (score < best) best = score, blame = id;
  }
  const char* what = object_name(m, blame);
  if (d < 0) {
    diagnostics.warning(DiagnosticCode::CameraInsideObject, m.origin(blame),
                        fmt::format("the camera is inside this {} (the distance field is {:.3g} there): rays start "
                                    "inside the solid, so the picture shows its inside faces",
                                    what, d));
  } else {
    diagnostics.warning(DiagnosticCode::CameraInsideObject, m.origin(blame),
                        fmt::format("the camera is on the surface of this {} (the distance field is {:.3g} there, within "
                                    "epsilon {:.3g}): each ray decides its side a few epsilons along; move the camera off it",
                                    what, d, m.settings.epsilon));
  }
}

// The smallest size of each primitive in world units: its positive size
// parameters (op table) times the distance scale of the transforms above it.
void check_features(const ir::Module& m, Diagnostics& diagnostics) {
  Limited limited(diagnostics, DiagnosticCode::FeatureBelowEpsilon);
  std::map<std::pair<std::uint32_t, double>, bool> seen;
  std::size_t visits = 0;
  std::vector<std::pair<ir::NodeId, double>> stack{{m.root, 1.0}};
  while (!stack.empty() && ++visits <= 100000) {
    const auto [id, scale] = stack.back();
    stack.pop_back();
    if (!seen.emplace(std::make_pair(id.index, scale), true).second) continue;
    const ir::Node& n = m.node(id);
    if (ir::is_primitive(n.op)) {
      double smallest = INFINITY;
      const char* name = "";
      int at = 0;
      for (const ir::ParamField& field : ir::op_info(n.op).params) {
        for (int i = 0; i < field.width; ++i, ++at)
          if (field.positive && n.live[at] == ir::kNotLive && n.params[at] * scale < smallest)
            smallest = n.params[at] * scale, name = field.name;
      }
      if (smallest < 10 * m.settings.epsilon)
        limited.warning(m.origin(id), fmt::format("this {}'s {} is {:.3g} in world units, under 10 x epsilon ({:.3g}): the "
                                                  "hit test blurs it; lower 'render {{ epsilon ... }}'",
                                                  ir::op_name(n.op), name, smallest, m.settings.epsilon));
      continue;
    }
    // A transform maps p to L p: a local size f is at least f / |L| in the
    // parent's units. (Its distance scale is not a size: local-step-scale
    // divides distorted objects' distances without shrinking them.)
    double inner = scale;
    if (n.op == ir::Op::Transform) {
      Mat3 l;
      l = ir::transform_linear(n);
      inner = scale / singular_values(l).largest;
    }
    for (int k = ir::operand_count(n.op); k-- > 0;) stack.emplace_back(n.operands[k], inner);
  }
  limited.summarize("have features smaller than 10 x epsilon");
}

void check_distances(const ir::Module& m, const std::vector<ir::NodeId>& objects, Diagnostics& diagnostics) {
  const std::vector<analysis::BoundingSphere> spheres = analysis::bounding_spheres(m);
  const ir::RenderSettings& s = m.settings;
  Limited beyond(diagnostics, DiagnosticCode::BeyondMaxDistance), coarse(diagnostics, DiagnosticCode::FloatPrecisionLoss);
  for (ir::NodeId id : objects) {
    const analysis::BoundingSphere& sphere = spheres[id.index];
    if (!sphere.bounded()) continue;
    double centre = length(minus(sphere.center, m.camera.position));
    double nearest = std::max(0.0, centre - sphere.radius);
    const char* what = object_name(m, id);
    if (nearest > s.max_distance) {
      beyond.warning(m.origin(id), fmt::format("this {} is at least {:.3g} from the camera, beyond max_distance {:.3g}: it "
                                               "is never drawn; raise 'render {{ max_distance ... }}'",
                                               what, nearest, s.max_distance));
      continue;
    }
    double spacing = (centre + sphere.radius) * ir::kFloatSpacing;
    if (ir::kHitSpacings * spacing > s.epsilon)
      coarse.warning(m.origin(id),
                     fmt::format("this {} reaches {:.3g} from the camera, where 32-bit floats are {:.3g} apart: its hits and "
                                 "normals resolve only to about {:.3g}, coarser than epsilon {:.3g}",
                                 what, centre + sphere.radius, spacing, ir::kHitSpacings * spacing, s.epsilon));
  }
  beyond.summarize("are beyond max_distance");
  coarse.summarize("are too far from the camera for epsilon");
}

// A ray at slope s towards a plane from height h shrinks its distance by a
// factor (1 - s) a step, so the one that meets the plane at max_distance D
// needs about ln(h / epsilon) · D / h steps. Where the horizon is in view,
// the rays near it need that many.
void check_horizons(const ir::Module& m, const std::vector<ir::NodeId>& objects, Diagnostics& diagnostics) {
  const ir::RenderSettings& s = m.settings;
  const ir::CameraBasis camera = ir::camera_basis(m.camera);
  ir::Module one = m;  // one copy, re-rooted at each plane
  for (ir::NodeId id : objects) {
    ir::NodeId shape = id;
    while (m.node(shape).op == ir::Op::Transform) shape = m.node(shape).operands[0];
    if (m.node(shape).op != ir::Op::Plane) continue;
    one.root = id;
    double h = std::abs(analysis::field_distance(one, camera.position));
    if (!(h > s.epsilon)) continue;  // on the plane: the camera check says so
    // A plane's field is linear: differences give its normal exactly.
    const ir::Vec3 n = analysis::field_gradient(one, camera.position, std::max(1e-3, 1e-6 * h));
    double towards = std::abs(camera.forward.x * n.x + camera.forward.y * n.y + camera.forward.z * n.z) / std::max(length(n), 1e-300);
    double half_fov = std::atan(camera.tan_half_fov);
    if (towards >= std::sin(half_fov)) continue;  // the horizon is out of view
    double steps = std::log(h / s.epsilon) * s.max_distance / h / s.step_scale;
    if (steps <= s.max_steps) continue;
    diagnostics.warning(DiagnosticCode::SlowHorizon, m.origin(id),
                        fmt::format("rays towards this plane's horizon need about {:.0f} steps to reach max_distance {:.3g} "
                                    "from a camera {:.3g} above it, more than max_steps {}: the rays nearest the horizon run "
                                    "out of steps (they are shaded where they came closest); raise 'render {{ max_steps ... }}' "
                                    "or lower max_distance",
                                    steps, s.max_distance, h, s.max_steps));
  }
}

// Mesa's lavapipe stops every loop of a shader invocation after 65 535
// iterations in all: a march that can take more renders wrong there only.
void check_loop_budget(const ir::Module& m, Diagnostics& diagnostics) {
  constexpr std::uint64_t kLavapipeIterations = 65535;
  std::uint64_t shadowed = 0;
  for (const ir::Light& l : m.lights) shadowed += l.shadows;
  const ir::RenderSettings& s = m.settings;
  // + the normal's taps and the ambient-occlusion samples
  std::uint64_t worst = std::uint64_t{s.max_steps} + std::uint64_t{s.shadow_steps} * shadowed + 6 + s.ao_samples;
  if (worst > kLavapipeIterations)
    diagnostics.warning(DiagnosticCode::LoopLimit, {}, fmt::format("a pixel may take up to {} loop iterations (max_steps {} for the primary ray, "
                                        "shadow_steps {} for each of {} shadowed lights): Mesa's lavapipe stops a shader "
                                        "invocation's loops after {} in all, so there the picture would be wrong; lower "
                                        "max_steps or shadow_steps",
                                        worst, s.max_steps, s.shadow_steps, shadowed, kLavapipeIterations));
}

}  // namespace

bool camera_certainly_outside(const ir::Module& module) {
  if (!module.root.valid() || !module.parameters.empty()) return false;
  const ir::Vec3& eye = module.camera.position;
  double d = analysis::field_distance(module, eye);
  // The first step's hit tolerance there (shaders/tolerances.glsl at t = 0;
  // large when coordinates are absolute).
  double reach = std::max({std::abs(eye.x), std::abs(eye.y), std::abs(eye.z)});
  double tolerance = std::max(module.settings.epsilon, reach * ir::kHitSpacings * ir::kFloatSpacing);
  return std::isfinite(d) && d > 2 * tolerance;
}

void check_view(const ir::Module& module, Diagnostics& diagnostics) {
  if (!module.root.valid()) return;
  const ir::Module m = module.parameters.empty() ? module : ir::bind_parameters(module, ir::default_parameter_values(module));
  const std::vector<ir::NodeId> objects = collect_objects(m);
  check_camera_position(m, objects, diagnostics);
  check_distances(m, objects, diagnostics);
  check_horizons(m, objects, diagnostics);
  check_loop_budget(m, diagnostics);
  check_features(m, diagnostics);
}

}  // namespace sdfc
