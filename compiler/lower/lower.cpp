#include "lower/lower.h"

#include <cmath>
#include <algorithm>
#include <map>

#include <fmt/format.h>

#include "ir/affine.h"
#include "ir/node_fields.h"
#include "lower/modifiers.h"
#include "lower/primitives.h"
#include "lower/property_reader.h"
#include "lower/settings_blocks.h"

namespace sdfc {

namespace {

const std::vector<std::string> kSceneKeywords = {"camera",           "render",     "material", "param",
                                                  "directional_light", "point_light", "animation"};
// Words that start something else: no shape, let or param may take them.
const std::vector<std::string> kReservedWords = {"union", "intersect", "subtract", "shape", "let", "include", "group"};

const std::vector<std::string>& object_keywords() {
  static const std::vector<std::string> keywords = [] {
    std::vector<std::string> k = primitive_keywords();
    k.push_back("group");
    return k;
  }();
  return keywords;
}

bool is_built_in_object(const std::string& keyword) {
  const auto& k = object_keywords();
  return std::find(k.begin(), k.end(), keyword) != k.end();
}

class Lowering {
 public:
  explicit Lowering(Diagnostics& diags) : diags_(diags) {}

  std::optional<ir::Module> run(const ast::File& file) {
    collect_animation(file.blocks);
    collect_parameters(file.blocks);
    collect_lets(file.lets);
    collect_shapes(file.shapes);
    collect_materials(file.blocks);
    scene_properties(file.properties);
    std::vector<const ast::Block*> objects;
    for (const ast::Block& b : file.blocks) {
      if (is_object(b.keyword)) objects.push_back(&b);
      else scene_block(b);
    }
    module_.root = combine_in_order(ir::NodeId{}, objects, kNoMaterial, "the scene", scene_scope_);
    // After other errors (an unknown block may be a misspelt object) this would only add noise.
    if (objects.empty() && !diags_.has_errors())
      diags_.error(DiagnosticCode::NoObjects, Span{}, "the scene has no objects; add one, e.g. 'sphere { radius 1 }'");
    for (const auto& [name, decl] : declared_materials_) {
      if (!decl.used) diags_.warning(DiagnosticCode::UnusedMaterial, decl.label_span, fmt::format("material '{}' is never used", name));
      else check_shading_range(name, decl);
    }
    if (module_.materials.empty()) module_.materials.push_back(default_material_);  // scene had errors
    if (diags_.has_errors()) return std::nullopt;
    return std::move(module_);
  }

 private:
  static constexpr std::uint32_t kNoMaterial = ~0u;
  std::map<std::string, Span> single_blocks_;  // camera, render: the first of each

  struct DeclaredMaterial {
    ir::Material material;
    Span label_span;
    bool used = false;
    std::uint32_t index = kNoMaterial;  // in module_.materials once used
  };

  // The shader multiplies a material's colours by the ambient light and each
  // light's radiance: the products must stay finite 32-bit floats, or the
  // pixels they shade come out infinite or NaN.
  void check_shading_range(const std::string& name, const DeclaredMaterial& decl) {
    ir::Material m = decl.material;
    // Live fields at the top of their ranges.
    auto highest = [&](ir::ExprId live, double value) {
      return live == ir::kNotLive ? value : ir::range(module_.exprs, live, module_.parameters).high;
    };
    for (int i = 0; i < static_cast<int>(m.live.size()); ++i) ir::material_field(m, i) = highest(m.live[i], ir::material_field(m, i));
    const double reflect = std::max({m.diffuse.x, m.diffuse.y, m.diffuse.z, m.specular});
    double light = 0;
    for (int i = 0; i < 3; ++i) light = std::max(light, highest(module_.ambient_live[i], i == 0 ? module_.ambient.x : i == 1 ? module_.ambient.y : module_.ambient.z));
    for (ir::Light l : module_.lights) {
      for (int i = ir::kLightColor; i < static_cast<int>(l.live.size()); ++i) ir::light_field(l, i) = highest(l.live[i], ir::light_field(l, i));
      light = std::max(light, std::max({l.color.x, l.color.y, l.color.z}) * l.intensity);
    }
    if (reflect * light > ir::kLargestMagnitude)
      diags_.error(DiagnosticCode::ShadingOverflow, decl.label_span, fmt::format("material '{}' lit by the scene's light shades to {:.3g}, beyond what the GPU's "
                                                "32-bit floats can hold (keep colours times light <= {:.0e})",
                                                name, reflect * light, ir::kLargestMagnitude));
  }

