#include "lower/modifiers.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "ir/node_fields.h"

namespace sdfc {

namespace {

using ir::at;
using enum ir::Op;

constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;

Span property_span(const PropertyReader& r, std::string_view name) {
  const ast::Property* p = r.find(name);
  return p ? p->span : Span{};
}

}  // namespace

const char* blend_name(Blend::Kind kind) {
  switch (kind) {
    case Blend::Kind::Smooth: return "smooth";
    case Blend::Kind::Chamfer: return "chamfer";
    case Blend::Kind::Stairs: return "stairs";
    case Blend::Kind::Columns: return "columns";
    case Blend::Kind::Groove: return "groove";
    case Blend::Kind::Tongue: return "tongue";
    case Blend::Kind::None: break;
  }
  return "none";
}

namespace {

Blend read_blend(PropertyReader& r, Diagnostics& diags) {
  Blend blend;
  const ast::Property* p = r.take_raw("blend");  // mixed names and numbers: parsed here
  if (!p) return blend;
  blend.span = p->span;
  auto fail = [&](DiagnosticCode code, Span at, const std::string& message) {
    diags.error(code, at, message);
    return Blend{};
  };
  if (p->values.empty() || p->values[0].kind != ast::Value::Kind::Name)
    return fail(DiagnosticCode::WrongValueCount, p->name_span, "'blend' takes a style and a radius: 'blend smooth 0.5', 'blend chamfer 0.2' or 'blend stairs 0.3 4'");
  const std::string& style = p->values[0].name;
  using K = Blend::Kind;
  static constexpr K kStyles[] = {K::Smooth, K::Chamfer, K::Stairs, K::Columns, K::Groove, K::Tongue};
  for (K kind : kStyles)
    if (style == blend_name(kind)) blend.kind = kind;
  if (blend.kind == K::None) {
    std::vector<std::string> names;
    for (K kind : kStyles) names.push_back(blend_name(kind));
    return fail(DiagnosticCode::InvalidChoice, p->values[0].span, fmt::format("unknown blend style '{}'{}", style, did_you_mean(style, names)));
  }
  const bool counted = blend.kind == K::Stairs || blend.kind == K::Columns;
  const bool two_sizes = blend.kind == K::Groove || blend.kind == K::Tongue;
  std::size_t want = counted || two_sizes ? 3 : 2;
  if (p->values.size() != want)
    return fail(DiagnosticCode::WrongValueCount, p->span, fmt::format("'blend {}' takes {}", style,
                                     counted     ? fmt::format("a radius and a number of {}", blend.kind == K::Stairs ? "steps" : "columns")
                                     : two_sizes ? fmt::format("a {} and a width", blend.kind == K::Groove ? "depth" : "height")
                                                 : std::string("one radius")));
  // A smooth blend's radius may be live; the others shape the code (their
  // formulas branch on it), so they stay constants.
  const bool smooth = blend.kind == K::Smooth;
  std::optional<Scalar> radius =
      r.value_of(p->values[1], fmt::format("blend {} {}", style, blend.kind == K::Groove ? "depth" : blend.kind == K::Tongue ? "height" : "radius"),
                 smooth ? Constraint::NonNegative : Constraint::Positive, /*may_be_live=*/smooth);
  if (!radius) return Blend{};
  // 0 is the hard operator, chosen when the shader is made: a live radius must stay above it.
  if (radius->is_live() && !(r.range_of(*radius).low > 0))
    return fail(DiagnosticCode::LiveValueOutOfRange, p->values[1].span, fmt::format("a live blend radius must be greater than 0 over its whole range (it can be {})",
                                               r.range_of(*radius).low));
  blend.radius = *radius;
  if (counted) {
    std::optional<Scalar> steps = r.value_of(p->values[2], fmt::format("blend {} {}", style, blend.kind == K::Stairs ? "steps" : "columns"),
                                             Constraint::Any, false);
    if (!steps) return Blend{};
    blend.steps = steps->value;
    if (blend.steps != std::floor(blend.steps) || blend.steps < 1 || blend.steps > 100)
      return fail(DiagnosticCode::ValueOutOfRange, p->values[2].span, fmt::format("{} need a whole number of {} from 1 to 100 (got {})", style,
                                                 blend.kind == K::Stairs ? "steps" : "columns", blend.steps));
  }
  if (two_sizes) {
    std::optional<Scalar> width = r.value_of(p->values[2], fmt::format("blend {} width", style), Constraint::Positive, false);
    if (!width) return Blend{};
    blend.width = width->value;
  }
  return blend;
}

// A modifier of `op` wrapping the object; the caller writes its fields by name.
ir::Node& push(Modifiers& m, ir::Op op, Span span) {
  Modifier mod;
  mod.node.op = op;
  mod.span = span;
  m.wrap.push_back(mod);
  return m.wrap.back().node;
}

// `repeat_polar N [axis]`: N sectors about the axis through the parent's
// origin, so the object's own position places the copy in sector 0 (hg_sdf's
// pModPolar, then the translation). One sector leaves the object as it is.
void read_polar_repetition(PropertyReader& r, Modifiers& m, Diagnostics& diags) {
  const ast::Property* p = r.find("repeat_polar");
  auto polar = r.number_and_axis("repeat_polar", 1);
  if (!polar) return;
  double n = polar->number;
  if (n != std::floor(n) || n < 1 || n > ir::kMaxPolarCount) {
    diags.error(DiagnosticCode::ValueOutOfRange, p->values[0].span,
                fmt::format("'repeat_polar' takes a whole number of sectors from 1 to {} (got {})", ir::kMaxPolarCount, n));
    return;
  }
  if (n == 1) return;
  Modifier mod;
  mod.node.op = ir::Op::RepeatPolar;
  mod.node.params[at(RepeatPolar, "count")] = n;
  mod.node.params[at(RepeatPolar, "axis")] = polar->axis;
  mod.span = p->span;
  m.around.push_back(mod);
}

}  // namespace

Modifiers read_modifiers(PropertyReader& r, Diagnostics& diags) {
  Modifiers m;
  m.blend = read_blend(r, diags);

  // Innermost first: elongate the shape, round and hollow it, bend and twist
  // it, displace its surface, then repeat and mirror the result.
  if (ir::Vec3 h = r.vec3("elongate", {}, Constraint::NonNegative); h != ir::Vec3{})
    ir::set_vec3_at(push(m, Elongate, property_span(r, "elongate")), at(Elongate, "h"), h);
  if (Scalar radius = r.scalar("round", 0, Constraint::NonNegative); radius.value > 0 || radius.is_live())
    set_param(push(m, Round, property_span(r, "round")), at(Round, "r"), radius);
  // Each thickness hollows the previous result again: 'onion 0.2 0.05' nests.
  for (double t : r.positive_numbers("onion")) push(m, Onion, property_span(r, "onion")).params[at(Onion, "t")] = t;
  if (Scalar degrees = r.scalar("bend", 0); degrees.value != 0 || degrees.is_live())
    set_param(push(m, Bend, property_span(r, "bend")), at(Bend, "rate"), degrees, kRadiansPerDegree);
  if (auto twist = r.number_and_axis("twist", 1); twist && twist->number != 0) {
    ir::Node& n = push(m, Twist, property_span(r, "twist"));
    n.params[at(Twist, "rate")] = twist->number * kRadiansPerDegree;
    n.params[at(Twist, "axis")] = twist->axis;
  }
  if (auto values = r.numbers("displace", 2, "an amplitude and a frequency"); values.size() == 2) {
    if (!(values[1] > 0))
      diags.error(DiagnosticCode::ValueOutOfRange, property_span(r, "displace"), fmt::format("displacement frequency must be greater than 0 (got {})", values[1]));
    else if (values[0] != 0) {
      ir::Node& n = push(m, Displace, property_span(r, "displace"));
      n.params[at(Displace, "amplitude")] = values[0];
      n.params[at(Displace, "frequency")] = values[1];
    }
  }
  ir::Vec3 period = r.vec3("repeat", {}, Constraint::NonNegative);
  ir::Vec3 count = r.vec3("repeat_count", {}, Constraint::NonNegative);
  if (r.has("repeat_count")) {
    const double c[3] = {count.x, count.y, count.z}, per[3] = {period.x, period.y, period.z};
    for (int axis = 0; axis < 3; ++axis) {
      if (c[axis] != std::floor(c[axis]) || c[axis] > ir::kMaxRepeatCount)
        diags.error(DiagnosticCode::ValueOutOfRange, property_span(r, "repeat_count"),
                    fmt::format("'repeat_count' takes whole numbers from 0 to {} (got {} on the {} axis; 0 = repeat forever on that axis)",
                                static_cast<long long>(ir::kMaxRepeatCount), c[axis], "xyz"[axis]));
      else if (c[axis] > 0 && per[axis] == 0)
        diags.error(DiagnosticCode::MissingValue, property_span(r, "repeat_count"),
                    fmt::format("'repeat_count' on the {} axis needs a 'repeat' period on that axis", "xyz"[axis]));
    }
  }
  if (period != ir::Vec3{}) {
    ir::Node& n = push(m, Repeat, property_span(r, "repeat"));
    ir::set_vec3_at(n, at(Repeat, "period"), period);
    ir::set_vec3_at(n, at(Repeat, "count"), count);
  }
  if (auto axes = r.axes("mirror"); axes != ir::Vec3{})
    ir::set_vec3_at(push(m, Mirror, property_span(r, "mirror")), at(Mirror, "axes"), axes);
  read_polar_repetition(r, m, diags);
  return m;
}

bool is_object_property(std::string_view name) {
  static constexpr std::string_view kNames[] = {"position", "rotate", "scale", "material", "blend", "elongate", "round", "onion",
                                                "bend", "twist", "displace", "repeat", "repeat_count", "mirror", "repeat_polar"};
  return std::find(std::begin(kNames), std::end(kNames), name) != std::end(kNames);
}

namespace {

ir::NodeId wrap_in(ir::Module& module, ir::NodeId shape, const std::vector<Modifier>& modifiers) {
  for (const Modifier& mod : modifiers) {
    ir::Node n = mod.node;
    n.operands[0] = shape;
    shape = module.add(n, mod.span);
  }
  return shape;
}

}  // namespace

ir::NodeId apply_modifiers(ir::Module& module, ir::NodeId shape, const Modifiers& modifiers) {
  return wrap_in(module, shape, modifiers.wrap);
}

ir::NodeId apply_surrounding_modifiers(ir::Module& module, ir::NodeId placed, const Modifiers& modifiers) {
  return wrap_in(module, placed, modifiers.around);
}

}  // namespace sdfc
