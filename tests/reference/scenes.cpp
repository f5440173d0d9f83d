#include "scenes.h"

#include <algorithm>
#include <stdexcept>

#include "diag/diagnostics.h"
#include "diag/source.h"
#include "lower/lower.h"
#include "passes/pipeline.h"
#include "syntax/parser.h"

namespace sdfc::reference::testing {

ir::Module scene(const std::string& text) {
  SourceFile file("test.sdf", text);
  Diagnostics diags;
  ast::File ast = parse(file, diags);
  std::optional<ir::Module> module;
  if (!diags.has_errors()) module = lower(ast, diags);
  if (diags.has_errors() || !module) throw std::runtime_error("scene does not compile:\n" + render_all(diags, file));
  // The passes that run at -O0 too define meaning (step scale, distortion
  // guards); the optimizations are left out so tests see the scene as written.
  // World coordinates, as the tests write them (no camera-relative shift).
  passes::PipelineOptions options;
  options.optimize = false;
  options.camera_relative = false;
  return passes::run_pipeline(std::move(*module), options).module;
}

ir::Module primitive(ir::Op op, std::initializer_list<double> params) {
  ir::Module m;
  m.materials.push_back({"default"});
  ir::Node n;
  n.op = op;
  std::size_t i = 0;
  for (double p : params) n.params[i++] = p;
  m.root = m.add(n);
  return m;
}

std::uint32_t material_index(const ir::Module& module, const std::string& name) {
  for (std::size_t i = 0; i < module.materials.size(); ++i)
    if (module.materials[i].name == name) return static_cast<std::uint32_t>(i);
  throw std::runtime_error("no material named " + name);
}

double box_distance(ir::Vec3 p, ir::Vec3 h) {
  ir::Vec3 nearest{std::clamp(p.x, -h.x, h.x), std::clamp(p.y, -h.y, h.y), std::clamp(p.z, -h.z, h.z)};
  double outside = norm(p - nearest);
  if (outside > 0) return outside;
  return -std::min({h.x - std::abs(p.x), h.y - std::abs(p.y), h.z - std::abs(p.z)});
}

std::vector<ir::Vec3> random_points(std::size_t count, double extent, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-extent, extent);
  std::vector<ir::Vec3> out(count);
  for (ir::Vec3& p : out) p = {u(rng), u(rng), u(rng)};
  return out;
}

std::vector<ir::Vec3> random_directions(std::size_t count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  std::vector<ir::Vec3> out(count);
  for (ir::Vec3& d : out) {
    do d = {g(rng), g(rng), g(rng)};
    while (norm(d) < 1e-6);
    d = unit(d);
  }
  return out;
}

}  // namespace sdfc::reference::testing