  bool is_object(const std::string& keyword) const { return is_built_in_object(keyword) || shapes_.count(keyword); }

  // A reader of `props` whose expressions see `scope`.
  PropertyReader reader(const std::vector<ast::Property>& props, std::string context, const Scope& scope) {
    return PropertyReader(props, std::move(context), diags_, &scope, &evaluator_);
  }

  // A name for a let, a param or a shape: not a built-in word, not taken.
  bool check_new_name(const std::string& name, Span at, std::string_view what) {
    if (is_builtin_name(name) || std::find(kReservedWords.begin(), kReservedWords.end(), name) != kReservedWords.end()) {
      diags_.error(DiagnosticCode::ReservedName, at, fmt::format("'{}' is a built-in name; choose another name for this {}", name, what));
      return false;
    }
    if (std::optional<Span> first = scene_scope_.defined_here(name)) {
      diags_.error(DiagnosticCode::DuplicateDefinition, at, fmt::format("'{}' is already defined", name));
      diags_.note(*first, "first defined here");
      return false;
    }
    return true;
  }

  // `let NAME = value`: in source order, each seeing the params and the lets before it.
  void collect_lets(const std::vector<ast::Let>& lets) {
    for (const ast::Let& l : lets) {
      if (!check_new_name(l.name, l.name_span, "let")) continue;
      Components value;
      bool ok = !l.values.empty();
      for (const ast::Value& v : l.values) {
        std::optional<Components> c = evaluator_.evaluate(v, scene_scope_);
        if (c) value.insert(value.end(), c->begin(), c->end());
        ok = ok && c;
      }
      if (ok && value.size() != 1 && value.size() != 3) {
        diags_.error(DiagnosticCode::WrongValueCount, l.span, fmt::format("'let {}' is {} numbers; a let is one number or a vector of three", l.name, value.size()));
        ok = false;
      }
      // A let that failed is still bound (to 0), so its uses do not add "unknown name" errors.
      if (!ok) value.assign(value.size() == 3 ? 3 : 1, ir::LiveValue{});
      scene_scope_.bind(l.name, value, l.name_span);
    }
  }

  void collect_shapes(const std::vector<ast::Shape>& shapes) {
    for (const ast::Shape& sh : shapes) {
      if (is_built_in_object(sh.name) || std::find(kSceneKeywords.begin(), kSceneKeywords.end(), sh.name) != kSceneKeywords.end()) {
        diags_.error(DiagnosticCode::ReservedName, sh.name_span, fmt::format("'{}' is a built-in block; choose another name for this shape", sh.name));
        continue;
      }
      if (!check_new_name(sh.name, sh.name_span, "shape")) continue;
      if (auto it = shapes_.find(sh.name); it != shapes_.end()) {
        diags_.error(DiagnosticCode::DuplicateDefinition, sh.name_span, fmt::format("shape '{}' is defined more than once", sh.name));
        diags_.note(it->second->name_span, "first defined here");
        continue;
      }
      for (std::size_t i = 0; i < sh.arguments.size(); ++i) {
        const ast::ShapeArgument& a = sh.arguments[i];
        if (is_builtin_name(a.name) || is_object_property(a.name))
          diags_.error(DiagnosticCode::ReservedName, a.name_span, fmt::format("'{}' cannot name an argument: it is {} of every object", a.name,
                                                is_builtin_name(a.name) ? "a built-in name" : "a property"));
        for (std::size_t j = 0; j < i; ++j)
          if (sh.arguments[j].name == a.name) diags_.error(DiagnosticCode::DuplicateDefinition, a.name_span, fmt::format("shape '{}' has two arguments named '{}'", sh.name, a.name));
      }
      shapes_[sh.name] = &sh;
    }
  }

