// The compile-time grid (codegen/grid_build.h): inside every cell the pruned
// list's minimum is the whole union's field, for every value of a live
// parameter; an empty cell's and the outside's stand-ins never exceed the
// distance. Checked with the CPU reference at random points, not with the
// rule's own bounds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include <fmt/format.h>

#include "analysis/bounds.h"
#include "analysis/lipschitz.h"
#include "codegen/grid_build.h"
#include "driver/compile.h"
#include "evaluator.h"
#include "ir/primitives.h"
#include "scene_helpers.h"

namespace sdfc {
namespace {

// Random shapes at random places, rotations and sizes, with a smooth-blended
// cluster, an inexact ellipsoid, a twisted box (Lipschitz bound above 1) and
// a plane the grid cannot hold.
std::string scattered_scene(int count, const std::string& extra = "") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  std::string s = "camera { position 0 12 -30; target 0 0 0 }\nrender { max_steps 300 }\n"
                  "directional_light { direction -0.3 -1 0.4; shadows on }\nplane { position 0 -1 0 }\n" + extra;
  const char* shapes[] = {"sphere {{ radius {0:.3f}", "box {{ size {0:.3f} {1:.3f} {0:.3f}", "torus {{ radius {0:.3f}; tube {1:.3f}",
                          "capsule {{ height {2:.3f}; radius {1:.3f}", "ellipsoid {{ size {2:.3f} {0:.3f} {1:.3f}"};
  for (int i = 0; i < count; ++i) {
    const double size = 0.3 + u(rng);
    s += fmt::format(fmt::runtime(shapes[i % 5]), size, size * 0.4, size * 1.5);
    s += fmt::format("; rotate {} {} {}; position {:.3f} {:.3f} {:.3f} }}\n", int(u(rng) * 180), int(u(rng) * 180), int(u(rng) * 180),
                     -12 + 24 * u(rng), 3 * u(rng), -12 + 24 * u(rng));
  }
  s += "group { position 3 2 1; sphere { radius 0.8 } sphere { radius 0.6; position 0.9 0.3 0; blend smooth 0.4 } }\n";
  s += "box { size 0.5 2 0.5; twist 40 y; position -4 1 3 }\n";
  return s;
}

ir::Module optimized_module(const std::string& scene) {
  CompileOptions options;
  options.stop_after_glsl = true;
  options.includes = false;
  CompileOutput out = compile_source("grid.sdf", scene, options);
  EXPECT_TRUE(out.ok) << out.diagnostics;
  return *out.module;
}

// The root's union operands, in order.
std::vector<ir::NodeId> union_operands(const ir::Module& m, ir::NodeId id) {
  const ir::Node& n = m.node(id);
  if (n.op != ir::Op::Union) return {id};
  std::vector<ir::NodeId> a = union_operands(m, n.operands[0]), b = union_operands(m, n.operands[1]);
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

struct Built {
  std::vector<ir::NodeId> operands;
  codegen::UnionGrid grid;
};

Built build(const ir::Module& m) {
  Built b;
  b.operands = union_operands(m, m.root);
  const std::vector<double> lipschitz = analysis::lipschitz_bounds(ir::bind_at_extremes(m)).bound;
  std::optional<codegen::UnionGrid> grid =
      codegen::build_union_grid(m, codegen::classify_grid_operands(m, b.operands, analysis::bounding_spheres(m), lipschitz));
  EXPECT_TRUE(grid.has_value());
  if (grid) b.grid = std::move(*grid);
  return b;
}

ir::Vec3 in_cell(const codegen::UnionGrid& g, std::size_t cell, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  const std::size_t x = cell % g.dims[0], y = cell / g.dims[0] % g.dims[1], z = cell / (std::size_t{g.dims[0]} * g.dims[1]);
  return {g.lo.x + (x + u(rng)) * g.cell, g.lo.y + (y + u(rng)) * g.cell, g.lo.z + (z + u(rng)) * g.cell};
}

double gridded_minimum(const ir::Module& m, const codegen::UnionGrid& g, std::span<const std::uint32_t> which, ir::Vec3 p) {
  double d = INFINITY;
  for (std::uint32_t i : which) d = std::min(d, reference::distance_of(m, g.operands[i].id, p));
  return d;
}

std::vector<std::uint32_t> all_of(const codegen::UnionGrid& g) {
  std::vector<std::uint32_t> all(g.operands.size());
  for (std::uint32_t i = 0; i < all.size(); ++i) all[i] = i;
  return all;
}

TEST(Grid, ThePlaneStaysInlineAndEveryOtherOperandIsGridded) {
  const ir::Module m = optimized_module(scattered_scene(60));
  Built b = build(m);
  ASSERT_EQ(b.grid.inline_operands.size(), 1u);
  EXPECT_EQ(m.node(b.grid.inline_operands[0]).op, ir::Op::Transform);  // the placed plane
  EXPECT_EQ(b.grid.operands.size() + 1, b.operands.size());
  for (std::size_t s = 0; s < b.grid.slot_count(); ++s) {
    std::span<const std::uint32_t> list = b.grid.slot(s);
    EXPECT_TRUE(std::is_sorted(list.begin(), list.end()));
    for (std::uint32_t i : list) ASSERT_LT(i, b.grid.operands.size());
  }
  EXPECT_GT(b.grid.empty_cells(), 0u);
  EXPECT_LT(b.grid.entries.size(), b.grid.cell_count() * b.grid.operands.size() / 4) << "the lists should be pruned";
}

// Inside a cell with a list, the list's minimum is the field of all the
// gridded operands, exactly: a dropped operand is never the nearest there.
TEST(Grid, EveryCellsListGivesTheWholeUnionsField) {
  const ir::Module m = optimized_module(scattered_scene(80));
  Built b = build(m);
  const std::vector<std::uint32_t> all = all_of(b.grid);
  std::mt19937 rng(11);
  std::size_t checked = 0, differ = 0;
  for (std::size_t c = 0; c < b.grid.cell_count(); ++c) {
    if (b.grid.is_empty(c)) continue;
    const int split = b.grid.split[c];
    for (int k = 0; k < 3 * split * split * split; ++k) {  // split cells: about 3 points per sub-cell
      const ir::Vec3 p = in_cell(b.grid, c, rng);
      ASSERT_EQ(b.grid.cell_of(p), c);
      const double full = gridded_minimum(m, b.grid, all, p), pruned = gridded_minimum(m, b.grid, b.grid.list_at(p), p);
      ++checked;
      if (full != pruned) {
        ++differ;
        ADD_FAILURE() << fmt::format("cell {} at ({}, {}, {}): full {} pruned {}", c, p.x, p.y, p.z, full, pruned);
      }
      if (differ > 5) return;
    }
  }
  EXPECT_GT(checked, 1000u);
}

// Near the surfaces, where normals are sampled: points a little off every
// operand's bounding sphere and inside it, in a regular grid of objects whose
// distances tie often.
TEST(Grid, PointsNearTheSurfacesGetTheWholeUnionsField) {
  std::string scene = "camera { position 9 16 -10; target 9 0 14; fov 60 }\nplane { }\n";
  for (int i = 0; i < 150; ++i)
    scene += fmt::format("{}; position {} 0.7 {} }}\n", i % 2 ? "box { size 1.2" : "sphere { radius 0.7", 2 * (i % 10), 2 * (i / 10));
  const ir::Module m = optimized_module(scene);
  Built b = build(m);
  const std::vector<std::uint32_t> all = all_of(b.grid);
  std::mt19937 rng(19);
  std::normal_distribution<double> n(0, 1);
  std::size_t differ = 0;
  for (const codegen::GridOperand& o : b.grid.operands) {
    for (int k = 0; k < 40; ++k) {
      ir::Vec3 dir{n(rng), n(rng), n(rng)};
      const double len = std::hypot(dir.x, dir.y, dir.z), r = o.sphere.radius * (0.5 + 0.6 * (k % 20) / 20.0);
      const ir::Vec3 p{o.sphere.center.x + dir.x / len * r, o.sphere.center.y + dir.y / len * r, o.sphere.center.z + dir.z / len * r};
      if (!b.grid.contains(p)) continue;
      const std::size_t c = b.grid.cell_of(p);
      const double full = gridded_minimum(m, b.grid, all, p), pruned = gridded_minimum(m, b.grid, b.grid.list_at(p), p);
      if (full != pruned && ++differ < 5)
        ADD_FAILURE() << fmt::format("cell {} at ({}, {}, {}): full {} pruned {}", c, p.x, p.y, p.z, full, pruned);
    }
  }
  EXPECT_EQ(differ, 0u);
}

// An empty cell and the outside of the box stand in a lower bound of the
// distance: never above the field of an exact operand.
TEST(Grid, EmptyCellsAndTheOutsideNeverOverstepTheDistance) {
  const ir::Module m = optimized_module(scattered_scene(80));
  Built b = build(m);
  std::vector<std::uint32_t> exact;  // exact fields: there, the field is the distance
  for (std::uint32_t i = 0; i < b.grid.operands.size(); ++i)
    if (b.grid.operands[i].sphere_slack == 0) exact.push_back(i);
  ASSERT_GT(exact.size(), b.grid.operands.size() / 2);
  std::mt19937 rng(13);
  std::size_t checked = 0;
  for (std::size_t c = 0; c < b.grid.cell_count(); ++c) {
    if (!b.grid.is_empty(c)) continue;
    const ir::Vec3 p = in_cell(b.grid, c, rng);
    const double x = (p.x - b.grid.lo.x) / b.grid.cell, y = (p.y - b.grid.lo.y) / b.grid.cell, z = (p.z - b.grid.lo.z) / b.grid.cell;
    auto edge = [](double f) { return std::min(f - std::floor(f), std::floor(f) + 1 - f); };
    const double stand_in = b.grid.clearance + std::min({edge(x), edge(y), edge(z)}) * b.grid.cell;
    EXPECT_LE(stand_in, gridded_minimum(m, b.grid, exact, p));
    ++checked;
  }
  EXPECT_GT(checked, 10u);
  std::uniform_real_distribution<double> u(-1, 1);
  const double span = b.grid.cell * std::max({b.grid.dims[0], b.grid.dims[1], b.grid.dims[2]});
  for (int k = 0; k < 500; ++k) {
    const ir::Vec3 centre{b.grid.lo.x + b.grid.dims[0] * b.grid.cell / 2, b.grid.lo.y + b.grid.dims[1] * b.grid.cell / 2,
                          b.grid.lo.z + b.grid.dims[2] * b.grid.cell / 2};
    const ir::Vec3 p{centre.x + span * u(rng), centre.y + span * u(rng), centre.z + span * u(rng)};
    if (b.grid.contains(p)) continue;
    auto axis = [](double v, double lo, double hi) { return std::max({lo - v, v - hi, 0.0}); };
    const double outside = std::hypot(axis(p.x, b.grid.lo.x, b.grid.lo.x + b.grid.dims[0] * b.grid.cell),
                                      axis(p.y, b.grid.lo.y, b.grid.lo.y + b.grid.dims[1] * b.grid.cell),
                                      axis(p.z, b.grid.lo.z, b.grid.lo.z + b.grid.dims[2] * b.grid.cell));
    EXPECT_LE(outside + b.grid.margin, gridded_minimum(m, b.grid, exact, p));
  }
}

// Live values: the grid is built once for the parameters' whole ranges. At
// their ends and in between, every cell's list still gives the whole field.
TEST(Grid, ALiveParameterSweptAcrossItsRangeNeverMakesAPrunedOperandMatter) {
  const std::string live =
      "param r { default 0.6; min 0.2; max 2.5 }\nparam x { default 0; min -6; max 6 }\n"
      "sphere { radius r; position x 1 0 }\nbox { size r r * 2 0.5; position 2 1 x }\n"
      "torus { radius r; tube 0.2; rotate 90 0 0; position -x 2 -2 }\n";
  const ir::Module m = optimized_module(scattered_scene(60, live));
  Built b = build(m);
  std::size_t live_gridded = 0;
  for (const codegen::GridOperand& o : b.grid.operands) live_gridded += !o.evaluable;
  EXPECT_EQ(live_gridded, 3u) << "the live shapes have exact fields: their spheres bound them";
  const std::vector<std::uint32_t> all = all_of(b.grid);
  std::mt19937 rng(17);
  for (const std::vector<double>& values : std::vector<std::vector<double>>{{0.2, -6}, {2.5, 6}, {2.5, -6}, {0.2, 6}, {1.1, 1.7}}) {
    const ir::Module bound = ir::bind_parameters(m, values);  // node ids are kept
    std::size_t differ = 0;
    for (std::size_t c = 0; c < b.grid.cell_count(); ++c) {
      if (b.grid.is_empty(c)) continue;
      const ir::Vec3 p = in_cell(b.grid, c, rng);
      const double full = gridded_minimum(bound, b.grid, all, p), pruned = gridded_minimum(bound, b.grid, b.grid.list_at(p), p);
      differ += full != pruned;
    }
    EXPECT_EQ(differ, 0u) << fmt::format("r = {}, x = {}", values[0], values[1]);
  }
}

// Coordinates far from the origin leave a float too few bits for cells this
// small: no grid, and the union stays a scene table.
TEST(Grid, CellsTooSmallForFloatsThereGiveNoGrid) {
  std::string s = "camera { position 0 0 -5 }\n";
  for (int i = 0; i < 10; ++i) s += fmt::format("sphere {{ radius 1e-4; position {} 1e6 0 }}\n", 1e-3 * i);
  CompileOptions options;
  options.stop_after_glsl = true;
  options.camera_relative = false;
  CompileOutput out = compile_source("far.sdf", s, options);
  ASSERT_TRUE(out.ok) << out.diagnostics;
  const ir::Module& m = *out.module;
  std::vector<ir::NodeId> operands = union_operands(m, m.root);
  const std::vector<double> lipschitz = analysis::lipschitz_bounds(m).bound;
  EXPECT_FALSE(codegen::build_union_grid(m, codegen::classify_grid_operands(m, operands, analysis::bounding_spheres(m), lipschitz)));
}

// The shader holds a grid only where asked, and `--emit grid` describes it.
TEST(Grid, TheShaderHasAGridAboveTheThresholdAndReportsIt) {
  const std::string scene = scattered_scene(200);
  CompileOptions options;
  options.stop_after_glsl = true;
  options.includes = false;
  options.scene_grids = codegen::GridChoice::Always;
  CompileOutput grid = compile_source("g.sdf", scene, options);
  ASSERT_TRUE(grid.ok) << grid.diagnostics;
  EXPECT_TRUE(test::has(grid.glsl, "void grid_union_0(vec3 p, inout float d)"));
  EXPECT_TRUE(test::has(grid.glsl, "grid_union_0(p, d"));
  EXPECT_FALSE(test::has(grid.glsl, "table_union("));
  EXPECT_TRUE(test::has(grid.grids.report, "grid 0: 202 operands in the grid, 1 kept inline"));
  EXPECT_GT(grid.grids.bytes, 0u);
  EXPECT_EQ(grid.grids.bytes, grid.scene_buffer.size());
  // Soft shadows read the field far from the surfaces: the union stays a table.
  std::string soft_scene = scene;
  soft_scene.replace(soft_scene.find("render { "), 9, "render { shadows soft; ");
  CompileOutput soft = compile_source("s.sdf", soft_scene, options);
  ASSERT_TRUE(soft.ok) << soft.diagnostics;
  EXPECT_FALSE(test::has(soft.glsl, "grid_union"));
  EXPECT_TRUE(test::has(soft.glsl, "table_union("));
  options.scene_grids = codegen::GridChoice::Off;
  CompileOutput table = compile_source("t.sdf", scene, options);
  ASSERT_TRUE(table.ok) << table.diagnostics;
  EXPECT_FALSE(test::has(table.glsl, "grid_union"));
  EXPECT_TRUE(test::has(table.glsl, "table_union("));
  EXPECT_TRUE(table.grids.report.empty());
}

}  // namespace
}  // namespace sdfc
