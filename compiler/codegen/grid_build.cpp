#include "codegen/grid_build.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <thread>

#include "ir/node_fields.h"
#include "analysis/field.h"
#include "ir/affine.h"
#include "ir/primitives.h"

namespace sdfc::codegen {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Cells per gridded operand, and at most this many cells (4 bytes each plus
// their lists): enough that a list holds a few operands (see build_union_grid).
constexpr double kCellsPerOperand = 16;
constexpr double kMinCells = 64;
constexpr double kMaxCells = 1 << 18;
// Inner boxes of the build evaluate this many candidates (the nearest by
// their spheres) for the smallest upper bound; a cell evaluates them all.
constexpr std::size_t kInnerEvaluations = 4;
constexpr std::size_t kEvaluateAllBelow = 8;  // cells in a box
// A cell of more operands than this is cut into sub-cells, at most this many per axis.
constexpr std::size_t kRefineAbove = 6;
constexpr std::uint32_t kMaxSplit = 4;
constexpr double kMaxSlots = 1 << 22;

// field ≥ (distance to the node's bounding sphere) − slack, per node, for
// the operators whose bound analysis/bounds.cpp derives that way; infinity
// where no such bound follows (inexact primitives, distortions, non-uniform
// scales). One forward sweep: operands precede users in the arena.
std::vector<double> sphere_slacks(const ir::Module& m) {
  std::vector<double> slack(m.nodes().size(), kInf);
  for (std::size_t i = 0; i < m.nodes().size(); ++i) {
    const ir::Node& n = m.nodes()[i];
    auto of = [&](int operand) { return slack[n.operands[operand].index]; };
    if (ir::is_primitive(n.op)) {
      slack[i] = ir::primitive_facts(n.op).exact ? 0 : kInf;
      continue;
    }
    switch (n.op) {
      // The union's sphere encloses both operands' spheres; a blend lowers
      // min(a, b) by at most k/4, and its sphere grew by that much.
      case ir::Op::Union:
      case ir::Op::SmoothUnion:
      // max(a, b) ≥ each operand, and the sphere is one of theirs.
      case ir::Op::Intersect:
      case ir::Op::SmoothIntersect: slack[i] = std::max(of(0), of(1)); break;
      case ir::Op::Subtract:
      case ir::Op::SmoothSubtract:  // ≥ max(a, −b) ≥ a, and the sphere is a's
      case ir::Op::Round:           // d − r, the sphere grown by r
      case ir::Op::Onion:           // |d| − t ≥ d − t, the sphere grown by t
        slack[i] = of(0);
        break;
      case ir::Op::Transform: {
        // A rotation with a uniform scale σ and s = 1/σ moves distances and
        // spheres alike; any other matrix shrinks some distances more.
        Mat3 l;
        l = ir::transform_linear(n);
        const SingularValues sv = singular_values(l);
        const double s = ir::transform_scale(n);
        if (sv.smallest > 0 && sv.largest <= sv.smallest * (1 + 1e-9) && std::abs(s * sv.smallest - 1) <= 1e-9)
          slack[i] = s * of(0);
        break;
      }
      SDFC_PRIMITIVE_CASES case ir::Op::ChamferUnion: case ir::Op::StairsUnion: case ir::Op::ColumnsUnion:
      case ir::Op::GrooveSubtract: case ir::Op::TongueUnion: case ir::Op::Elongate: case ir::Op::Displace:
      case ir::Op::Twist: case ir::Op::Bend: case ir::Op::Repeat: case ir::Op::Mirror:
      case ir::Op::RepeatPolar: break;
    }
  }
  return slack;
}

// Whether no live value drives the node or anything below it.
std::vector<bool> without_live_values(const ir::Module& m) {
  std::vector<bool> constant(m.nodes().size(), true);
  for (std::size_t i = 0; i < m.nodes().size(); ++i) {
    const ir::Node& n = m.nodes()[i];
    bool c = !n.has_parameters();
    for (int k = 0; k < ir::operand_count(n.op); ++k) c = c && constant[n.operands[k].index];
    constant[i] = c;
  }
  return constant;
}

struct Box {
  ir::Vec3 lo, hi;
  ir::Vec3 centre() const { return {(lo.x + hi.x) / 2, (lo.y + hi.y) / 2, (lo.z + hi.z) / 2}; }
  double half_diagonal() const { return std::hypot(hi.x - lo.x, hi.y - lo.y, hi.z - lo.z) / 2; }
  // The distance from the box to p (0 inside). Coordinates stay below
  // ir::kLargestMagnitude: the squares cannot overflow (no std::hypot, which is slow).
  double distance(const ir::Vec3& p) const {
    auto axis = [](double v, double a, double b) { return std::max(std::max(a - v, v - b), 0.0); };
    const double x = axis(p.x, lo.x, hi.x), y = axis(p.y, lo.y, hi.y), z = axis(p.z, lo.z, hi.z);
    return std::sqrt(x * x + y * y + z * z);
  }
};

class Builder {
 public:
  Builder(const ir::Module& m, UnionGrid& grid, double pad, double tolerance)
      : m_(m), g_(grid), pad_(pad), tolerance_(tolerance),
        // At most kMaxSlots lists however many cells split: the memory stays bounded.
        max_split_(static_cast<std::uint32_t>(std::clamp(std::floor(std::cbrt(kMaxSlots / static_cast<double>(grid.cell_count()))), 1.0,
                                                         static_cast<double>(kMaxSplit)))),
        lists_(grid.cell_count()) {}

  void mark_occupied() {
    occupied_.assign(g_.cell_count(), false);
    for (const GridOperand& o : g_.operands) {
      const double reach = o.sphere.radius + g_.clearance;  // clearance includes the float margin
      std::array<std::uint32_t, 3> first{}, last{};
      const double c[3] = {o.sphere.center.x, o.sphere.center.y, o.sphere.center.z};
      const double lo[3] = {g_.lo.x, g_.lo.y, g_.lo.z};
      for (int a = 0; a < 3; ++a) {
        const double from = std::floor((c[a] - reach - lo[a]) / g_.cell), to = std::floor((c[a] + reach - lo[a]) / g_.cell);
        first[a] = static_cast<std::uint32_t>(std::clamp(from, 0.0, double(g_.dims[a] - 1)));
        last[a] = static_cast<std::uint32_t>(std::clamp(to, 0.0, double(g_.dims[a] - 1)));
      }
      for (std::uint32_t z = first[2]; z <= last[2]; ++z)
        for (std::uint32_t y = first[1]; y <= last[1]; ++y)
          for (std::uint32_t x = first[0]; x <= last[0]; ++x)
            if (cell_box(x, y, z, x + 1, y + 1, z + 1).distance(o.sphere.center) <= reach) occupied_[index(x, y, z)] = true;
    }
  }

  // The cells [from, to) with these candidates (ascending indices into
  // operands). The first `parallel_levels` levels build their first half
  // on a thread of its own: cells are disjoint, the rest is read-only.
  void build(std::array<std::uint32_t, 3> from, std::array<std::uint32_t, 3> to, const std::vector<std::uint32_t>& candidates,
             int parallel_levels = 0) {
    if (!any_occupied(from, to)) return;
    const bool single = to[0] - from[0] == 1 && to[1] - from[1] == 1 && to[2] - from[2] == 1;
    const Box box = cell_box(from[0], from[1], from[2], to[0], to[1], to[2]);
    // Small boxes evaluate every candidate that may matter, as cells do:
    // operands whose spheres are loose (tall, thin) drop out before the cells.
    const std::size_t cells = std::size_t{to[0] - from[0]} * (to[1] - from[1]) * (to[2] - from[2]);
    std::vector<std::uint32_t> kept = prune(box, candidates, cells <= kEvaluateAllBelow);
    if (single) {
      refine(from, kept);
      return;
    }
    int axis = 0;  // split the longest side in two
    for (int a = 1; a < 3; ++a)
      if (to[a] - from[a] > to[axis] - from[axis]) axis = a;
    std::array<std::uint32_t, 3> mid_to = to, mid_from = from;
    mid_to[axis] = mid_from[axis] = from[axis] + (to[axis] - from[axis]) / 2;
    if (parallel_levels > 0) {
      std::thread first([&] { build(from, mid_to, kept, parallel_levels - 1); });
      build(mid_from, to, kept, parallel_levels - 1);
      first.join();
      return;
    }
    build(from, mid_to, kept);
    build(mid_from, to, kept);
  }

  void finish() {
    g_.first_slot.assign(1, 0);
    g_.slot_first.assign(1, 0);
    g_.split.resize(g_.cell_count());
    for (std::size_t c = 0; c < lists_.size(); ++c) {
      g_.split[c] = static_cast<std::uint8_t>(std::lround(std::cbrt(static_cast<double>(std::max<std::size_t>(lists_[c].size(), 1)))));
      for (const auto& list : lists_[c]) {
        g_.entries.insert(g_.entries.end(), list.begin(), list.end());
        g_.slot_first.push_back(static_cast<std::uint32_t>(g_.entries.size()));
      }
      if (lists_[c].empty()) g_.slot_first.push_back(static_cast<std::uint32_t>(g_.entries.size()));  // an empty cell's one empty list
      g_.first_slot.push_back(static_cast<std::uint32_t>(g_.slot_first.size() - 1));
    }
  }

 private:
  // A cell whose list is long is cut into s³ sub-cells with a list each
  // (pruned from the cell's): dense regions get finer cells, sparse ones
  // keep the coarse grid.
  void refine(std::array<std::uint32_t, 3> at, std::vector<std::uint32_t> kept) {
    std::vector<std::vector<std::uint32_t>>& lists = lists_[index(at[0], at[1], at[2])];
    const std::uint32_t s = kept.size() <= kRefineAbove ? 1u
                            : std::min<std::uint32_t>(max_split_, static_cast<std::uint32_t>(std::ceil(std::cbrt(kept.size() / 2.0))));
    if (s == 1) {
      lists.push_back(std::move(kept));
      return;
    }
    const double step = g_.cell / s, c = g_.cell;
    for (std::uint32_t z = 0; z < s; ++z)
      for (std::uint32_t y = 0; y < s; ++y)
        for (std::uint32_t x = 0; x < s; ++x) {
          const ir::Vec3 lo{g_.lo.x + at[0] * c + x * step, g_.lo.y + at[1] * c + y * step, g_.lo.z + at[2] * c + z * step};
          const Box box{{lo.x - pad_, lo.y - pad_, lo.z - pad_}, {lo.x + step + pad_, lo.y + step + pad_, lo.z + step + pad_}};
          lists.push_back(prune(box, kept, true));
        }
  }

  std::size_t index(std::uint32_t x, std::uint32_t y, std::uint32_t z) const {
    return x + std::size_t{g_.dims[0]} * (y + std::size_t{g_.dims[1]} * z);
  }

  // Cells [x0, x1) × [y0, y1) × [z0, z1), grown by the float margin.
  Box cell_box(std::uint32_t x0, std::uint32_t y0, std::uint32_t z0, std::uint32_t x1, std::uint32_t y1, std::uint32_t z1) const {
    const double c = g_.cell;
    return {{g_.lo.x + x0 * c - pad_, g_.lo.y + y0 * c - pad_, g_.lo.z + z0 * c - pad_},
            {g_.lo.x + x1 * c + pad_, g_.lo.y + y1 * c + pad_, g_.lo.z + z1 * c + pad_}};
  }

  bool any_occupied(std::array<std::uint32_t, 3> from, std::array<std::uint32_t, 3> to) const {
    for (std::uint32_t z = from[2]; z < to[2]; ++z)
      for (std::uint32_t y = from[1]; y < to[1]; ++y)
        for (std::uint32_t x = from[0]; x < to[0]; ++x)
          if (occupied_[index(x, y, z)]) return true;
    return false;
  }

  // The candidates that can be the nearest somewhere in `box` (the rule in grid_build.h).
  std::vector<std::uint32_t> prune(const Box& box, const std::vector<std::uint32_t>& candidates, bool evaluate_all) {
    const ir::Vec3 centre = box.centre();
    const double h = box.half_diagonal();
    // Scratch, per thread (build's threads share the builder).
    thread_local std::vector<double> lower_, upper_, gap_;
    thread_local std::vector<std::size_t> order_;
    lower_.resize(candidates.size());
    gap_.resize(candidates.size());
    upper_.assign(candidates.size(), kInf);
    for (std::size_t k = 0; k < candidates.size(); ++k) {
      const GridOperand& o = g_.operands[candidates[k]];
      gap_[k] = box.distance(o.sphere.center) - o.sphere.radius;  // to the sphere: a lower bound of the distance
      lower_[k] = std::isfinite(o.sphere_slack) ? gap_[k] - o.sphere_slack : -kInf;
    }
    auto evaluate = [&](std::size_t k) {
      const GridOperand& o = g_.operands[candidates[k]];
      const double d = analysis::field_distance(m_, o.id, centre);
      lower_[k] = std::max(lower_[k], d - o.lipschitz * h);
      upper_[k] = d + o.lipschitz * h;
    };
    if (evaluate_all) {
      // Nearest by the sphere bound first: once that bound is above the
      // smallest upper bound so far, the rest are dropped unevaluated.
      order_.clear();
      for (std::size_t k = 0; k < candidates.size(); ++k)
        if (g_.operands[candidates[k]].evaluable) order_.push_back(k);
      std::sort(order_.begin(), order_.end(), [&](std::size_t a, std::size_t b) { return lower_[a] < lower_[b]; });
      double smallest = kInf;
      for (std::size_t k : order_) {
        if (lower_[k] > smallest + tolerance_) break;
        evaluate(k);
        smallest = std::min(smallest, upper_[k]);
      }
    } else {
      // The few nearest by their spheres give a small enough upper bound.
      order_.clear();
      for (std::size_t k = 0; k < candidates.size(); ++k)
        if (g_.operands[candidates[k]].evaluable) order_.push_back(k);
      auto nearer = [&](std::size_t a, std::size_t b) { return gap_[a] < gap_[b]; };
      const std::size_t n = std::min(order_.size(), kInnerEvaluations);
      std::partial_sort(order_.begin(), order_.begin() + static_cast<std::ptrdiff_t>(n), order_.end(), nearer);
      for (std::size_t j = 0; j < n; ++j) evaluate(order_[j]);
    }
    const double smallest_upper = *std::min_element(upper_.begin(), upper_.end());
    std::vector<std::uint32_t> kept;
    for (std::size_t k = 0; k < candidates.size(); ++k)
      if (lower_[k] <= smallest_upper + tolerance_) kept.push_back(candidates[k]);
    return kept;
  }

  const ir::Module& m_;
  UnionGrid& g_;
  double pad_, tolerance_;
  std::uint32_t max_split_;
  std::vector<std::vector<std::vector<std::uint32_t>>> lists_;  // per cell, its sub-cells' lists (none: empty)
  std::vector<bool> occupied_;
};

// A cubic cell for about `target` cells over a box of these sides.
double cell_for(const std::array<double, 3>& sides, double target) {
  double volume = 1;
  for (double s : sides) volume *= s;
  double cell = std::cbrt(volume / target);
  for (int i = 0; i < 64; ++i) {  // thin boxes have fewer cells than the volume says: shrink until near the target
    double cells = 1;
    for (double s : sides) cells *= std::max(1.0, std::ceil(s / cell));
    if (cells > target * 1.25) cell *= 1.05;
    else if (cells < target / 1.25) cell /= 1.05;
    else break;
  }
  return cell;
}

}  // namespace

bool UnionGrid::contains(ir::Vec3 p) const {
  return p.x >= lo.x && p.y >= lo.y && p.z >= lo.z && p.x <= lo.x + dims[0] * cell && p.y <= lo.y + dims[1] * cell &&
         p.z <= lo.z + dims[2] * cell;
}

std::size_t UnionGrid::cell_of(ir::Vec3 p) const {
  auto axis = [&](double v, double l, std::uint32_t n) {
    return static_cast<std::size_t>(std::clamp(std::floor((v - l) / cell), 0.0, double(n - 1)));
  };
  return axis(p.x, lo.x, dims[0]) + dims[0] * (axis(p.y, lo.y, dims[1]) + dims[1] * axis(p.z, lo.z, dims[2]));
}

std::span<const std::uint32_t> UnionGrid::list_at(ir::Vec3 p) const {
  const std::size_t c = cell_of(p);
  const std::uint32_t s = split[c];
  if (s == 1) return slot(first_slot[c]);
  const std::size_t x = c % dims[0], y = c / dims[0] % dims[1], z = c / (std::size_t{dims[0]} * dims[1]);
  auto sub = [&](double v, double l, std::size_t i) {
    return static_cast<std::uint32_t>(std::clamp(std::floor(((v - l) / cell - static_cast<double>(i)) * s), 0.0, s - 1.0));
  };
  return slot(first_slot[c] + sub(p.x, lo.x, x) + s * (sub(p.y, lo.y, y) + s * sub(p.z, lo.z, z)));
}

std::size_t UnionGrid::empty_cells() const {
  std::size_t empty = 0;
  for (std::size_t c = 0; c < cell_count(); ++c) empty += is_empty(c);
  return empty;
}

std::size_t UnionGrid::refined_cells() const {
  std::size_t refined = 0;
  for (std::uint8_t s : split) refined += s > 1;
  return refined;
}

std::size_t UnionGrid::longest_list() const {
  std::size_t longest = 0;
  for (std::size_t s = 0; s + 1 < slot_first.size(); ++s) longest = std::max<std::size_t>(longest, slot(s).size());
  return longest;
}

GridCandidates classify_grid_operands(const ir::Module& m, std::span<const ir::NodeId> operands,
                                      const std::vector<analysis::BoundingSphere>& spheres,
                                      const std::vector<double>& lipschitz) {
  const std::vector<double> slack = sphere_slacks(m);
  const std::vector<bool> constant = without_live_values(m);
  GridCandidates out;
  for (ir::NodeId id : operands) {
    GridOperand o{id, spheres[id.index], lipschitz[id.index], slack[id.index], constant[id.index]};
    if (o.sphere.bounded() && std::isfinite(o.lipschitz) && (o.evaluable || std::isfinite(o.sphere_slack)))
      out.gridded.push_back(o);
    else
      out.kept_inline.push_back(id);
  }
  return out;
}

std::optional<UnionGrid> build_union_grid(const ir::Module& m, GridCandidates candidates) {
  const auto start = std::chrono::steady_clock::now();
  if (candidates.gridded.size() < 2) return std::nullopt;
  // A soft shadow's penumbra (min of softness × d / t along the ray) reads
  // the field far from every surface, out to t / softness: a stand-in there
  // would darken it (rings on the floor), and a box and clearance that wide
  // would hold every operand in every cell. Such scenes keep their table.
  if (m.settings.shadows == ir::ShadowKind::Soft &&
      std::any_of(m.lights.begin(), m.lights.end(), [](const ir::Light& l) { return l.shadows; }))
    return std::nullopt;
  UnionGrid g;
  g.operands = std::move(candidates.gridded);
  g.inline_operands = std::move(candidates.kept_inline);
  ir::Vec3 lo{kInf, kInf, kInf}, hi{-kInf, -kInf, -kInf};
  for (const GridOperand& o : g.operands) {
    const ir::Vec3& c = o.sphere.center;
    const double r = o.sphere.radius;
    lo = {std::min(lo.x, c.x - r), std::min(lo.y, c.y - r), std::min(lo.z, c.z - r)};
    hi = {std::max(hi.x, c.x + r), std::max(hi.y, c.y + r), std::max(hi.z, c.z + r)};
  }
  const double reach = std::max({std::abs(lo.x), std::abs(lo.y), std::abs(lo.z), std::abs(hi.x), std::abs(hi.y), std::abs(hi.z)});
  const double widest = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
  const std::array<double, 3> sides{std::max(hi.x - lo.x, widest * 1e-3), std::max(hi.y - lo.y, widest * 1e-3),
                                    std::max(hi.z - lo.z, widest * 1e-3)};
  const double target = std::clamp(kCellsPerOperand * static_cast<double>(g.operands.size()), kMinCells, kMaxCells);
  g.cell = cell_for(sides, target);
  // The shader's cell lookup and fields are 32-bit: a cell, its bounds and
  // the rule's comparisons allow for 64 float spacings at the box's reach.
  const double float_margin = 64 * ir::kFloatSpacing * reach;
  if (!(g.cell > 0) || float_margin > 1e-2 * g.cell) return std::nullopt;
  const double pad = 1e-3 * g.cell + float_margin;
  // Ambient occlusion samples the field up to ao_distance from a surface:
  // never as far as a stand-in (outside the box, an empty cell).
  const ir::RenderSettings& s = m.settings;
  const double occlusion = s.ao_samples > 0 ? s.ao_distance : 0.0;
  g.margin = std::max(g.cell / 4, occlusion) + pad;
  g.lo = {lo.x - g.margin, lo.y - g.margin, lo.z - g.margin};
  for (int a = 0; a < 3; ++a) g.dims[a] = static_cast<std::uint32_t>(std::max(1.0, std::ceil((sides[a] + 2 * g.margin) / g.cell)));
  if (static_cast<double>(g.cell_count()) > 2 * kMaxCells) return std::nullopt;

  g.clearance = std::max(g.cell, occlusion) + pad;

  Builder builder(m, g, pad, pad);
  builder.mark_occupied();
  std::vector<std::uint32_t> all(g.operands.size());
  for (std::uint32_t i = 0; i < all.size(); ++i) all[i] = i;
  // Threads: as many as the machine has, up to 8 (three levels of halves).
  const unsigned threads = std::thread::hardware_concurrency();
  builder.build({0, 0, 0}, g.dims, all, threads >= 8 ? 3 : threads >= 4 ? 2 : threads >= 2 ? 1 : 0);
  builder.finish();
  g.build_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return g;
}

}  // namespace sdfc::codegen