  void scene_properties(const std::vector<ast::Property>& props) {
    PropertyReader r = reader(props, "the scene", scene_scope_);
    put_live(module_.ambient, module_.ambient_live, r.live_vec3("ambient", module_.ambient, Constraint::NonNegative, true));
    r.finish();
  }

  void scene_block(const ast::Block& b) {
    if (b.combine) diags_.error(DiagnosticCode::MisplacedCombine, b.combine_span, fmt::format("'{}' applies to objects, not to '{}'", ast::combine_keyword(*b.combine), b.keyword));
    if (b.keyword == "material" || b.keyword == "param" || b.keyword == "animation") return;  // collected up front
    if (!b.label.empty()) diags_.error(DiagnosticCode::BadBlockName, b.label_span, fmt::format("'{}' takes no name", b.keyword));
    reject_children(b);
    if (b.keyword == "camera" || b.keyword == "render") {
      auto [first, inserted] = single_blocks_.emplace(b.keyword, b.keyword_span);
      if (!inserted) {  // a second one would silently win: say so instead
        diags_.error(DiagnosticCode::DuplicateDefinition, b.keyword_span, fmt::format("a second '{}' block; a scene has at most one", b.keyword));
        diags_.note(first->second, fmt::format("the first '{}' block is here", b.keyword));
        return;
      }
    }
    if (b.keyword == "camera") camera(b);
    else if (b.keyword == "render") render(b);
    else if (b.keyword == "directional_light" || b.keyword == "point_light") light(b);
    else {
      std::vector<std::string> all = kSceneKeywords;
      all.insert(all.end(), object_keywords().begin(), object_keywords().end());
      for (const auto& [name, shape] : shapes_) all.push_back(name);
      diags_.error(DiagnosticCode::UnknownBlock, b.keyword_span, fmt::format("unknown block '{}'{}", b.keyword, did_you_mean(b.keyword, all)));
    }
  }

  void reject_children(const ast::Block& b) {
    for (const ast::Block& child : b.blocks)
      diags_.error(DiagnosticCode::MisplacedBlock, child.keyword_span, fmt::format("'{}' cannot appear inside '{}'", child.keyword, b.keyword));
  }

  // The settings blocks (lower/settings_blocks.h); the checks across blocks stay here.
  void camera(const ast::Block& b) {
    if (seen_camera_) diags_.error(DiagnosticCode::DuplicateDefinition, b.keyword_span, "the scene has more than one camera");
    seen_camera_ = true;
    PropertyReader r = reader(b.properties, "camera", scene_scope_);
    lower_camera(b, r, module_.camera, diags_);
  }

  void render(const ast::Block& b) {
    PropertyReader r = reader(b.properties, "render", scene_scope_);
    lower_render(b, r, module_.settings, module_.background_live, diags_);
  }

  void light(const ast::Block& b) {
    if (module_.lights.size() == ir::kMaxLights) {
      if (!lights_refused_) diags_.error(DiagnosticCode::TooManyLights, b.keyword_span, fmt::format("a scene can have at most {} lights", ir::kMaxLights));
      lights_refused_ = true;
      return;
    }
    PropertyReader r = reader(b.properties, b.keyword, scene_scope_);
    module_.lights.push_back(lower_light(b, r, diags_));
  }

