#include "differential.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <stdexcept>
#include <optional>

#include <fmt/format.h>

#include "analysis/field.h"
#include "compute_pipeline.h"
#include "driver/compile.h"
#include "driver/parameter_values.h"
#include "evaluator.h"
#include "image_agreement.h"
#include "image_output.h"
#include "interface.h"
#include "ir/affine.h"
#include "ir/camera_rays.h"
#include "ir/node_fields.h"
#include "renderer.h"
#include "scene_generator.h"
#include "tracer.h"
#include "vulkan_context.h"

namespace sdfc::differential {
namespace {

constexpr std::size_t kFailuresShownPerKind = 3;

rt::VulkanContext& context() {
  static auto ctx = std::make_unique<rt::VulkanContext>(rt::ContextOptions{rt::DevicePreference::Auto, true});
  return *ctx;
}

struct Form {
  const char* name;
  Backend backend;
  bool optimize;
};
constexpr Form kForms[] = {{"-O", Backend::Specialized, true},
                           {"-O0", Backend::Specialized, false},
                           {"interpret", Backend::Interpret, true}};

CompileOutput compile(const std::string& source, const std::vector<std::string>& parameters, Backend backend, bool optimize,
                      bool camera_relative, codegen::Kernel kernel, bool divide_locally = true) {
  CompileOptions options;
  options.divide_locally = divide_locally;
  options.backend = backend;
  options.optimize = optimize;
  options.camera_relative = camera_relative;
  options.kernel = kernel;
  options.parameter_values = parameters;
  options.includes = false;
  options.stop_after_glsl = false;
  return compile_source("scene.sdf", source, options);
}

ir::Vec3 add(ir::Vec3 a, ir::Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
ir::Vec3 scaled(ir::Vec3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double length(ir::Vec3 a) { return std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z); }
double dot(ir::Vec3 a, ir::Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
ir::Vec3 unit(ir::Vec3 a) {
  double l = length(a);
  return l > 0 ? scaled(a, 1 / l) : ir::Vec3{};
}

// A deterministic generator of its own (splitmix64): the points do not depend
// on the standard library's distributions.
struct Random {
  std::uint64_t state;
  double uniform() {  // [0, 1)
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return double((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  }
  double between(double a, double b) { return a + (b - a) * uniform(); }
};

// What the reference says around a point: the distance's range over p and
// p ± delta on each axis, and whether gradient and material are steady there.
struct ReferenceAt {
  reference::Sample centre;
  double low = 0, high = 0;
  bool smooth_normal = false;   // the gradient is steady over twice the probe's step
  bool steady_material = false; // the blended diffuse is steady over delta
};

// `min_gradient`: below it the gradient counts as vanishing (a centre, a
// crease); a divided field's gradient is shorter by its division.
ReferenceAt reference_at(const ir::Module& m, ir::Vec3 p, double delta, double min_gradient = 0.5) {
  ReferenceAt r;
  r.centre = reference::evaluate(m, p);
  r.low = r.high = r.centre.distance;
  r.smooth_normal = length(r.centre.gradient) > min_gradient;
  r.steady_material = true;
  const ir::Vec3 n0 = unit(r.centre.gradient);
  ir::Vec3 differenced{};  // the reference's own central difference at the probe's step
  for (int axis = 0; axis < 3; ++axis)
    for (double side : {-1.0, 1.0}) {
      ir::Vec3 e{};
      (axis == 0 ? e.x : axis == 1 ? e.y : e.z) = side;
      const reference::Sample s = reference::evaluate(m, add(p, scaled(e, delta)));
      r.low = std::min(r.low, s.distance);
      r.high = std::max(r.high, s.distance);
      r.steady_material &= std::abs(s.blended.diffuse.x - r.centre.blended.diffuse.x) < 1e-4 &&
                           std::abs(s.blended.diffuse.y - r.centre.blended.diffuse.y) < 1e-4 &&
                           std::abs(s.blended.diffuse.z - r.centre.blended.diffuse.z) < 1e-4;
      const reference::Sample far = reference::evaluate(m, add(p, scaled(e, 2.0 * kNormalStep)));
      r.smooth_normal &= dot(unit(far.gradient), n0) > 0.9999;
      (axis == 0 ? differenced.x : axis == 1 ? differenced.y : differenced.z) +=
          side * reference::evaluate(m, add(p, scaled(e, double(kNormalStep)))).distance;
    }
  // A jump in the value within the step leaves the gradient steady on both
  // sides but not the difference the probe takes across it: at a polar
  // sector's edge, a copy that does not sit symmetrically in its sector meets
  // its neighbour's mirror image at another distance (seed 5302: a torus off
  // its sector's centre line, the point at 49.1°, the edge between 32.7° and
  // 65.5°). Every form and the reference agree on the value there.
  r.smooth_normal &= dot(unit(differenced), n0) > 0.9999;
  return r;
}

double reach_of(ir::Vec3 p) { return std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}); }

// Points on the surfaces (the reference's hits), a little off them along
// the normal, and in a box around the camera's target.
std::vector<ir::Vec3> sample_points(const ir::Module& m, const reference::TraceImage& image, std::size_t uniform,
                                    std::uint64_t seed) {
  std::vector<ir::Vec3> points;
  const ir::CameraBasis cam = ir::camera_basis(m.camera);
  for (std::uint32_t y = 0; y < image.height; ++y)
    for (std::uint32_t x = 0; x < image.width; ++x) {
      const std::size_t i = image.index(x, y);
      if (image.depth[i] < 0) continue;
      const ir::Vec3 hit = add(cam.position, scaled(ir::camera_ray(cam, x, y, image.width, image.height), image.depth[i]));
      for (double off : {-0.02, 0.0, 0.02}) points.push_back(add(hit, scaled(image.normal[i], off)));
    }
  Random random{seed};
  const double half = std::max(1.0, length(add(m.camera.position, scaled(m.camera.target, -1))));
  for (std::size_t i = 0; i < uniform; ++i)
    points.push_back(add(m.camera.target, {random.between(-half, half), random.between(-half, half), random.between(-half, half)}));
  return points;
}

// Per pixel, whether the reference's normal at the hit is steady over the
// shaders' difference step there (surface_delta: at least epsilon and a
// tenth of the pixel footprint): at a crease within it (the edge of a stair
// step) a differenced normal is an average of the faces, as it is meant to
// be, and an analytic one is either face's.
std::vector<bool> normals_defined(const ir::Module& m, const reference::TraceImage& image) {
  std::vector<bool> out(image.depth.size(), true);
  const ir::CameraBasis cam = ir::camera_basis(m.camera);
  const double angle = reference::pixel_angle(m, image.height);
  for (std::uint32_t y = 0; y < image.height; ++y)
    for (std::uint32_t x = 0; x < image.width; ++x) {
      const std::size_t i = image.index(x, y);
      const double t = image.depth[i];
      if (t < 0) continue;
      const ir::Vec3 hit = add(cam.position, scaled(ir::camera_ray(cam, x, y, image.width, image.height), t));
      const double step = 2 * std::max({m.settings.epsilon, 0.1 * t * angle,
                                        reference::hit_tolerance(m, reference::camera_reach(m, hit), t, angle)});
      const ir::Vec3 n = unit(reference::evaluate(m, hit).gradient);
      for (int axis = 0; axis < 3 && out[i]; ++axis)
        for (double side : {-1.0, 1.0}) {
          ir::Vec3 e{};
          (axis == 0 ? e.x : axis == 1 ? e.y : e.z) = side * step;
          if (dot(unit(reference::evaluate(m, add(hit, e)).gradient), n) < 0.95) out[i] = false;
        }
    }
  return out;
}

// Per pixel of an exhausted-view frame, whether its ray ran out of steps
// (the shader paints exactly magenta there, over a hit at its closest approach).
std::vector<bool> exhausted_pixels(const rt::Frame& frame) {
  std::vector<bool> out(std::size_t{frame.width} * frame.height);
  for (std::size_t i = 0; i < out.size(); ++i) {
    const float* g = &frame.pixels[i * 4];
    out[i] = g[3] >= 0 && g[0] == 1.0f && g[1] == 0.0f && g[2] == 1.0f;
  }
  return out;
}

// rgb per pixel, enlarged kImageZoom times.
rt::Rgba8Image zoomed(std::uint32_t width, std::uint32_t height, const std::function<ir::Vec3(std::size_t)>& rgb) {
  rt::Rgba8Image out{width * kImageZoom, height * kImageZoom, {}};
  out.pixels.resize(std::size_t{out.width} * out.height * 4);
  for (std::uint32_t y = 0; y < out.height; ++y)
    for (std::uint32_t x = 0; x < out.width; ++x) {
      const ir::Vec3 c = rgb(std::size_t{y / kImageZoom} * width + x / kImageZoom);
      std::uint8_t* o = &out.pixels[(std::size_t{y} * out.width + x) * 4];
      o[0] = std::uint8_t(std::clamp(c.x, 0.0, 1.0) * 255 + 0.5), o[1] = std::uint8_t(std::clamp(c.y, 0.0, 1.0) * 255 + 0.5);
      o[2] = std::uint8_t(std::clamp(c.z, 0.0, 1.0) * 255 + 0.5), o[3] = 255;
    }
  return out;
}

void write_picture(const std::filesystem::path& path, const rt::Rgba8Image& image) {
  std::filesystem::create_directories(path.parent_path());
  if (std::string problem = rt::write_png(path, image); !problem.empty())
    throw std::runtime_error("cannot write " + path.string() + ": " + problem);
}

// The reference's normal view, as the shaders draw theirs (a miss is black).
void write_reference_picture(const std::filesystem::path& path, const reference::TraceImage& image) {
  write_picture(path, zoomed(image.width, image.height, [&](std::size_t i) {
                  const ir::Vec3& n = image.normal[i];
                  return image.depth[i] < 0 ? ir::Vec3{} : ir::Vec3{0.5 * n.x + 0.5, 0.5 * n.y + 0.5, 0.5 * n.z + 0.5};
                }));
}

// A form's normal view, and the same with its pixels off the reference in
// magenta and those left out (out of steps) in yellow.
void write_pictures(const std::string& dir, const std::string& form, const rt::Frame& normals, const std::vector<bool>& off,
                    const std::vector<bool>& skipped) {
  auto normal_at = [&](std::size_t i) {
    const float* g = &normals.pixels[i * 4];
    return g[3] < 0 ? ir::Vec3{} : ir::Vec3{g[0], g[1], g[2]};
  };
  write_picture(std::filesystem::path(dir) / (form + ".png"), zoomed(normals.width, normals.height, normal_at));
  write_picture(std::filesystem::path(dir) / (form + "-off.png"), zoomed(normals.width, normals.height, [&](std::size_t i) {
                  return off[i] ? ir::Vec3{1, 0, 1} : skipped[i] ? ir::Vec3{1, 1, 0} : scaled(normal_at(i), 0.5);
                }));
}

// What a form's picture must be: the reference tracing that form's tree,
// converged, and where its normals are defined.
struct Picture {
  ir::Module module;
  reference::TraceImage image;
  std::vector<bool> normal_defined;
};

Picture picture_of(ir::Module bound, const RunOptions& options) {
  Picture p{std::move(bound), {}, {}};
  p.image = reference::trace(p.module, options.image_width, options.image_height, 0, reference::TraceOptions::converged());
  p.normal_defined = normals_defined(p.module, p.image);
  return p;
}

// The largest factor by which a form's passes divided a distance on its way
// to the root: the product of the pure divisions (transforms that map p to
// itself and only scale the distance down, which no scene's `scale` writes:
// it scales p too) along each path.
double largest_division(const ir::Module& m) {
  std::vector<double> below(m.nodes().size(), 1);
  for (std::size_t i = 0; i < m.nodes().size(); ++i) {
    const ir::Node& n = m.nodes()[i];
    double d = 1;
    for (int k = 0; k < ir::operand_count(n.op); ++k) d = std::max(d, below[n.operands[k].index]);
    if (n.op == ir::Op::Transform && ir::transform_linear(n) == identity3() && ir::transform_offset(n) == ir::Vec3{} &&
        !n.has_parameters() && ir::transform_scale(n) > 0 && ir::transform_scale(n) < 1)
      d /= ir::transform_scale(n);
    below[i] = d;
  }
  return m.root.valid() ? below[m.root.index] : 1;
}

std::uint64_t hash_text(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

}  // namespace

std::set<std::string> Outcome::signature() const {
  std::set<std::string> out;
  for (const FormReport& r : forms) {
    if (r.field_failures > 0) out.insert(r.form + ":field");
    if (r.normal_failures > 0) out.insert(r.form + ":normal");
    if (r.material_failures > 0) out.insert(r.form + ":material");
    if (r.image_off_fraction > kImageOffFraction) out.insert(r.form + ":image");
  }
  return out;
}

std::vector<std::string> parameter_bindings(const GeneratedScene& scene) {
  std::vector<std::string> out;
  for (const auto& [name, value] : scene.parameters) out.push_back(fmt::format("{}={:.9g}", name, value));
  return out;
}

Outcome run_scene(const std::string& source, const std::vector<std::string>& parameters, const RunOptions& options) {
  Outcome out;
  // The reference's module: the front end and only the passes every form
  // runs (the distortion guards, the step scale), in world coordinates, and
  // the field as written (no local-step-scale: every form divides it its own
  // way, see divided_by below).
  CompileOutput ref = compile(source, parameters, Backend::Specialized, false, false, codegen::Kernel::Render, false);
  if (!ref.ok || !ref.module) {
    out.compile_error = ref.diagnostics;
    return out;
  }
  std::vector<double> values;
  for (const ir::Parameter& p : ref.module->parameters) values.push_back(double(float(p.value)));
  const ir::Module m = ir::bind_parameters(*ref.module, values);
  const double lipschitz = m.settings.step_scale > 0 ? 1.0 / m.settings.step_scale : 1.0;

  // The picture, though, is what the scene means with the passes every form
  // runs, local-step-scale included: a divided field reaches the hit
  // tolerance sooner, so rays that graze a divided object within L times the
  // tolerance hit it in every form. Each form is held to the reference
  // tracing its own tree (world coordinates, converged): -O divides on its
  // balanced union tree, -O0 on the chain as written, and where a ray grazes
  // a plane at the horizon the two hit it at visibly different depths
  // (seed 3396). The field checks below hold each division to its bound.
  std::optional<Picture> pictures[2];  // by the forms' `optimize`
  for (bool optimize : {false, true}) {
    CompileOutput traced = compile(source, parameters, Backend::Specialized, optimize, false, codegen::Kernel::Render);
    if (!traced.ok || !traced.module) {
      out.compile_error = traced.diagnostics;
      return out;
    }
    pictures[optimize] = picture_of(ir::bind_parameters(*traced.module, values), options);
  }
  const reference::TraceImage& image = pictures[false]->image;
  if (!options.image_dir.empty()) {
    write_reference_picture(std::filesystem::path(options.image_dir) / "reference-O0.png", image);
    write_reference_picture(std::filesystem::path(options.image_dir) / "reference-O.png", pictures[true]->image);
  }
  const std::vector<ir::Vec3> points = sample_points(m, image, options.uniform_points, hash_text(source));
  std::vector<ReferenceAt> expected;
  expected.reserve(points.size());
  for (const ir::Vec3& p : points) expected.push_back(reference_at(m, p, 1e-5 * (1 + reach_of(p))));
  // Half precision rounds a point by about 2^-11 of its reach: a field that
  // jumps (a repetition's cells) is compared over that wider neighbourhood.
  std::vector<ReferenceAt> expected_half;
  if (m.settings.precision == ir::Precision::Fp16)
    for (const ir::Vec3& p : points) expected_half.push_back(reference_at(m, p, 4.0 / 2048 * (1 + reach_of(p))));

  // The compiler's own evaluator (analysis/field.h, which prunes grid cells
  // and checks the view) against the reference: both in double, so within
  // rounding of each other.
  {
    FormReport report;
    report.form = "analysis";
    report.image_off_fraction = -1;
    std::size_t shown = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const ReferenceAt& r = expected[i];
      const double d = analysis::field_distance(m, points[i]);
      const double tolerance = kAnalysisTolerance * (1 + std::abs(r.centre.distance) + reach_of(points[i]));
      const double error = std::isfinite(d) ? std::max({0.0, r.low - d, d - r.high}) : INFINITY;
      ++report.points;
      report.max_difference = std::max(report.max_difference, std::abs(d - r.centre.distance));
      report.max_field_error = std::max(report.max_field_error, error);
      report.max_field_error_scaled = std::max(report.max_field_error_scaled, error / tolerance);
      if (!(error <= tolerance)) {
        ++report.field_failures;
        if (shown++ < kFailuresShownPerKind)
          out.failures.push_back(fmt::format("analysis: distance at ({:.6g}, {:.6g}, {:.6g}) is {:.12g}, the reference's {:.12g}",
                                             points[i].x, points[i].y, points[i].z, d, r.centre.distance));
      }
    }
    out.forms.push_back(report);
  }

  std::vector<std::vector<rt::FieldSample>> fields;
  for (const Form& form : kForms) {
    CompileOutput probe = compile(source, parameters, form.backend, form.optimize, true, codegen::Kernel::FieldProbe);
    CompileOutput render = compile(source, parameters, form.backend, form.optimize, true, codegen::Kernel::Render);
    if (!probe.ok || !render.ok || !probe.module || !render.module) {
      out.compile_error = fmt::format("{}: {}{}", form.name, probe.diagnostics, render.diagnostics);
      return out;
    }
    FormReport report;
    report.form = form.name;
    const ir::Vec3 origin = probe.module->world_origin;
    std::vector<std::array<float, 3>> shader_points;
    for (const ir::Vec3& p : points)
      shader_points.push_back({float(p.x - origin.x), float(p.y - origin.y), float(p.z - origin.z)});
    {
      rt::ComputePipeline pipeline(context(), probe.spirv, rt::bindings_for(probe.scene_buffer));
      rt::Renderer renderer(context(), pipeline, probe.scene_buffer);
      renderer.set_parameters(parameter_push_values(*probe.module));
      fields.push_back(renderer.probe(shader_points, kNormalStep));
    }
    const std::vector<rt::FieldSample>& got = fields.back();
    // The local-step-scale pass (every form runs it; -O on its balanced
    // union tree, -O0 on the chain as written) divides operands' distances
    // by their Lipschitz bounds instead of the march dividing every step:
    // the same surfaces, a field nearer 0 by at most the largest product of
    // divisions on a path to the root. Min, max and the transforms keep that
    // order, so the form's value lies between the reference's and the
    // reference's over that factor. (Not the ratio of the step scales: a
    // division under a bend gains the step less than it divides, seed 5846.)
    const double divided_by = largest_division(*probe.module);
    // `precision fp16` evaluates the field in half precision (the interpreter
    // ignores it): the tolerance is in half-precision spacings, and normals
    // and materials, which a difference step of 1e-3 and the nearest
    // operand's choice make noise at that precision, are not compared (the
    // sweep measures fp16's shading error: grammar/reference.md).
    const bool half = form.backend == Backend::Specialized && probe.module->settings.precision == ir::Precision::Fp16;
    const double relative = half ? kHalfRelative : kRelative;
    std::size_t shown[3] = {0, 0, 0};
    auto fail = [&](int kind, std::string line) {
      if (shown[kind]++ < kFailuresShownPerKind) out.failures.push_back(fmt::format("{}: {}", form.name, line));
    };
    // A divided field keeps the surfaces, not the places off them where one
    // operand overtakes another: a divided form's normals and materials are
    // held to the reference evaluating the form's own IR (its frame, its
    // divisions), which tests the code generator for them.
    const bool own_shading = divided_by > 1 && !half;
    const ir::Module own = own_shading ? ir::bind_parameters(*probe.module, values) : ir::Module{};
    for (std::size_t i = 0; i < points.size(); ++i) {
      const ReferenceAt& r = half ? expected_half[i] : expected[i];
      const rt::FieldSample& g = got[i];
      const ir::Vec3& p = points[i];
      ++report.points;
      const double reach = reach_of({p.x - origin.x, p.y - origin.y, p.z - origin.z});
      const double tolerance = kAbsolute + relative * lipschitz * (std::abs(r.centre.distance) + reach);
      const double low = r.low > 0 ? r.low / divided_by : r.low, high = r.high < 0 ? r.high / divided_by : r.high;
      const double error = std::isfinite(g.distance)
                               ? std::max({0.0, low - double(g.distance), double(g.distance) - high})
                               : INFINITY;
      if (std::isfinite(g.distance))
        report.max_difference = std::max(report.max_difference, std::abs(double(g.distance) - r.centre.distance));
      report.max_field_error = std::max(report.max_field_error, error);
      report.max_field_error_scaled = std::max(report.max_field_error_scaled, error / tolerance);
      if (!(error <= tolerance)) {
        ++report.field_failures;
        fail(0, fmt::format("distance at ({:.6g}, {:.6g}, {:.6g}) is {:.9g}, the reference's {:.9g} (range {:.9g} .. {:.9g}, "
                            "tolerance {:.3g})",
                            p.x, p.y, p.z, g.distance, r.centre.distance, low, high, tolerance));
        continue;
      }
      if (half) continue;
      const ReferenceAt shading = own_shading ? reference_at(own, {p.x - origin.x, p.y - origin.y, p.z - origin.z}, 1e-5 * (1 + reach), 0.5 / divided_by) : r;
      if (shading.smooth_normal && std::abs(shading.centre.distance) < 0.1) {
        ++report.normals_checked;
        const ir::Vec3 n{g.normal[0], g.normal[1], g.normal[2]};
        if (!(dot(n, unit(shading.centre.gradient)) >= kNormalCosine)) {
          ++report.normal_failures;
          const ir::Vec3 e = unit(shading.centre.gradient);
          fail(1, fmt::format("normal at ({:.6g}, {:.6g}, {:.6g}) is ({:.4f}, {:.4f}, {:.4f}), the reference's ({:.4f}, {:.4f}, {:.4f})",
                              p.x, p.y, p.z, n.x, n.y, n.z, e.x, e.y, e.z));
        }
      }
      if (shading.steady_material) {
        ++report.materials_checked;
        const ir::Vec3& e = shading.centre.blended.diffuse;
        if (std::abs(g.diffuse[0] - e.x) > kDiffuseTolerance || std::abs(g.diffuse[1] - e.y) > kDiffuseTolerance ||
            std::abs(g.diffuse[2] - e.z) > kDiffuseTolerance) {
          ++report.material_failures;
          fail(2, fmt::format("diffuse at ({:.6g}, {:.6g}, {:.6g}) is ({:.4f}, {:.4f}, {:.4f}), the reference's ({:.4f}, {:.4f}, {:.4f})",
                              p.x, p.y, p.z, g.diffuse[0], g.diffuse[1], g.diffuse[2], e.x, e.y, e.z));
        }
      }
    }
    report.image_off_fraction = -1;
    // A half-precision picture is the approximation the sweep measures
    // (7 % of pixels visibly off in grammar/reference.md's table): its field
    // is held to half-precision spacings above, its image to nothing here.
    if (options.images && !half) {
      rt::ComputePipeline pipeline(context(), render.spirv, rt::bindings_for(render.scene_buffer));
      rt::Renderer renderer(context(), pipeline, render.scene_buffer);
      renderer.set_parameters(parameter_push_values(*render.module));
      const rt::Frame normals = renderer.render(options.image_width, options.image_height, iface::kViewNormal);
      // A ray that runs out of steps is shaded at its closest approach, by
      // design and with a warning (sdfr, the viewer's overlay); the
      // converged reference goes on marching, so where a grazing ray threads
      // an infinite repetition towards the horizon the two answer different
      // questions (seeds 2899, 8682). Those pixels are left out and counted.
      const std::vector<bool> exhausted =
          exhausted_pixels(renderer.render(options.image_width, options.image_height, iface::kViewExhausted));
      const Picture& expected_picture = *pictures[form.optimize];
      const extremes::Agreement agreement = extremes::agree_with_reference(
          normals, expected_picture.image, expected_picture.module, expected_picture.normal_defined, exhausted);
      report.image_off_fraction = agreement.fraction();
      report.image_exhausted_fraction =
          double(std::count(exhausted.begin(), exhausted.end(), true)) / double(std::max<std::size_t>(1, exhausted.size()));
      if (!options.image_dir.empty()) write_pictures(options.image_dir, form.name, normals, agreement.off_mask, exhausted);
      if (report.image_off_fraction > kImageOffFraction)
        out.failures.push_back(fmt::format("{}: {:.1f} % of the {}x{} image is more than one pixel off the reference (normal view)",
                                           form.name, 100 * report.image_off_fraction, options.image_width,
                                           options.image_height));
    }
    if (report.field_failures > 0)
      out.failures.push_back(fmt::format("{}: {} of {} distances disagree with the reference", form.name, report.field_failures,
                                         report.points));
    out.forms.push_back(report);
  }
  for (std::size_t a = 0; a < fields.size(); ++a)
    for (std::size_t b = a + 1; b < fields.size(); ++b) {
      double worst = 0;
      for (std::size_t i = 0; i < points.size(); ++i)
        worst = std::max(worst, double(std::abs(fields[a][i].distance - fields[b][i].distance)));
      out.pair_max_difference.push_back({fmt::format("{} vs {}", kForms[a].name, kForms[b].name), worst});
    }
  if (!context().validation_messages().empty())
    out.failures.push_back("the validation layer reported: " + context().validation_messages().front());
  out.compiled = true;
  return out;
}

}  // namespace sdfc::differential