  // `animation { duration D; fps F; loop on }`: `time` (seconds, over [0, D])
  // and `frame` become live values the renderer pushes, like parameters.
  void collect_animation(const std::vector<ast::Block>& blocks) {
    const ast::Block* first = nullptr;
    for (const ast::Block& b : blocks) {
      if (b.keyword != "animation") continue;
      if (first) {
        diags_.error(DiagnosticCode::DuplicateDefinition, b.keyword_span, "a second 'animation' block; a scene has at most one");
        diags_.note(first->keyword_span, "the first 'animation' block is here");
        continue;
      }
      first = &b;
      reject_children(b);
      if (!b.label.empty()) diags_.error(DiagnosticCode::BadBlockName, b.label_span, "'animation' takes no name");
      const Scope no_names;  // constants only: the range every analysis covers
      PropertyReader r = reader(b.properties, "animation", no_names);
      lower_animation(b, r, module_.animation, diags_);
      if (!module_.animation.declared()) continue;
      const ir::Animation& a = module_.animation;
      add_clock_parameter({"time", 0, 0, a.duration, ir::ParameterRole::Time}, b.keyword_span);
      add_clock_parameter({"frame", 0, 0, static_cast<double>(a.frames() - 1), ir::ParameterRole::Frame}, b.keyword_span);
    }
  }

  void add_clock_parameter(const ir::Parameter& p, Span at) {
    module_.parameters.push_back(p);
    const auto slot = static_cast<std::int32_t>(module_.parameters.size() - 1);
    scene_scope_.bind(p.name, {ir::parameter_value(module_.exprs, slot)}, at);
  }

  // `param NAME { default V; min A; max B }`: a live value, pushed at run time.
  void collect_parameters(const std::vector<ast::Block>& blocks) {
    for (const ast::Block& b : blocks) {
      if (b.keyword != "param") continue;
      reject_children(b);
      if (b.label.empty()) {
        diags_.error(DiagnosticCode::BadBlockName, b.keyword_span, "a parameter needs a name, e.g. 'param radius { default 1; min 0.5; max 2 }'");
        continue;
      }
      auto same = [&](const ir::Parameter& p) { return p.name == b.label; };
      if (std::any_of(module_.parameters.begin(), module_.parameters.end(), same)) {
        diags_.error(DiagnosticCode::DuplicateDefinition, b.label_span, fmt::format("parameter '{}' is declared more than once", b.label));
        continue;
      }
      if (!check_new_name(b.label, b.label_span, "parameter")) continue;
      if (module_.parameters.size() == ir::kMaxParameters) {
        diags_.error(DiagnosticCode::TooManyParameters, b.label_span, fmt::format("a scene can have at most {} parameters", ir::kMaxParameters));
        continue;
      }
      // Its range is constant: expressions of numbers and pi, nothing live.
      const Scope no_names;
      PropertyReader r = reader(b.properties, fmt::format("parameter '{}'", b.label), no_names);
      ir::Parameter p;
      p.name = b.label;
      p.value = r.number("default", 0);
      p.min = r.number("min", p.value);
      p.max = r.number("max", p.value);
      r.finish();
      if (!r.has("min") || !r.has("max"))
        diags_.error(DiagnosticCode::MissingValue, b.keyword_span, fmt::format("parameter '{}' needs a range: 'min' and 'max'", b.label));
      else if (!(p.min <= p.value && p.value <= p.max))
        diags_.error(DiagnosticCode::InconsistentValues, b.keyword_span, fmt::format("parameter '{}': default {} is outside [{}, {}]", b.label, p.value, p.min, p.max));
      module_.parameters.push_back(p);
      const auto slot = static_cast<std::int32_t>(module_.parameters.size() - 1);
      scene_scope_.bind(p.name, {ir::parameter_value(module_.exprs, slot)}, b.label_span);
    }
  }

  void collect_materials(const std::vector<ast::Block>& blocks) {
    for (const ast::Block& b : blocks) {
      if (b.keyword != "material") continue;
      reject_children(b);
      if (b.label.empty()) {
        diags_.error(DiagnosticCode::BadBlockName, b.keyword_span, "a material needs a name, e.g. 'material red { diffuse 1 0 0 }'");
        continue;
      }
      if (auto it = declared_materials_.find(b.label); it != declared_materials_.end()) {
        diags_.error(DiagnosticCode::DuplicateDefinition, b.label_span, fmt::format("material '{}' is defined more than once", b.label));
        diags_.note(it->second.label_span, "first defined here");
        continue;
      }
      PropertyReader r = reader(b.properties, fmt::format("material '{}'", b.label), scene_scope_);
      ir::Material m;
      m.name = b.label;
      // Every field may be live (a colour on a slider, or over time).
      const std::array<Scalar, 3> diffuse = r.live_vec3("diffuse", m.diffuse, Constraint::NonNegative, true);
      const Scalar specular = r.scalar("specular", m.specular, Constraint::NonNegative);
      const Scalar shininess = r.scalar("shininess", m.shininess, Constraint::Positive);
      for (int i = 0; i < 3; ++i) ir::material_field(m, ir::kMaterialDiffuse + i) = diffuse[i].value, m.live[ir::kMaterialDiffuse + i] = diffuse[i].live;
      m.specular = specular.value, m.live[ir::kMaterialSpecular] = specular.live;
      m.shininess = shininess.value, m.live[ir::kMaterialShininess] = shininess.live;
      r.finish();
      declared_materials_[b.label] = {m, b.label_span};
    }
  }

  std::uint32_t use_material(const std::string& name) {
    DeclaredMaterial& d = declared_materials_.at(name);
    d.used = true;
    if (d.index == kNoMaterial) {
      d.index = static_cast<std::uint32_t>(module_.materials.size());
      module_.materials.push_back(d.material);
    }
    return d.index;
  }

  std::uint32_t default_material_index() {
    if (declared_materials_.count("default")) return use_material("default");
    if (default_index_ == kNoMaterial) {
      default_index_ = static_cast<std::uint32_t>(module_.materials.size());
      module_.materials.push_back(default_material_);
    }
    return default_index_;
  }

  // Left fold in source order: acc = op_i(acc, object_i). This is the seed's
  // parent–child rule: a node's children join it first, then the result joins its siblings.
  ir::NodeId combine_in_order(ir::NodeId acc, const std::vector<const ast::Block*>& objects, std::uint32_t material,
                              std::string_view where, const Scope& scope) {
    for (const ast::Block* child : objects) {
      auto [shape, blend] = object(*child, material, scope);
      ast::Combine how = child->combine.value_or(ast::Combine::Union);
      if (!acc.valid()) {
        if (how != ast::Combine::Union)
          diags_.error(DiagnosticCode::MisplacedCombine, child->combine_span, fmt::format("'{}' has nothing before it in {} to act on", ast::combine_keyword(how), where));
        else if (blend.kind != Blend::Kind::None)
          diags_.error(DiagnosticCode::MisplacedCombine, blend.span, fmt::format("'blend' has nothing before it in {} to blend with", where));
        acc = shape;
        continue;
      }
      if (!shape.valid()) continue;
      std::optional<ir::Node> n = combine_node(how, blend);
      if (!n) continue;
      n->operands = {acc, shape};
      acc = module_.add(*n, child->span);
    }
    return acc;
  }

  // The IR op for `how` with `blend`; chamfer, stairs, columns and tongue
  // exist for union only, groove for subtract only.
  std::optional<ir::Node> combine_node(ast::Combine how, const Blend& blend) {
    ir::Node n;
    using K = Blend::Kind;
    switch (blend.kind) {
      case K::None:
        n.op = how == ast::Combine::Union ? ir::Op::Union : how == ast::Combine::Intersect ? ir::Op::Intersect : ir::Op::Subtract;
        return n;
      case K::Smooth:
        // k = 0 is kept as a smooth node here; the zero-blend pass and the code
        // generator both turn it into the exact hard operator.
        n.op = how == ast::Combine::Union       ? ir::Op::SmoothUnion
               : how == ast::Combine::Intersect ? ir::Op::SmoothIntersect
                                                : ir::Op::SmoothSubtract;
        set_param(n, ir::kBlendK, blend.radius);
        return n;
      case K::Chamfer:
      case K::Stairs:
        if (how != ast::Combine::Union) {
          diags_.error(DiagnosticCode::BlendMismatch, blend.span, fmt::format("'blend {}' works with union only", blend.kind == K::Chamfer ? "chamfer" : "stairs"));
          return std::nullopt;
        }
        n.op = blend.kind == K::Chamfer ? ir::Op::ChamferUnion : ir::Op::StairsUnion;
        n.params[ir::kBlendK] = blend.radius.value;
        n.params[ir::kStepsCount] = blend.steps;
        return n;
      case K::Columns:
      case K::Tongue:
      case K::Groove: {
        const ast::Combine wants = blend.kind == K::Groove ? ast::Combine::Subtract : ast::Combine::Union;
        if (how != wants) {
          diags_.error(DiagnosticCode::BlendMismatch, blend.span, fmt::format("'blend {}' works with {} only", blend_name(blend.kind),
                                               wants == ast::Combine::Union ? "union" : "subtract"));
          return std::nullopt;
        }
        n.op = blend.kind == K::Columns ? ir::Op::ColumnsUnion : blend.kind == K::Groove ? ir::Op::GrooveSubtract : ir::Op::TongueUnion;
        n.params[ir::kBlendK] = blend.radius.value;
        static_assert(ir::at(ir::Op::GrooveSubtract, "depth") == ir::kBlendK && ir::at(ir::Op::TongueUnion, "height") == ir::kBlendK);
        if (blend.kind == K::Columns) n.params[ir::kStepsCount] = blend.steps;
        else  // the formulas take the half width
          n.params[blend.kind == K::Groove ? ir::at(ir::Op::GrooveSubtract, "half_width") : ir::at(ir::Op::TongueUnion, "half_width")] =
              blend.width / 2;
        return n;
      }
    }
    return std::nullopt;
  }

  struct LoweredObject {
    ir::NodeId shape;
    Blend blend;  // how it joins the shape before it
  };

  // An object: a primitive, a group, a shape's body or an instance of a
  // shape, with its transform, modifiers and material, and its children.
  LoweredObject object(const ast::Block& b, std::uint32_t inherited_material, const Scope& scope) {
    if (++object_count_ > ir::kMaxObjects) {
      if (object_count_ == ir::kMaxObjects + 1)
        diags_.error(DiagnosticCode::TooManyObjects, b.keyword_span, fmt::format("a scene can have at most {} objects (groups included)", ir::kMaxObjects));
      return {};
    }
    const bool body = b.keyword == "shape";  // a shape's own block, lowered for one instance
    // Objects take no name, as camera and render take none: 'sphere radius { }'
    // would otherwise read 'radius' as one and drop it. A shape's body carries
    // its shape's name.
    if (!body && !b.label.empty())
      diags_.error(DiagnosticCode::BadBlockName, b.label_span,
                   fmt::format("'{}' takes no name; its properties go inside the braces", b.keyword));
    auto shape_it = body ? shapes_.end() : shapes_.find(b.keyword);
    const ast::Shape* instance_of = shape_it == shapes_.end() ? nullptr : shape_it->second;
    PropertyReader r = reader(b.properties, body ? fmt::format("shape '{}'", b.label) : fmt::format("'{}'", b.keyword), scope);
    // A shape's body sees the scene's names and its arguments, never the caller's.
    Scope arguments(&scene_scope_);
    if (instance_of && !bind_arguments(*instance_of, r, scope, arguments, b.keyword_span)) return {};
    std::array<Scalar, 3> position = r.live_vec3("position", {});
    ir::Vec3 rotate = r.vec3("rotate", {});
    ir::Vec3 scale = r.vec3("scale", {1, 1, 1}, Constraint::Positive, true);
    Modifiers modifiers = read_modifiers(r, diags_);
    std::uint32_t material = inherited_material;
    if (const ast::Value* m = r.name("material")) {
      if (declared_materials_.count(m->name)) {
        material = use_material(m->name);
      } else {
        std::vector<std::string> names;
        for (const auto& [name, decl] : declared_materials_) names.push_back(name);
        diags_.error(DiagnosticCode::UnknownMaterial, m->span, fmt::format("unknown material '{}'{}", m->name, did_you_mean(m->name, names)));
      }
    }
    ir::NodeId own = instance_of ? instance(*instance_of, b, arguments, material) : primitive(b, r, material);
    r.finish();

    std::vector<const ast::Block*> children;
    bool refused = false;
    for (const ast::Block& child : b.blocks) {
      if (child.refused) {
        refused = true;
      } else if (is_object(child.keyword)) {
        children.push_back(&child);
      } else {
        diags_.error(DiagnosticCode::MisplacedBlock, child.keyword_span, fmt::format("'{}' cannot appear inside an object", child.keyword));
      }
    }
    ir::NodeId shape = combine_in_order(own, children, material, fmt::format("this '{}'", b.keyword), scope);
    if ((b.keyword == "group" || body) && children.empty() && !refused)
      diags_.error(DiagnosticCode::NoObjects, b.keyword_span, body ? fmt::format("shape '{}' needs at least one object inside it", b.label)
                                        : std::string("a group needs at least one object inside it"));
    if (!shape.valid()) return {shape, modifiers.blend};
    // Modifiers, like the transform, act on the object together with its children.
    shape = apply_modifiers(module_, shape, modifiers);
    return {apply_surrounding_modifiers(module_, transformed(shape, position, rotate, scale, b.span), modifiers), modifiers.blend};
  }

  // The instance's values for the shape's arguments (each a property of the
  // instance, evaluated where the instance is written), else their defaults.
  bool bind_arguments(const ast::Shape& sh, PropertyReader& r, const Scope& caller, Scope& arguments, Span use) {
    bool ok = true;
    for (const ast::ShapeArgument& a : sh.arguments) {
      const ast::Property* given = r.take_raw(a.name);
      const std::vector<ast::Value>* values = given ? &given->values : a.default_values.empty() ? nullptr : &a.default_values;
      if (!values) {
        diags_.error(DiagnosticCode::MissingValue, use,
                     fmt::format("shape '{}' needs a value for '{}' (it has no default)", sh.name, a.name));
        diags_.note(a.name_span, fmt::format("'{}' is declared here", a.name));
        ok = false;
        continue;
      }
      // Defaults see the scene and the arguments before them.
      const Scope& where = given ? caller : arguments;
      Components value;
      bool good = !values->empty();
      for (const ast::Value& v : *values) {
        std::optional<Components> c = evaluator_.evaluate(v, where);
        if (c) value.insert(value.end(), c->begin(), c->end());
        good = good && c;
      }
      if (good && value.size() != 1 && value.size() != 3) {
        diags_.error(DiagnosticCode::WrongValueCount, given ? given->span : a.name_span, fmt::format("'{}' is {} numbers; an argument is one number or a vector of three",
                                                                   a.name, value.size()));
        good = false;
      }
      if (!good) {
        ok = false;
        continue;
      }
      arguments.bind(a.name, value, a.name_span);
    }
    return ok;
  }

  // The shape's body for this instance; recursion is an error with the chain of uses.
  ir::NodeId instance(const ast::Shape& sh, const ast::Block& use, const Scope& arguments, std::uint32_t material) {
    if (std::find(active_shapes_.begin(), active_shapes_.end(), &sh) != active_shapes_.end()) {
      diags_.error(DiagnosticCode::RecursiveShape, use.keyword_span, fmt::format("shape '{}' uses itself (shapes cannot be recursive)", sh.name));
      for (auto it = active_shapes_.rbegin(); it != active_shapes_.rend(); ++it)
        diags_.note((*it)->name_span, fmt::format("inside shape '{}'", (*it)->name));
      return {};
    }
    active_shapes_.push_back(&sh);
    --object_count_;  // the body is the instance itself, not one more object
    ir::NodeId shape = object(sh.body, material, arguments).shape;
    active_shapes_.pop_back();
    return shape;
  }

  ir::NodeId primitive(const ast::Block& b, PropertyReader& r, std::uint32_t& material) {
    ir::Node n;
    if (!lower_primitive(b.keyword, r, n)) return {};  // a group or a shape's body
    if (material == kNoMaterial) material = default_material_index();
    n.material = material;
    return module_.add(n, b.keyword_span);
  }

  // world = position + R (S local), so local = S⁻¹ Rᵀ (p - position). The
  // distance is scaled by the smallest scale: exact for a uniform scale, a
  // conservative bound for a non-uniform one. A live position stays an
  // expression: each offset component is linear in it.
  ir::NodeId transformed(ir::NodeId child, const std::array<Scalar, 3>& position, const ir::Vec3& rotate_degrees,
                         const ir::Vec3& scale, Span span) {
    const bool live = std::any_of(position.begin(), position.end(), [](const Scalar& s) { return s.is_live(); });
    const ir::Vec3 fixed{position[0].value, position[1].value, position[2].value};
    if (!live && fixed == ir::Vec3{} && rotate_degrees == ir::Vec3{} && scale == ir::Vec3{1, 1, 1}) return child;
    Mat3 rt = transpose(rotation_xyz_degrees(rotate_degrees));
    const double inv[3] = {1 / scale.x, 1 / scale.y, 1 / scale.z};
    Mat3 linear = rt;
    for (int row = 0; row < 3; ++row)
      for (int col = 0; col < 3; ++col) linear[row * 3 + col] *= inv[row];
    ir::Node n;
    n.op = ir::Op::Transform;
    ir::set_transform(n, linear, {}, std::min({scale.x, scale.y, scale.z}));
    for (int row = 0; row < 3; ++row) {
      ir::LiveValue offset{0};
      for (int col = 0; col < 3; ++col) {
        const ir::LiveValue term[2] = {{-linear[row * 3 + col]}, position[col].as_live_value()};
        const ir::LiveValue sum[2] = {offset, ir::fold(module_.exprs, ir::ExprOp::Mul, term)};
        offset = ir::fold(module_.exprs, ir::ExprOp::Add, sum);
      }
      set_param(n, ir::kTransformOffset + row, offset.live() ? Scalar{0, offset.expr} : Scalar{offset.constant});
    }
    for (double p : n.params)
      if (!std::isfinite(p)) {
        diags_.error(DiagnosticCode::ValueTooLarge, span, "this object's position, rotation and scale give a non-finite transform");
        return child;
      }
    n.operands[0] = child;
    return module_.add(n, span);
  }

  Diagnostics& diags_;
  ir::Module module_;
  std::map<std::string, DeclaredMaterial> declared_materials_;  // ordered: deterministic output
  ir::Material default_material_{"default"};
  std::uint32_t default_index_ = kNoMaterial;
  bool seen_camera_ = false;
  std::size_t object_count_ = 0;
  ExpressionEvaluator evaluator_{module_, diags_};
  Scope scene_scope_;  // params, then lets, in source order
  std::map<std::string, const ast::Shape*> shapes_;  // ordered: deterministic output
  std::vector<const ast::Shape*> active_shapes_;     // the instances being lowered, outermost first
  bool lights_refused_ = false;
};

}  // namespace

std::optional<ir::Module> lower(const ast::File& file, Diagnostics& diagnostics) { return Lowering(diagnostics).run(file); }

}  // namespace sdfc
