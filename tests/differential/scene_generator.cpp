// The scene generator (scene_generator.h; GENERATOR.md says what it makes
// and why). Every decision is integer arithmetic on numbers in units of 1e-4
// (`Q`), so the same seed gives the same text on every platform, compiler and
// standard library: no floating point decides anything, nothing calls libm,
// and no std:: distribution is used. Numbers are written as decimals from
// those integers.
//
// One rule keeps it so: never two draws from the PRNG in one expression. The
// order in which a call's arguments (or an overloaded '+'s operands) are
// evaluated is unspecified, and GCC and Clang differ; draw into named
// temporaries, or build text with join({...}), whose braced list is
// evaluated left to right.
#include "scene_generator.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <deque>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

namespace sdfc::differential {
namespace {

// ---------------------------------------------------------------------------
// The PRNG: xoshiro256** seeded by splitmix64.

std::uint64_t splitmix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

class Rng {
 public:
  explicit Rng(std::uint64_t seed) {
    std::uint64_t x = seed;
    for (std::uint64_t& w : s_) w = splitmix64(x);
  }
  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }
  // Uniform in [0, n), without modulo bias.
  std::uint64_t below(std::uint64_t n) {
    if (n <= 1) return 0;
    const std::uint64_t threshold = (0 - n) % n;
    for (;;) {
      std::uint64_t r = next();
      if (r >= threshold) return r % n;
    }
  }
  // Uniform in [lo, hi]; lo when hi < lo.
  std::int64_t range(std::int64_t lo, std::int64_t hi) {
    if (hi <= lo) return lo;
    return lo + static_cast<std::int64_t>(below(static_cast<std::uint64_t>(hi - lo) + 1));
  }
  bool chance(int percent) { return static_cast<int>(below(100)) < percent; }
  bool permille(int p) { return static_cast<int>(below(1000)) < p; }
  // An index drawn with the given weights (all zero: 0).
  int weighted(std::initializer_list<int> weights) {
    int total = 0;
    for (int w : weights) total += std::max(w, 0);
    if (total <= 0) return 0;
    int x = static_cast<int>(below(static_cast<std::uint64_t>(total)));
    int i = 0;
    for (int w : weights) {
      if (w > 0 && x < w) return i;
      x -= std::max(w, 0);
      ++i;
    }
    return 0;
  }
  template <typename T>
  const T& pick(const std::vector<T>& v) { return v[below(v.size())]; }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4];
};

// ---------------------------------------------------------------------------
// Numbers: Q is a number in units of 1e-4.

using Q = std::int64_t;
constexpr Q kOne = 10000;
constexpr Q kBig = Q(1) << 50;

Q isqrt(Q n) {
  if (n <= 0) return 0;
  std::uint64_t x = static_cast<std::uint64_t>(n), y = (x + 1) / 2;
  while (y < x) {
    x = y;
    y = (x + static_cast<std::uint64_t>(n) / x) / 2;
  }
  return static_cast<Q>(x);
}
Q qabs(Q v) { return v < 0 ? -v : v; }
Q length3(Q x, Q y, Q z) { return isqrt(x * x + y * y + z * z); }

// `v` / 10^decimals as a plain decimal, trailing zeros dropped.
std::string fixed(std::int64_t v, int decimals) {
  std::string s = v < 0 ? "-" : "";
  std::uint64_t a = v < 0 ? 0 - static_cast<std::uint64_t>(v) : static_cast<std::uint64_t>(v);
  std::uint64_t p = 1;
  for (int i = 0; i < decimals; ++i) p *= 10;
  s += std::to_string(a / p);
  if (std::uint64_t f = a % p) {
    std::string d = std::to_string(f);
    d.insert(0, static_cast<std::size_t>(decimals) - d.size(), '0');
    while (d.back() == '0') d.pop_back();
    s += "." + d;
  }
  return s;
}
std::string plain(Q v) { return fixed(v, 4); }
double qd(Q v) { return static_cast<double>(v) / 10000.0; }  // exact operands: correctly rounded everywhere

// sin(pi / n) from below (x - x^3/6), in permille, for polar sectors.
Q sin_pi_over_permille(Q n) {
  Q x = 3141 / std::max<Q>(n, 2);
  return x - x * x * x / 6000000;
}

// Strings joined in order. The order in which a function's arguments, or the
// operands of an overloaded `+`, are evaluated is unspecified (GCC and Clang
// differ), so text made of several draws is built from a braced list, whose
// elements are evaluated left to right.
std::string join(std::initializer_list<std::string> parts, const char* separator = " ") {
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : separator) + p;
  return out;
}

// ---------------------------------------------------------------------------
// The scene as blocks and properties, rendered at the end.

enum PropFlag : unsigned {
  kIndep = 1,     // one positive number that bounds no other property (sphere radius, cylinder height, ...)
  kIndepVec = 2,  // box's or ellipsoid's size: one or three positive numbers bounding nothing
};

struct Prop {
  std::string name, text;
  unsigned flags = 0;
};

struct Block {
  std::string combine;  // "", "union", "intersect", "subtract"
  std::string keyword, label;
  std::vector<Prop> props;
  std::vector<Block> kids;
  std::vector<std::string> raw_lines;  // lines inside the block, after its properties (injected errors)
  bool object = false, primitive = false, instance = false, first = true;
  bool one_line = false, drop_close = false;
  std::string comment;  // a comment after the opening brace

  Prop* find(const std::string& name) {
    for (Prop& p : props)
      if (p.name == name) return &p;
    return nullptr;
  }
  bool has(const std::string& name) { return find(name) != nullptr; }
  void set(const std::string& name, std::string text, unsigned flags = 0) {
    if (Prop* p = find(name)) {
      p->text = std::move(text);
      p->flags = flags;
    } else {
      props.push_back({name, std::move(text), flags});
    }
  }
};

enum class Sign { Pos, NonNeg, Any };

// An expression's text, how tightly it binds (0 a sum, 1 a product, 2 an
// atom) and whether it starts with a sign.
struct Ex {
  std::string s;
  int prec = 2;
  bool sign = false;
};

// A value for a property: its text and the range it takes (constants: lo = hi).
struct Val {
  std::string s;
  Q lo = 0, hi = 0;
  bool live = false;
  Q abs_max() const { return std::max(qabs(lo), qabs(hi)); }
};

struct Vec {
  std::string s;
  std::array<Val, 3> c;
  bool live() const { return c[0].live || c[1].live || c[2].live; }
  Q abs_max(int i) const { return c[static_cast<std::size_t>(i)].abs_max(); }
  Q lo_min() const { return std::min({c[0].lo, c[1].lo, c[2].lo}); }
};

struct ParamDef {
  std::string name;
  Q def = 0, lo = 0, hi = 0, bind = 0;
  std::string def_text, lo_text, hi_text;
  bool omit_max = false;    // injected: no 'max'
  bool drawn_order = false; // properties written max, min, default
};

struct LetDef {
  std::string name, text;
  bool vec = false, live = false;
  std::array<Q, 3> v{};
};

struct Arg {
  std::string name, what;  // what: the property it was made for; it is reused only there
  bool vec = false;
  Sign sign = Sign::Any;
  Q lo = 0, hi = 0;
  bool has_default = true;
  std::string def_text;
};

struct ShapeDef {
  std::string name;
  std::vector<Arg> args;
  Block body;
  bool done = false;
  Q ext = 0, feature = kBig;
  int lip = 1000;
  bool unbounded = false, bare = false;
};

struct MaterialDef {
  std::string name;
  Block block;
};

// A generated object: its block and what its parent needs to know.
struct Obj {
  Block b;
  Q ext = 0;           // radius of a sphere about the object's origin holding it, in its parent's frame (before its position)
  Q feature = kBig;    // smallest positive primitive size the feature warning looks at, in the parent's frame
  int lip = 1000;      // estimate of its Lipschitz bound, permille
  bool unbounded = false;
  bool bare = false;   // holds a primitive that gets the default material
  bool infinite = false;  // infinitely repeated
};

// In the order of Generator::primitive's cases.
const char* kPrimitives[] = {"sphere",    "box",     "round_box",        "box_frame", "torus",       "capped_torus",
                             "link",      "cylinder", "rounded_cylinder", "cone",      "capped_cone", "round_cone",
                             "capsule",   "pyramid", "hex_prism",        "tri_prism", "octahedron",  "ellipsoid",
                             "plane",     "infinite_cylinder"};
constexpr int kPrimitiveCount = 20;

// ---------------------------------------------------------------------------

class Generator {
 public:
  Generator(std::uint64_t seed, const GeneratorOptions& options) : r_(seed), opt_(options) {
    out_.seed = seed;
    max_depth_ = std::max(1, opt_.max_depth);
    objects_left_ = std::max(1, opt_.max_objects);
  }
  GeneratedScene run();

 private:
  // --- features
  void feat(const std::string& key) { ++out_.features[key]; }

  // --- numbers
  Q pick(Q lo, Q hi, Q grid = 100) {
    if (hi <= lo) return lo;
    Q a = (lo + grid - 1) / grid, b = hi / grid;
    if (b < a) return lo;
    return r_.range(a, b) * grid;
  }
  Q grid() { return r_.weighted({60, 30, 10}) == 0 ? 100 : r_.weighted({3, 1}) == 0 ? 10 : 1; }
  std::string num(Q v, bool whole = false);
  Ex lit(Q v, bool whole = false) {
    Ex e{num(v, whole), 2, false};
    e.sign = !e.s.empty() && (e.s[0] == '-' || e.s[0] == '+');
    return e;
  }
  static std::string operand(const Ex& e, int need) {
    if (e.prec < need || e.sign) return "(" + e.s + ")";
    return e.s;
  }
  Ex binary(const Ex& a, char op, const Ex& b);
  Ex cexpr(Q v, int depth = 0, bool whole = false, bool names = true, bool strict = false);
  Ex whole_expr(Q v, int depth);
  Ex let_ref(Q v, int depth);
  // A constant value; 0 is written exactly (sums of decimals that cancel can miss 0 by an ulp, below a `>= 0` bound).
  std::string value(Q v, bool whole = false, bool strict = false) { return cexpr(v, 0, whole, true, strict || v == 0).s; }
  std::string param_value(Q v) { return cexpr(v, 1, false, false).s; }  // a param's range: numbers and pi only

  // --- live values and shape arguments
  Val scalar(Q v, Sign sign, const std::string& what, bool live_ok);
  Val live_param(Q v, Sign sign, const std::string& what);
  Val arg_scalar(Q v, Sign sign, const std::string& what);
  Vec vec(std::array<Q, 3> v, Sign sign, const std::string& what, bool live_ok, bool allow_single);
  ParamDef& new_param(Q lo, Q hi);
  std::string fresh_param_name();
  std::string fresh_let_name(bool vec);
  std::string fresh_arg_name();

  // --- objects
  Obj object(int level, Q budget, bool cutter, bool top);
  Obj primitive(Q budget, bool cutter, bool top, int level);
  Obj instance(int level, Q budget);
  std::vector<Obj> list(int level, Q budget, int count, unsigned mirror_mask, bool has_before, bool top, Obj* acc);
  void choose_blend(Block& b, const std::string& op, Q budget, int& lip_factor, Q& grow);
  std::string material_for();
  void modifiers(Obj& o, int level, bool top, bool group_like, Q budget, bool planned_repeat, unsigned mirror_mask);

  // --- the scene
  void camera();
  void render_block();
  void lights();
  void materials_finish();
  std::string render_text();
  void render(std::string& s, const Block& b, int indent, bool shape_body, const ShapeDef* shape);
  std::string prop_line(const Prop& p) const {
    if (p.name == "__raw") return p.text;
    return p.text.empty() ? p.name : p.name + " " + p.text;
  }

  // --- invalid scenes
  void inject();
  bool inject_kind(int kind);
  void collect(Block& b, std::vector<Block*>& out) {
    out.push_back(&b);
    for (Block& k : b.kids) collect(k, out);
  }
  std::vector<Block*> object_blocks() {
    std::vector<Block*> out;
    for (Block& b : objects_) collect(b, out);
    return out;
  }
  std::string some_param_name();
  void invalid(const std::string& kind, const std::string& reason) {
    out_.meant_valid = false;
    out_.invalid_kind = kind;
    out_.invalid_reason = reason;
    feat("invalid:" + kind);
  }

  Rng r_;
  GeneratorOptions opt_;
  GeneratedScene out_;
  int max_depth_ = 3, objects_left_ = 10, max_level_ = 0;
  int shape_depth_ = 0;
  std::vector<Arg>* args_ = nullptr;  // the arguments of the shape whose body is being made

  std::vector<ParamDef> params_;
  std::vector<LetDef> lets_;
  std::deque<ShapeDef> shapes_;
  std::vector<MaterialDef> materials_;
  std::vector<std::string> used_materials_;
  std::vector<Block> objects_;
  Block camera_;
  bool has_camera_ = false, has_render_ = false, has_ambient_ = false;
  Block render_;
  std::string ambient_;
  std::vector<Block> lights_;
  std::vector<std::string> extra_top_;   // raw top-level lines (injected errors)
  std::vector<Block> extra_blocks_;      // top-level blocks added by an injected error, after the rest
  bool default_material_ = false;
  Q cam_y_ = 10000;
  Q min_feature_ = kBig;
  int root_lip_ = 1000;
  bool has_plane_ = false;
  bool crlf_ = false, cr_ = false, unmatched_close_ = false, tabs_ = false;
  int invalid_missing_brace_ = 0;  // 1: drop the last object's '}', 2: the last object's last child's
};

// ---------------------------------------------------------------------------
// Numbers and constant expressions.

std::string Generator::num(Q v, bool whole) {
  const int style = static_cast<int>(r_.below(100));
  const Q a = qabs(v);
  const std::string sign = v < 0 ? "-" : "";
  if (style < 6 && v != 0 && a < kOne && !whole) {  // .5
    feat("number:leading-dot");
    std::string p = plain(a);
    return sign + p.substr(1);
  }
  if (style < 12 && v != 0) {  // 25e-2, 2.5E-1, 3e+1
    feat("number:exponent");
    Q m = a;
    int t = 0;
    while (m % 10 == 0) m /= 10, ++t;
    int e = t - 4;
    std::string digits = std::to_string(m);
    std::string mant = digits;
    if (digits.size() > 1 && r_.chance(50)) {
      mant = digits.substr(0, 1) + "." + digits.substr(1);
      e += static_cast<int>(digits.size()) - 1;
    }
    std::string exp = std::to_string(e);
    if (e >= 0 && r_.chance(40)) exp = "+" + exp;
    return sign + mant + (r_.chance(80) ? "e" : "E") + exp;
  }
  if (style < 15 && whole && v != 0) {  // 4.
    feat("number:trailing-dot");
    return plain(v) + ".";
  }
  if (style < 17 && v > 0) {
    feat("number:plus");
    return "+" + plain(v);
  }
  return plain(v);
}

Ex Generator::binary(const Ex& a, char op, const Ex& b) {
  const int left_need = (op == '+' || op == '-') ? 0 : 1;
  const int right_need = (op == '+' || op == '-') ? 1 : 2;
  std::string l = operand(a, left_need), rr = operand(b, right_need);
  // Glued operators ('a-1' is a subtraction) now and then; never after a number ending in '.'.
  const bool glue = r_.chance(6) && l.back() != '.' && (rr[0] != '+' && rr[0] != '-');
  if (glue) feat("expr:glued");
  Ex e;
  e.s = glue ? l + op + rr : l + " " + op + " " + rr;
  e.prec = left_need;
  e.sign = false;
  if (!l.empty() && (l[0] == '-' || l[0] == '+')) e.sign = true;
  return e;
}

// A let naming a number near v (new or old), and v written with it.
Ex Generator::let_ref(Q v, int depth) {
  std::vector<const LetDef*> numbers;
  for (const LetDef& l : lets_)
    if (!l.vec && !l.live) numbers.push_back(&l);
  const LetDef* use = nullptr;
  if (!numbers.empty() && (r_.chance(60) || lets_.size() >= 8)) {
    use = numbers[r_.below(numbers.size())];
  } else if (lets_.size() < 8) {
    LetDef l;
    Q value = r_.chance(50) ? v : (v / 1000) * 1000;
    if (value == 0) value = v;
    l.v = {value, value, value};
    l.text = cexpr(value, depth + 1).s;  // first: it may add lets of its own
    l.name = fresh_let_name(false);
    lets_.push_back(l);
    feat("let:number");
    use = &lets_.back();
  }
  if (!use) return lit(v);
  feat("let:use");
  const Q lv = use->v[0];
  Ex name{use->name, 2, false};
  if (v == lv) return name;
  if (lv != 0 && v == 2 * lv) { feat("expr:mul"); return binary(name, '*', Ex{"2", 2, false}); }
  if (lv == 2 * v) { feat("expr:div"); return binary(name, '/', Ex{"2", 2, false}); }
  const Q d = v - lv;
  if (d > 0) { feat("expr:add"); return binary(name, '+', lit(d)); }
  feat("expr:sub");
  return binary(name, '-', lit(-d));
}

Ex Generator::whole_expr(Q v, int depth) {
  // Integer arithmetic in doubles is exact: each form gives v exactly.
  const Q n = v / kOne;
  switch (r_.weighted({10, 8, 6, 5, 4, 4, 3, 3, 3})) {
    case 0: {
      Q a = r_.range(0, n > 0 ? n : 3);
      feat("expr:add");
      Ex l = cexpr(a * kOne, depth + 1, true);
      Ex r = cexpr((n - a) * kOne, depth + 1, true);
      return binary(l, '+', r);
    }
    case 1: {
      Q b = r_.range(1, 5);
      feat("expr:sub");
      Ex l = cexpr((n + b) * kOne, depth + 1, true);
      Ex r = cexpr(b * kOne, depth + 1, true);
      return binary(l, '-', r);
    }
    case 2:
      if (n % 2 == 0) {
        feat("expr:mul");
        return binary(cexpr(n / 2 * kOne, depth + 1, true), '*', Ex{"2", 2, false});
      }
      [[fallthrough]];
    case 3:
      feat("expr:div");
      return binary(cexpr(n * 2 * kOne, depth + 1, true), '/', Ex{"2", 2, false});
    case 4:
      feat("expr:min");
      {
        Ex a = cexpr(v, depth + 1, true);
        Ex b = cexpr(v + r_.range(1, 4) * kOne, depth + 1, true);
        return Ex{"min(" + a.s + ", " + b.s + ")"};
      }
    case 5:
      feat("expr:max");
      {
        Ex a = cexpr(v - r_.range(1, 4) * kOne, depth + 1, true);
        Ex b = cexpr(v, depth + 1, true);
        return Ex{"max(" + a.s + ", " + b.s + ")"};
      }
    case 6:
      if (n >= 0) {
        feat("expr:abs");
        return Ex{"abs(" + plain(-v) + ")"};
      }
      [[fallthrough]];
    case 7:
      if (n >= 0) {
        feat("expr:sqrt");
        return Ex{"sqrt(" + std::to_string(n * n) + ")"};
      }
      [[fallthrough]];
    default:
      feat("expr:paren");
      return Ex{"(" + cexpr(v, depth + 1, true).s + ")"};
  }
}

Ex Generator::cexpr(Q v, int depth, bool whole, bool names, bool strict) {
  if (strict || depth >= 3 || r_.chance(52 + 16 * depth)) {
    if (strict && whole && depth < 2 && r_.chance(30)) return whole_expr(v, depth);
    return lit(v, whole);
  }
  if (whole) return whole_expr(v, depth);
  const bool zero = v == 0;  // keep 0 exact: only forms that give exactly 0
  int form = r_.weighted({12, 8, 7, 7, 4, 5, 5, 3, 4, 4, 4, 3, 3, 3, names ? 10 : 0});
  if (zero && (form == 1 || form == 2 || form == 3 || form == 9 || form == 14)) form = 0;
  switch (form) {
    case 0: {  // a + b
      Q a = zero ? -pick(100, 5000) : pick(std::min<Q>(v, 0) - 5000, std::max<Q>(v, 0) + 5000, 100);
      Q b = v - a;
      feat("expr:add");
      Ex l = cexpr(a, depth + 1, false, names);
      Ex r = cexpr(b, depth + 1, false, names);
      return binary(l, '+', r);
    }
    case 1: {  // a - b
      Q b = pick(100, 10000);
      feat("expr:sub");
      Ex l = cexpr(v + b, depth + 1, false, names);
      Ex r = cexpr(b, depth + 1, false, names);
      return binary(l, '-', r);
    }
    case 2:  // a * 2
      if (v % 2 == 0) {
        feat("expr:mul");
        return r_.chance(50) ? binary(cexpr(v / 2, depth + 1, false, names), '*', Ex{"2", 2, false})
                             : binary(Ex{"2", 2, false}, '*', cexpr(v / 2, depth + 1, false, names));
      }
      [[fallthrough]];
    case 3: {  // a / k
      static const Q ks[] = {2, 4, 5, 10};
      Q k = ks[r_.below(4)];
      feat("expr:div");
      return binary(cexpr(v * k, depth + 1, false, names), '/', Ex{std::to_string(k), 2, false});
    }
    case 4:
      feat("expr:paren");
      return Ex{"(" + cexpr(v, depth + 1, false, names).s + ")"};
    case 5:
      feat("expr:min");
      {
        Ex a = cexpr(v, depth + 1, false, names);
        Ex b = cexpr(v + pick(100, 20000), depth + 1, false, names);
        return Ex{"min(" + a.s + ", " + b.s + ")"};
      }
    case 6:
      feat("expr:max");
      {
        Ex a = cexpr(v - pick(100, 20000), depth + 1, false, names);
        Ex b = cexpr(v, depth + 1, false, names);
        return Ex{"max(" + a.s + ", " + b.s + ")"};
      }
    case 7:
      if (v >= 0) {
        feat("expr:abs");
        return Ex{"abs(" + num(-v) + ")"};
      }
      return lit(v);
    case 8: {
      feat("expr:clamp");
      Q lo = v - pick(100, 5000), hi = v + pick(100, 5000);
      if (zero) lo = r_.chance(50) ? 0 : lo;
      Ex x = cexpr(v, depth + 1, false, names);
      Ex l = cexpr(lo, depth + 1, false, names);
      Ex h = cexpr(hi, depth + 1, false, names);
      return Ex{"clamp(" + x.s + ", " + l.s + ", " + h.s + ")"};
    }
    case 9: {
      feat("expr:mix");
      Q d = pick(0, 5000);
      return Ex{"mix(" + plain(v - d) + ", " + plain(v + d) + ", 0.5)"};
    }
    case 10:
      if (v >= 0) {
        feat("expr:sqrt");
        return Ex{"sqrt(" + fixed(v * v, 8) + ")"};
      }
      feat("expr:neg");
      return Ex{"-" + operand(cexpr(-v, depth + 1, false, names), 2), 2, true};
    case 11:
      feat("expr:sin");
      return r_.chance(50) ? binary(cexpr(v, depth + 1, false, names), '*', Ex{"sin(pi / 2)"})
                           : binary(Ex{"sin(0)"}, '+', cexpr(v, depth + 1, false, names));
    case 12:
      feat("expr:cos");
      {
        Ex x = cexpr(v, depth + 1, false, names);
        const char* one = r_.chance(50) ? "cos(0)" : "cos(2 * pi)";
        return binary(x, '*', Ex{one});
      }
    case 13:
      feat("expr:pi");
      return r_.chance(50) ? binary(binary(Ex{"pi"}, '*', cexpr(v, depth + 1, false, names)), '/', Ex{"pi"})
                           : binary(binary(cexpr(v, depth + 1, false, names), '+', Ex{"pi"}), '-', Ex{"pi"});
    default:
      return let_ref(v, depth);
  }
}

// ---------------------------------------------------------------------------
// Names.

std::string Generator::fresh_param_name() {
  static const char* pool[] = {"lift", "spin", "grow", "girth", "sway", "swell", "reach", "melt"};
  return std::string(pool[r_.below(8)]) + std::to_string(params_.size());
}
std::string Generator::fresh_let_name(bool vec) {
  static const char* numbers[] = {"size", "gap", "k", "w", "h", "spread", "girth_", "unit", "r"};
  static const char* vectors[] = {"corner", "offset", "at", "centre", "shift"};
  return std::string(vec ? vectors[r_.below(5)] : numbers[r_.below(9)]) + std::to_string(lets_.size());
}
std::string Generator::fresh_arg_name() {
  static const char* pool[] = {"r", "h", "w", "d", "s", "len", "radius", "height", "tube", "thick", "at", "lift"};
  for (;;) {
    std::string n = pool[r_.below(12)];
    bool taken = false;
    for (const Arg& a : *args_) taken |= a.name == n;
    if (!taken) return n;
  }
}

// ---------------------------------------------------------------------------
// Live values: params, lets that read them, shape arguments.

ParamDef& Generator::new_param(Q lo, Q hi) {
  ParamDef p;
  p.name = fresh_param_name();
  p.lo = lo, p.hi = hi;
  // The default and the bound value stay off the ends, so that a range
  // written as an expression (rounded in the last bit) still holds them;
  // a narrow range is written in plain numbers.
  const Q margin = (hi - lo) / 10;
  const bool narrow = margin < 2;
  p.def = narrow ? lo : pick(lo + margin, hi - margin, 10);
  p.bind = narrow ? lo : pick(lo + margin, hi - margin, r_.chance(50) ? 10 : 1);
  p.def_text = narrow ? plain(p.def) : param_value(p.def);
  p.lo_text = narrow || lo == 0 ? plain(lo) : param_value(lo);
  p.hi_text = narrow ? plain(hi) : param_value(hi);
  p.drawn_order = r_.chance(20);
  params_.push_back(p);
  feat("param");
  return params_.back();
}

Val Generator::live_param(Q v, Sign sign, const std::string& what) {
  // The range the value takes: around v, never leaving what the property allows.
  Q lo, hi;
  if (sign == Sign::Any) {
    Q w = pick(1000, 5000);
    lo = v - w, hi = v + w;
  } else {
    lo = std::max<Q>(v * pick(5000, 9000) / kOne / 10 * 10, sign == Sign::Pos ? 100 : 0);
    hi = std::max<Q>(v * pick(11000, 15000) / kOne / 10 * 10, lo + 100);
    if (sign == Sign::NonNeg && r_.chance(25)) lo = 0;
  }
  feat("live:" + what);
  Val out;
  out.live = true;
  out.lo = lo, out.hi = hi;
  // Reuse a param: value = P + c, P's range shifted onto [lo, lo + width].
  if (!params_.empty() && r_.chance(35)) {
    const ParamDef& p = params_[r_.below(params_.size())];
    if (p.hi - p.lo <= 2 * (hi - lo) + 1000) {
      const Q c = lo - p.lo;
      out.hi = lo + (p.hi - p.lo);
      feat("param:reused");
      if (c == 0) out.s = p.name;
      else out.s = binary(Ex{p.name}, c > 0 ? '+' : '-', lit(qabs(c))).s;
      return out;
    }
  }
  if (params_.size() >= 6) {  // enough: a constant
    out.live = false;
    out.lo = out.hi = v;
    out.s = value(v);
    return out;
  }
  switch (r_.weighted({40, 20, 15, 15, 10})) {
    case 0: out.s = new_param(lo, hi).name; break;
    case 1: {  // P + c
      Q c = std::min<Q>(lo, pick(0, 3000));
      if (sign == Sign::Any) c = pick(-3000, 3000);
      ParamDef& p = new_param(lo - c, hi - c);
      out.s = c == 0 ? p.name : binary(Ex{p.name}, c > 0 ? '+' : '-', lit(qabs(c))).s;
      break;
    }
    case 2: {  // P * 2
      lo = lo / 20 * 20, hi = std::max<Q>(hi / 20 * 20, lo + 20);
      if (sign == Sign::Pos && lo <= 0) lo = 20;
      out.lo = lo, out.hi = hi;
      ParamDef& p = new_param(lo / 2, hi / 2);
      out.s = r_.chance(50) ? binary(Ex{p.name}, '*', Ex{"2"}).s : binary(Ex{"2"}, '*', Ex{p.name}).s;
      feat("expr:mul");
      break;
    }
    case 3: {  // a let that reads the param
      ParamDef& p = new_param(lo, hi);
      LetDef l;
      l.name = fresh_let_name(false);
      l.live = true;
      l.text = r_.chance(50) ? p.name : binary(binary(Ex{p.name}, '*', Ex{"1"}), '+', Ex{"0"}).s;
      lets_.push_back(l);
      feat("let:live");
      out.s = l.name;
      break;
    }
    default: {  // max(P, c), or mod(P, c) with c beyond P's range: the same range, through a function
      ParamDef& p = new_param(lo, hi);
      if (lo >= 0 && r_.chance(33)) {
        out.s = "mod(" + p.name + ", " + plain(hi + 1000) + ")";
        feat("expr:live-mod");
      } else {
        if (sign == Sign::Any) out.s = "clamp(" + p.name + ", " + plain(lo - 1000) + ", " + plain(hi + 1000) + ")";
        else out.s = "max(" + p.name + ", " + plain(lo / 2) + ")";
        feat("expr:live-function");
      }
      break;
    }
  }
  return out;
}

Val Generator::arg_scalar(Q v, Sign sign, const std::string& what) {
  std::vector<Arg>& args = *args_;
  std::vector<std::size_t> fits;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const Arg& a = args[i];
    if (a.vec) continue;
    // Same kind of property (sizes with sizes, positions with positions), never a looser sign.
    const bool size_like = a.sign == Sign::Pos && sign == Sign::Pos;
    if ((a.what == what || size_like) && (sign == Sign::Any || a.sign == sign || (sign == Sign::NonNeg && a.sign == Sign::Pos)))
      fits.push_back(i);
  }
  Val out;
  feat("shape:arg-use:" + what);
  if (!fits.empty() && (args.size() >= 3 || r_.chance(50))) {
    const Arg& a = args[fits[r_.below(fits.size())]];
    switch (r_.weighted({50, 25, 25})) {
      case 0: out.s = a.name, out.lo = a.lo, out.hi = a.hi; break;
      case 1: {
        Q c = pick(0, 2000);
        out.s = binary(Ex{a.name}, '+', lit(c)).s, out.lo = a.lo + c, out.hi = a.hi + c;
        break;
      }
      default:
        out.s = binary(Ex{a.name}, '*', Ex{"2"}).s, out.lo = 2 * a.lo, out.hi = 2 * a.hi;
        break;
    }
    out.live = false;
    return out;
  }
  Arg a;
  a.name = fresh_arg_name();
  a.what = what;
  a.sign = sign;
  if (sign == Sign::Any) {
    Q w = pick(500, 4000);
    a.lo = v - w, a.hi = v + w;
  } else {
    a.lo = std::max<Q>(v * 7 / 10 / 10 * 10, sign == Sign::Pos ? 200 : 0);
    a.hi = std::max<Q>(v * 13 / 10 / 10 * 10, a.lo + 100);
  }
  a.has_default = r_.chance(70);
  if (a.has_default) a.def_text = value(pick(a.lo, a.hi, 10));
  feat(a.has_default ? "shape:arg:default" : "shape:arg:required");
  args.push_back(a);
  out.s = a.name, out.lo = a.lo, out.hi = a.hi;
  return out;
}

Val Generator::scalar(Q v, Sign sign, const std::string& what, bool live_ok) {
  if (live_ok && args_ && r_.chance(30)) return arg_scalar(v, sign, what);
  if (live_ok && r_.chance(7)) return live_param(v, sign, what);
  Val out;
  out.lo = out.hi = v;
  out.s = value(v, false, v == 0 && sign != Sign::Any);
  return out;
}

Vec Generator::vec(std::array<Q, 3> v, Sign sign, const std::string& what, bool live_ok, bool allow_single) {
  Vec out;
  for (int i = 0; i < 3; ++i) out.c[static_cast<std::size_t>(i)] = Val{"", v[static_cast<std::size_t>(i)], v[static_cast<std::size_t>(i)], false};
  const bool same = v[0] == v[1] && v[1] == v[2];
  const bool nonzero = sign == Sign::Any || (v[0] != 0 && v[1] != 0 && v[2] != 0);
  int form = r_.weighted({60, allow_single && same ? 25 : 0, nonzero ? 8 : 0, nonzero ? 6 : 0, nonzero ? 5 : 0, nonzero ? 4 : 0});
  switch (form) {
    case 1: {  // one number for three
      Val s = scalar(v[0], sign, what, live_ok);
      out.s = s.s;
      out.c = {s, s, s};
      return out;
    }
    case 2: {  // a vector let
      LetDef* found = nullptr;
      for (LetDef& l : lets_)
        if (l.vec && !l.live && l.v == v) found = &l;
      if (!found && lets_.size() < 10) {
        LetDef l;
        l.vec = true;
        l.v = v;
        l.text = join({value(v[0]), value(v[1]), value(v[2])});
        l.name = fresh_let_name(true);
        lets_.push_back(l);
        feat("let:vector");
        found = &lets_.back();
      }
      if (found) {
        feat("let:use");
        out.s = found->name;
        return out;
      }
      break;
    }
    case 3:  // (x y z)
      feat("expr:vector-literal");
      out.s = "(" + plain(v[0]) + " " + plain(v[1]) + " " + plain(v[2]) + ")";
      return out;
    case 4:  // (2x 2y 2z) / 2, or * 0.5
      feat("expr:vector-arithmetic");
      out.s = "(" + plain(2 * v[0]) + " " + plain(2 * v[1]) + " " + plain(2 * v[2]) + (r_.chance(50) ? ") / 2" : ") * 0.5");
      return out;
    case 5: {  // a vector let plus an offset
      std::vector<LetDef*> vl;
      for (LetDef& l : lets_)
        if (l.vec && !l.live) vl.push_back(&l);
      if (!vl.empty()) {
        LetDef* l = vl[r_.below(vl.size())];
        std::array<Q, 3> d{v[0] - l->v[0], v[1] - l->v[1], v[2] - l->v[2]};
        feat("expr:vector-arithmetic");
        feat("let:use");
        out.s = l->name + " + (" + plain(d[0]) + " " + plain(d[1]) + " " + plain(d[2]) + ")";
        return out;
      }
      break;
    }
    default: break;
  }
  std::string s;
  for (int i = 0; i < 3; ++i) {
    Val c = scalar(v[static_cast<std::size_t>(i)], sign, what, live_ok);
    out.c[static_cast<std::size_t>(i)] = c;
    s += (i ? " " : "") + c.s;
  }
  out.s = s;
  return out;
}

// ---------------------------------------------------------------------------
// Materials.

std::string Generator::material_for() {
  static const char* names[] = {"red", "gold", "jade", "stone", "steel", "snow", "clay", "ink", "glass", "moss", "coral", "brass"};
  if (!materials_.empty() && (materials_.size() >= 5 || r_.chance(55))) {
    const std::string& n = materials_[r_.below(materials_.size())].name;
    return n;
  }
  for (;;) {
    std::string n = names[r_.below(12)];
    bool taken = false;
    for (const MaterialDef& m : materials_) taken |= m.name == n;
    if (taken) continue;
    MaterialDef m;
    m.name = n;
    m.block.keyword = "material";
    m.block.label = n;
    if (r_.chance(85)) {
      if (r_.chance(15)) m.block.props.push_back({"diffuse", value(pick(0, 10000, 100))});
      else m.block.props.push_back({"diffuse", join({value(pick(0, 10000, 100)), value(pick(0, 10000, 100)), value(pick(0, 10000, 100))})});
    }
    if (r_.chance(60)) m.block.props.push_back({"specular", value(pick(0, 10000, 100))});
    if (r_.chance(50)) m.block.props.push_back({"shininess", value(pick(1, 128, 1) * kOne)});
    m.block.one_line = r_.chance(70);
    materials_.push_back(m);
    feat("material:declared");
    return n;
  }
}

// ---------------------------------------------------------------------------
// Primitives.

Obj Generator::primitive(Q budget, bool cutter, bool top, int level) {
  Obj o;
  Block& b = o.b;
  b.object = b.primitive = true;
  o.bare = true;
  // Unbounded primitives only where the result stays bounded (cutters) or as a floor.
  int kind;
  for (;;) {
    kind = static_cast<int>(r_.below(kPrimitiveCount));
    if (kind == 18 || kind == 19) {
      if (!cutter || !r_.chance(65)) continue;
    }
    break;
  }
  (void)top;
  (void)level;
  b.keyword = kPrimitives[kind];
  feat("primitive:" + b.keyword);
  const Q t = std::clamp<Q>(budget * pick(65, 100, 1) / 100, 1500, 14000);  // the size aimed at
  auto p = [&](const std::string& name, const std::string& text, unsigned flags = 0) { b.props.push_back({name, text, flags}); };
  auto feature = [&](Q f) { o.feature = std::min(o.feature, f); };
  auto sc = [&](const std::string& prop, Q v, bool live_ok, unsigned flags) {
    Val val = scalar(v, Sign::Pos, b.keyword + "." + prop, live_ok);
    p(prop, val.s, flags);
    feature(val.lo);  // the feature warning looks at live values too (at their defaults)
    return val;
  };
  // A constant that another property is checked against: no live value, no shape argument.
  auto cs = [&](const std::string& prop, Q v, bool strict = false) {
    p(prop, value(v, false, strict));
    return v;
  };
  auto size_vec = [&](Q lo, Q hi, bool& single) {
    std::array<Q, 3> s{};
    single = r_.chance(45);
    if (single) s[0] = s[1] = s[2] = pick(lo, hi, grid());
    else for (Q& c : s) c = pick(lo, hi, grid());
    return s;
  };
  switch (kind) {
    case 0: {  // sphere
      Val r = sc("radius", pick(std::max<Q>(500, t * 45 / 100), t, grid()), true, kIndep);
      o.ext = r.hi;
      break;
    }
    case 1:      // box
    case 17: {   // ellipsoid
      bool single = false;
      std::array<Q, 3> s = size_vec(t * 5 / 10, t * 14 / 10, single);
      std::string what = b.keyword + ".size";
      Vec v;
      if (single && r_.chance(60)) {
        Val one = scalar(s[0], Sign::Pos, what, true);
        v.s = one.s;
        v.c = {one, one, one};
      } else {
        v = vec(s, Sign::Pos, what, true, true);
      }
      p("size", v.s, kIndepVec);
      feature(v.lo_min() / 2);
      const Q x = v.abs_max(0), y = v.abs_max(1), z = v.abs_max(2);
      o.ext = kind == 1 ? length3(x, y, z) / 2 + 1 : std::max({x, y, z}) / 2 + 1;
      break;
    }
    case 2:    // round_box
    case 3: {  // box_frame
      bool single = false;
      std::array<Q, 3> s = size_vec(t * 6 / 10, t * 14 / 10, single);
      p("size", single ? value(s[0]) : join({value(s[0]), value(s[1]), value(s[2])}));
      const Q smallest = std::min({s[0], s[1], s[2]});
      const Q limit = smallest / 4;
      feature(smallest / 2);
      if (kind == 2) {
        if (r_.chance(70)) {
          Q rounding = r_.chance(12) ? 0 : pick(0, limit * 9 / 10, 10);
          cs("rounding", rounding, rounding == 0);
        }
      } else if (r_.chance(75)) {
        Q th = pick(std::max<Q>(200, limit / 5), std::max<Q>(limit * 85 / 100, 210), 10);
        th = std::min(th, limit * 9 / 10);
        if (th <= 0) th = limit / 2;
        cs("thickness", th);
        feature(th / 2);
      } else {
        feature(smallest / 20);  // the default thickness, a tenth of the smallest size
      }
      o.ext = length3(s[0], s[1], s[2]) / 2 + 1;
      break;
    }
    case 4: {  // torus
      Val R = sc("radius", pick(t * 5 / 10, t * 85 / 100, grid()), true, kIndep);
      Val tube = sc("tube", pick(std::max<Q>(300, R.lo / 10), std::max<Q>(R.lo * 45 / 100, 310), grid()), true, kIndep);
      o.ext = R.hi + tube.hi;
      break;
    }
    case 5: {  // capped_torus
      Q R = cs("radius", pick(t * 5 / 10, t * 85 / 100, grid()));
      Q tube = R / 4;
      if (r_.chance(80)) tube = cs("tube", pick(std::max<Q>(300, R / 10), R * 6 / 10, grid()));
      if (r_.chance(75)) {
        Q angle = r_.chance(10) ? 360 * kOne : r_.chance(8) ? pick(1, 20, 1) * kOne : pick(30, 340, 1) * kOne;
        if (r_.chance(25)) angle += 5000 * (angle < 360 * kOne);
        p("angle", value(angle, angle % kOne == 0, angle == 360 * kOne));
        feat(angle == 360 * kOne ? "capped_torus:full" : "capped_torus:partial");
      }
      feature(std::min(R, tube));
      o.ext = R + tube;
      break;
    }
    case 6: {  // link
      Q len = r_.chance(15) ? 0 : pick(500, t * 8 / 10, grid());
      if (r_.chance(85)) cs("length", len, len == 0);
      else len = kOne;
      Q R = pick(std::max<Q>(t * 3 / 10, 800), std::max<Q>(t * 5 / 10, 900), grid());
      Q tube = R / 4;
      bool has_r = r_.chance(85);
      if (has_r) cs("radius", R);
      else R = 4000, tube = 1000;
      if (has_r && r_.chance(80)) tube = cs("tube", pick(std::max<Q>(300, R / 8), R * 6 / 10, grid()));
      feature(std::min(R, tube));
      o.ext = len / 2 + R + tube + 1;
      break;
    }
    case 7:     // cylinder
    case 14:    // hex_prism
    case 15: {  // tri_prism
      Val rr = sc("radius", pick(t * 3 / 10, t * 7 / 10, grid()), true, kIndep);
      Val h = sc("height", pick(t * 6 / 10, t * 16 / 10, grid()), true, kIndep);
      feature(rr.lo * (kind == 15 ? 5 : 8) / 10);
      feature(h.lo / 2);
      o.ext = length3(rr.hi, h.hi / 2, 0) + 1;
      break;
    }
    case 8: {  // rounded_cylinder
      Q rr = cs("radius", pick(t * 3 / 10, t * 7 / 10, grid()));
      Q h = cs("height", pick(t * 6 / 10, t * 16 / 10, grid()));
      Q limit = std::min(rr, h / 2);
      Q rounding = limit / 5;
      if (r_.chance(70)) {
        rounding = r_.chance(10) ? 0 : pick(0, limit * 9 / 10, 10);
        cs("rounding", rounding, rounding == 0);
      }
      feature(std::min(rr - rounding, h / 2 - rounding));
      o.ext = length3(rr, h / 2, 0) + 1;
      break;
    }
    case 9: {  // cone
      Val rr = sc("radius", pick(t * 3 / 10, t * 7 / 10, grid()), true, kIndep);
      Val h = sc("height", pick(t * 6 / 10, t * 12 / 10, grid()), true, kIndep);
      o.ext = length3(rr.hi, h.hi, 0) + 1;
      break;
    }
    case 10: {  // capped_cone
      Q h = cs("height", pick(t * 6 / 10, t * 14 / 10, grid()));
      Q rb = pick(t * 2 / 10, t * 6 / 10, grid()), rt = pick(t * 1 / 10, t * 5 / 10, grid());
      int zero = r_.weighted({70, 15, 15});
      if (zero == 1) rb = 0;
      if (zero == 2) rt = 0;
      if (r_.chance(85) || zero) cs("bottom_radius", rb, rb == 0);
      else rb = 5000;
      if (r_.chance(85) || zero) cs("top_radius", rt, rt == 0);
      else rt = 2500;
      if (rb == 0 && rt == 0) b.props.back().text = value(rt = 1000);
      feature(h / 2);
      o.ext = length3(std::max(rb, rt), h / 2, 0) + 1;
      break;
    }
    case 11: {  // round_cone
      Q h = cs("height", pick(t * 8 / 10, t * 16 / 10, grid()));
      Q r1 = pick(std::max<Q>(300, h / 20), h * 45 / 100, grid());
      Q r2 = pick(std::max<Q>(300, h / 20), h * 45 / 100, grid());
      if (r_.chance(85)) cs("bottom_radius", r1);
      else r1 = h * 3 / 10;
      if (r_.chance(85)) cs("top_radius", r2);
      else r2 = h * 15 / 100;
      feature(std::min({r1, r2, h - r1 - r2}));
      o.ext = length3(std::max(r1, r2), h / 2, 0) + 1;
      break;
    }
    case 12: {  // capsule
      const bool half = r_.chance(5);
      Q h = pick(t * 8 / 10, t * 18 / 10, half ? 200 : grid());
      cs("height", h, half);
      Q rr = h / 4;
      if (half || r_.chance(80)) {
        rr = half ? h / 2 : pick(std::max<Q>(300, h / 20), h * 45 / 100, grid());
        cs("radius", rr, half);
        if (half) feat("capsule:radius-half-height");
      }
      feature(rr);
      o.ext = h / 2 + 1;
      break;
    }
    case 13: {  // pyramid
      Q s = cs("size", pick(t * 6 / 10, t * 13 / 10, grid()));
      Q h = cs("height", pick(t * 5 / 10, t * 12 / 10, grid()));
      feature(s);
      o.ext = length3(s * 71 / 100, h, 0) + 1;
      break;
    }
    case 16: {  // octahedron
      Val s = sc("size", pick(t * 10 / 10, t * 18 / 10, grid()), true, kIndep);
      feature(s.lo / 2);
      o.ext = s.hi / 2 + 1;
      break;
    }
    case 18: {  // plane (a cutter here)
      std::array<Q, 3> n{pick(-10000, 10000), pick(-10000, 10000), pick(-10000, 10000)};
      if (n[0] == 0 && n[1] == 0 && n[2] == 0) n[1] = kOne;
      if (r_.chance(85)) p("normal", vec(n, Sign::Any, "plane.normal", false, false).s);
      o.unbounded = true;
      o.ext = 0;
      break;
    }
    default: {  // infinite_cylinder (a cutter here)
      Val rr = sc("radius", pick(std::max<Q>(t * 2 / 10, 600), std::max<Q>(t * 4 / 10, 700), grid()), true, kIndep);
      (void)rr;
      o.unbounded = true;
      o.ext = 0;
      break;
    }
  }
  return o;
}

// ---------------------------------------------------------------------------
// Combining: the operator and the blend of a list's later object.

void Generator::choose_blend(Block& b, const std::string& op, Q budget, int& lip_factor, Q& grow) {
  lip_factor = 1000;
  grow = 0;
  if (!r_.chance(38)) return;
  int style;
  if (op == "intersect") style = 0;
  else if (op == "subtract") style = r_.weighted({60, 0, 0, 0, 40, 0});
  else style = r_.weighted({34, 16, 14, 14, 0, 14});
  const Q cap = std::max<Q>(budget / 2, 600);
  switch (style) {
    case 0: {
      std::string k;
      int which = r_.weighted({10, 8, 82});
      if (which == 0) {
        k = "0";
        feat("blend:smooth:zero");
      } else if (which == 1) {
        static const char* tiny[] = {"1e-4", "0.0001", "1E-4", "0.001", "2e-3", "0.00025"};
        k = tiny[r_.below(6)];
        feat("blend:smooth:tiny");
      } else {
        Q kv = pick(200, std::min<Q>(4000, cap), grid());
        Val v = scalar(kv, Sign::Pos, "blend.smooth", true);
        k = v.s;
        grow = v.hi;
      }
      b.set("blend", "smooth " + k);
      feat("blend:smooth");
      feat("blend:smooth:" + (op.empty() ? std::string("union") : op));
      break;
    }
    case 1: {
      Q rr = pick(300, std::min<Q>(3000, cap), grid());
      b.set("blend", "chamfer " + value(rr));
      feat("blend:chamfer");
      lip_factor = 1415;
      grow = rr;
      break;
    }
    case 2:
    case 3: {
      Q rr = pick(500, std::min<Q>(4000, cap), grid());
      Q n = r_.chance(8) ? r_.range(11, 100) : r_.range(1, 10);
      b.set("blend", join({style == 2 ? "stairs" : "columns", value(rr), value(n * kOne, true)}));
      feat(style == 2 ? "blend:stairs" : "blend:columns");
      if (style == 3) lip_factor = 1415;
      grow = rr;
      break;
    }
    case 4: {
      b.set("blend", join({"groove", value(pick(300, 2000, grid())), value(pick(300, 3000, grid()))}));
      feat("blend:groove");
      break;
    }
    default: {
      Q h = pick(300, 2000, grid());
      b.set("blend", join({"tongue", value(h), value(pick(300, 3000, grid()))}));
      feat("blend:tongue");
      grow = h;
      break;
    }
  }
}

// A list of objects combined in order (the scene, a group's inside, a
// primitive's children, a shape's body). `acc` holds what is before the list
// (a primitive with children) and takes the result.
std::vector<Obj> Generator::list(int level, Q budget, int count, unsigned mirror_mask, bool has_before, bool top, Obj* acc) {
  std::vector<Obj> items;
  Q prev_pos[3] = {0, 0, 0};
  Q prev_ext = acc ? acc->ext : budget / 2;
  bool acc_unbounded = acc ? acc->unbounded : false;
  bool any = has_before;
  Q ext = acc ? acc->ext : 0;
  int lip = acc ? acc->lip : 1000;
  Q feature = acc ? acc->feature : kBig;
  bool bare = acc ? acc->bare : false;
  for (int i = 0; i < count && objects_left_ > 0; ++i) {
    const bool first = !any;
    std::string op;
    if (!first) {
      int w = top ? r_.weighted({80, 14, 6}) : r_.weighted({55, 27, 18});
      op = w == 0 ? "" : w == 1 ? "subtract" : "intersect";
    }
    Block blend_holder;
    int lip_factor = 1000;
    Q grow = 0;
    if (!first) choose_blend(blend_holder, op, budget, lip_factor, grow);
    const Prop* blend = blend_holder.find("blend");
    const bool guide = blend && (blend->text.rfind("groove", 0) == 0 || blend->text.rfind("tongue", 0) == 0);
    const bool cutter = !op.empty() || guide;
    // Polar repetition about the parent's axis, planned before the object (it bounds its size).
    int polar_axis = -1;
    Q polar_n = 0, polar_d = 0;
    // Cutters are sized by what they cut, so that something is left: a
    // subtracted object bites the one before, an intersecting one overlaps
    // it or covers the whole list so far.
    Q child_budget = top ? (count == 1 ? pick(14000, 22000) : pick(8000, 15000))
                     : first ? budget * pick(60, 90, 1) / 100 : budget * pick(40, 75, 1) / 100;
    const bool cover_all = op == "intersect" && r_.chance(50);
    // (What is before may be unbounded, a plane: then the list's budget sizes them.)
    const Q before = std::max(prev_ext, budget / 3), all = std::max(ext, budget / 2);
    if (op == "subtract" || guide) child_budget = std::max<Q>(before * pick(40, 90, 1) / 100, 1000);
    if (op == "intersect") child_budget = std::max<Q>((cover_all ? all : before) * pick(85, 120, 1) / 100, 1000);
    if (r_.chance(7) && budget >= 6000 && op != "intersect") {  // a ring of copies would not overlap what it intersects
      polar_axis = static_cast<int>(r_.below(3));
      polar_n = r_.chance(6) ? 1 : r_.chance(8) ? r_.range(13, 40) : r_.range(2, 12);
      polar_d = budget * pick(50, 75, 1) / 100;
      Q fit = polar_d * sin_pi_over_permille(polar_n) / 1000 * 85 / 100;
      child_budget = std::min(child_budget, std::min(fit, budget - polar_d));
      if (child_budget < 1200) polar_axis = -1, child_budget = first ? budget * 7 / 10 : budget / 2;
    }
    Obj o = object(level, std::max<Q>(child_budget, 1000), cutter, top);
    Block& b = o.b;
    b.first = first;
    if (!op.empty()) {
      b.combine = op;
      feat("op:" + op);
    } else if (!first) {
      if (r_.chance(35)) b.combine = "union", feat("op:union:explicit");
      else feat("op:union:implicit");
    }
    if (blend) b.props.push_back(*blend);
    // Where it stands.
    Q pos[3] = {0, 0, 0};
    bool constrained = polar_axis >= 0 || mirror_mask != 0;
    if (polar_axis >= 0) {
      // Sector 0 is centred on +y about x, on +x about y and z.
      const int radial = polar_axis == 0 ? 1 : 0;
      const int along = polar_axis;
      pos[radial] = polar_d / 100 * 100;
      pos[along] = pick(-budget / 5, budget / 5);
    } else if (cover_all) {
      const Q w = std::max<Q>(all / 5, 300);
      for (int a = 0; a < 3; ++a) pos[a] = pick(-w, w, 100);
    } else if (cutter || (!first && r_.chance(45))) {
      const Q w = std::max<Q>(before * (op == "intersect" ? 3 : 6) / 10, 500);
      for (int a = 0; a < 3; ++a) pos[a] = prev_pos[a] + pick(-w, w, 100);
    } else if (!first || r_.chance(50)) {
      const Q room = std::max<Q>(budget - o.ext, 0) * 577 / 1000;
      for (int a = 0; a < 3; ++a) pos[a] = pick(-room, room, r_.chance(70) ? 100 : 10);
    }
    for (int a = 0; a < 3; ++a)
      if (mirror_mask & (1u << a)) pos[a] = std::max(qabs(pos[a]), o.ext + 600) / 10 * 10;
    if (o.infinite) pos[1] = std::min(pos[1], cam_y_ - 4000 - o.ext) / 100 * 100;
    Q pos_abs[3] = {qabs(pos[0]), qabs(pos[1]), qabs(pos[2])};
    if (pos[0] != 0 || pos[1] != 0 || pos[2] != 0 || r_.chance(5)) {
      Vec v = vec({pos[0], pos[1], pos[2]}, Sign::Any, "position", !constrained && !o.infinite, false);
      b.props.insert(b.props.begin(), Prop{"position", v.s});
      for (int a = 0; a < 3; ++a) pos_abs[a] = v.abs_max(a);
      feat("transform:position");
    }
    if (polar_axis >= 0) {
      std::string t = value(polar_n * kOne, true);
      if (polar_axis != 1 || r_.chance(50)) t += std::string(" ") + "xyz"[polar_axis];
      b.props.push_back({"repeat_polar", t});
      feat(std::string("repeat_polar:") + "xyz"[polar_axis]);
      if (polar_n == 1) feat("repeat_polar:one");
    }
    const Q placed = length3(pos_abs[0], pos_abs[1], pos_abs[2]) + o.ext;
    // What it adds to the list.
    if (op.empty() && !guide) {
      ext = std::max(ext, placed + grow);
      acc_unbounded = acc_unbounded || o.unbounded;
    } else if (op == "intersect") {
      acc_unbounded = acc_unbounded && o.unbounded;
      if (first) ext = placed;
    } else if (guide && blend->text.rfind("tongue", 0) == 0) {
      ext += grow;
    }
    if (first) acc_unbounded = o.unbounded;
    lip = std::max(lip, o.lip) * lip_factor / 1000;
    feature = std::min(feature, o.feature);
    bare = bare || o.bare;
    if (!o.unbounded && op.empty() && !guide) {
      for (int a = 0; a < 3; ++a) prev_pos[a] = pos[a];
      prev_ext = o.ext;
      if (polar_axis >= 0) {  // the copies ring the parent's axis
        prev_pos[polar_axis == 0 ? 1 : 0] = 0;
        prev_ext = placed;
      }
    }
    any = true;
    items.push_back(std::move(o));
  }
  if (acc) {
    acc->ext = ext;
    acc->lip = lip;
    acc->feature = feature;
    acc->bare = bare;
    acc->unbounded = acc_unbounded;
  }
  return items;
}

// ---------------------------------------------------------------------------
// Objects: content, modifiers, transform.

Obj Generator::object(int level, Q budget, bool cutter, bool top) {
  --objects_left_;
  max_level_ = std::max(max_level_, level);
  const bool can_nest = level < max_depth_ && objects_left_ >= 1;
  // Inside a shape's body, finished shapes are used more often (a shape using shapes).
  const bool in_body_with_shapes = shape_depth_ > 0 && !shapes_.empty() && shapes_.front().done;
  int kind = r_.weighted({55, can_nest ? 22 : 0, can_nest ? 8 : 0, in_body_with_shapes ? 35 : objects_left_ >= 1 || !shapes_.empty() ? 12 : 0});
  // Planned before the content: repetition shrinks what it repeats; a
  // mirrored group keeps its children off the mirror planes.
  const bool planned_repeat = r_.chance(9) && !cutter;
  unsigned mirror_mask = 0;
  if ((kind == 1 || kind == 2) && r_.chance(14)) {
    mirror_mask = static_cast<unsigned>(r_.range(1, 7));
  }
  Q content_budget = planned_repeat ? budget * pick(25, 45, 1) / 100 : budget;
  if (mirror_mask) content_budget = content_budget * 6 / 10;
  content_budget = std::max<Q>(content_budget, 1000);
  Obj o;
  if (kind == 3) {
    o = instance(level, content_budget);
    if (o.b.keyword.empty()) kind = 0;
  }
  if (kind == 0) {
    o = primitive(content_budget, cutter, top, level);
  } else if (kind == 1) {
    o.b.keyword = "group";
    o.b.object = true;
    feat("group");
    int n = static_cast<int>(r_.range(1, std::min(4, objects_left_)));
    o.b.kids.clear();
    std::vector<Obj> kids = list(level + 1, content_budget, n, mirror_mask, false, false, &o);
    for (Obj& k : kids) o.b.kids.push_back(std::move(k.b));
  } else if (kind == 2) {
    o = primitive(std::max<Q>(content_budget * 7 / 10, 1000), cutter, top, level);
    feat("children:of-primitive");
    int n = static_cast<int>(r_.range(1, std::min(3, objects_left_)));
    std::vector<Obj> kids = list(level + 1, content_budget, n, mirror_mask, true, false, &o);
    for (Obj& k : kids) o.b.kids.push_back(std::move(k.b));
  }
  if (o.b.kids.empty() && o.b.keyword == "group") {  // no room left for a child: a primitive
    o = primitive(content_budget, cutter, top, level);
  }
  if (!o.b.kids.empty()) feat("nesting:level:" + std::to_string(level + 1));
  modifiers(o, level, top, !o.b.kids.empty() || o.b.instance, budget, planned_repeat, o.b.kids.empty() ? 0 : mirror_mask);
  return o;
}

void Generator::modifiers(Obj& o, int level, bool top, bool group_like, Q budget, bool planned_repeat, unsigned mirror_mask) {
  Block& b = o.b;
  (void)level;
  (void)group_like;
  const std::string kw = b.keyword;
  // Alterations.
  if (r_.chance(7) && !o.unbounded) {
    std::array<Q, 3> h{};
    for (Q& c : h) c = r_.chance(50) ? pick(300, std::max<Q>(budget / 4, 400), grid()) : 0;
    if (h[0] == 0 && h[1] == 0 && h[2] == 0) h[r_.below(3)] = 1000;
    b.props.push_back({"elongate", vec(h, Sign::NonNeg, "elongate", false, false).s});
    o.ext += h[0] + h[1] + h[2];
    feat("mod:elongate");
  }
  if (r_.chance(11)) {
    Q rr = r_.chance(8) ? 0 : pick(100, std::min<Q>(1200, std::max<Q>(budget / 6, 200)), grid());
    Val v = scalar(rr, Sign::NonNeg, "round", true);
    b.props.push_back({"round", v.s});
    o.ext += v.hi;
    feat("mod:round");
  }
  if (r_.chance(8)) {
    int n = r_.chance(20) ? 2 : 1;
    std::string t;
    for (int i = 0; i < n; ++i) {
      Q th = pick(150, 800, grid());
      t += (i ? " " : "") + value(th);
      o.ext += th;
    }
    b.props.push_back({"onion", t});
    feat(n == 2 ? "mod:onion:nested" : "mod:onion");
  }
  // Distortions: each raises the Lipschitz bound; keep the bound under 3.3
  // (the compiler warns above 4), and never of an unbounded shape.
  const Q r_guard = std::max<Q>(o.ext * 12 / 10, 1000);
  auto stretch = [&](Q deg_abs) {  // h + sqrt(1 + h^2), h = rate * R, permille
    Q h = deg_abs * r_guard * 1745 / (100 * kOne);
    return h + isqrt(1000000 + h * h);
  };
  if (!o.unbounded && r_.chance(6)) {
    Q max_deg = 55 * kOne / r_guard;
    if (max_deg >= 5) {
      Q deg = r_.range(5, max_deg) * kOne;
      if (r_.chance(50)) deg = -deg;
      int factor = static_cast<int>(stretch(qabs(deg) / kOne));
      if (o.lip * factor / 1000 <= 3300) {
        Val v = scalar(deg, Sign::Any, "bend", true);
        factor = static_cast<int>(stretch(v.abs_max() / kOne + 1));
        if (o.lip * factor / 1000 <= 3300) {
          b.props.push_back({"bend", v.s});
          o.lip = o.lip * factor / 1000;
          feat("mod:bend");
        }
      }
    }
  }
  if (!o.unbounded && r_.chance(7)) {
    Q max_deg = 55 * kOne / r_guard;
    if (max_deg >= 5) {
      Q deg = r_.range(5, max_deg);
      if (r_.chance(50)) deg = -deg;
      int factor = static_cast<int>(stretch(qabs(deg)));
      if (o.lip * factor / 1000 <= 3300) {
        int axis = r_.weighted({25, 25, 25, 25});
        std::string t = value(deg * kOne, r_.chance(50));
        if (axis < 3) t += std::string(" ") + "xyz"[axis];
        b.props.push_back({"twist", t});
        o.lip = o.lip * factor / 1000;
        feat(axis < 3 ? std::string("mod:twist:") + "xyz"[axis] : "mod:twist:default");
      }
    }
  }
  if (r_.chance(6)) {
    Q a = pick(100, 800, grid());
    Q f_max = std::max<Q>(8000 * kOne / a / kOne * kOne, 2 * kOne);
    Q f = pick(2 * kOne, std::min<Q>(12 * kOne, f_max), 1000);
    if (r_.chance(15)) a = -a;
    b.props.push_back({"displace", join({value(a), value(f)})});
    o.lip += static_cast<int>(qabs(a) * f / kOne / 10);
    o.ext += qabs(a);
    feat("mod:displace");
  }
  // Repetition: periods at least twice the object's size, most of the time.
  if (planned_repeat && !o.unbounded) {
    const Q e = std::max<Q>(o.ext, 300);
    const bool infinite = top && r_.chance(25);
    std::array<Q, 3> period{}, count{};
    int axes = 0;
    for (int a = 0; a < 3; ++a) {
      if (infinite && a == 1) continue;
      if (!r_.chance(infinite ? 70 : 55)) continue;
      Q factor = r_.chance(85) ? pick(400, 520, 1) : pick(220, 300, 1);  // period / extent, in percent
      period[static_cast<std::size_t>(a)] = std::max<Q>(e * factor / 100 / 100 * 100, 200);
      ++axes;
    }
    if (axes == 0) period[infinite ? 0 : static_cast<std::size_t>(r_.below(3))] = std::max<Q>(e * 45 / 10 / 100 * 100, 200);
    Q grown = e;
    if (!infinite) {
      for (int a = 0; a < 3; ++a) {
        const Q per = period[static_cast<std::size_t>(a)];
        if (!per) continue;
        // As many copies as fit the budget (a scale would shrink them all otherwise).
        Q fit = 1 + 2 * std::max<Q>(budget * 12 / 10 - grown, 0) / per;
        Q c = std::min<Q>(r_.chance(10) ? 1 : r_.range(2, 4), std::max<Q>(fit, 1));
        if (c == 1 && r_.chance(50)) c = 2;
        count[static_cast<std::size_t>(a)] = c;
        grown += (c - 1) * per / 2;
      }
    }
    b.props.push_back({"repeat", vec(period, Sign::NonNeg, "repeat", false, false).s});
    if (infinite) {
      o.unbounded = true;
      o.infinite = true;
      feat("repeat:infinite");
    } else {
      std::string t = join({value(count[0] * kOne, true), value(count[1] * kOne, true), value(count[2] * kOne, true)});
      b.props.push_back({"repeat_count", t});
      feat("repeat:limited");
      o.ext = grown;
    }
  }
  if (mirror_mask) {
    std::string t;
    for (int a = 0; a < 3; ++a)
      if (mirror_mask & (1u << a)) t += (t.empty() ? "" : " ") + std::string(1, "xyz"[a]);
    b.props.push_back({"mirror", t});
    feat("mirror");
    feat("mirror:" + std::to_string(std::popcount(mirror_mask)) + "-axes");
  }
  // Material.
  if (r_.chance(b.primitive && b.kids.empty() ? 30 : 25)) {
    b.props.push_back({"material", material_for()});
    o.bare = false;
    feat("material:use");
  }
  // Transform: rotate, then a scale that fits the budget.
  if (r_.chance(30)) {
    std::array<Q, 3> rot{};
    if (o.infinite) rot[1] = r_.range(-180, 180) * kOne;
    else
      for (Q& c : rot) {
        c = 0;
        if (!r_.chance(60)) continue;
        c = r_.range(-180, 180);
        c *= r_.chance(80) ? kOne : 1000;
      }
    b.props.push_back({"rotate", vec(rot, Sign::Any, "rotate", false, false).s});
    feat("transform:rotate");
  }
  Q s_min = kOne, s_max = kOne;
  std::string scale_text;
  if (r_.chance(20)) {
    if (r_.chance(65) || o.infinite) {
      s_min = s_max = pick(5000, 15000, 500);
      scale_text = value(s_min);
      feat("transform:scale:uniform");
    } else {
      std::array<Q, 3> s{pick(6000, 16000, 500), pick(6000, 16000, 500), pick(6000, 16000, 500)};
      s_min = std::min({s[0], s[1], s[2]});
      s_max = std::max({s[0], s[1], s[2]});
      scale_text = vec(s, Sign::Pos, "scale", false, false).s;
      feat("transform:scale:nonuniform");
    }
  }
  if (!o.unbounded && o.ext * s_max / kOne > budget * 11 / 10) {
    s_min = s_max = std::max<Q>(budget * kOne / std::max<Q>(o.ext, 1) / 100 * 100, 2500);
    scale_text = value(s_min);
    feat("transform:scale:fit");
  } else if (!o.unbounded && scale_text.empty() && o.ext > 0 && o.ext * 2 < budget && r_.chance(50)) {
    // Small (a shape's body is made once, for any use): scaled up towards the budget.
    s_min = s_max = std::min<Q>(budget * kOne / o.ext * pick(70, 100, 1) / 100 / 100 * 100, 30000);
    if (s_min > kOne) {
      scale_text = value(s_min);
      feat("transform:scale:up");
    } else {
      s_min = s_max = kOne;
    }
  }
  if (!scale_text.empty()) b.props.push_back({"scale", scale_text});
  o.ext = o.ext * s_max / kOne + 1;
  if (o.feature < kBig) o.feature = o.feature * s_min / kOne;
  // Shuffle the properties a little: their order does not matter.
  if (b.props.size() > 1 && r_.chance(30)) {
    std::size_t i = r_.below(b.props.size()), j = r_.below(b.props.size());
    std::swap(b.props[i], b.props[j]);
  }
}

Obj Generator::instance(int level, Q budget) {
  Obj o;
  std::vector<std::size_t> usable;
  for (std::size_t i = 0; i < shapes_.size(); ++i)
    if (shapes_[i].done) usable.push_back(i);
  std::size_t index;
  if (!usable.empty() && (r_.chance(55) || objects_left_ < 1 || shape_depth_ > 0 || shapes_.size() >= 3)) {
    index = usable[r_.below(usable.size())];
    feat("shape:reused");
    if (shape_depth_ > 0) feat("shape:nested");
  } else if (objects_left_ >= 1 && shape_depth_ == 0 && shapes_.size() < 3) {
    index = shapes_.size();
    shapes_.emplace_back();
    ShapeDef& s = shapes_.back();
    static const char* names[] = {"pillar", "blob", "part", "knot", "stack", "tower", "cluster", "gem"};
    s.name = std::string(names[r_.below(8)]) + std::to_string(index);
    s.body.keyword = "shape";
    s.body.label = s.name;
    std::vector<Arg>* saved = args_;
    args_ = &s.args;
    ++shape_depth_;
    Obj body;
    const Q bb = pick(5000, 10000);
    int n = static_cast<int>(r_.range(1, std::min(3, objects_left_)));
    std::vector<Obj> kids = list(1, bb, n, 0, false, false, &body);
    for (Obj& k : kids) s.body.kids.push_back(std::move(k.b));
    if (r_.chance(15)) {
      s.body.props.push_back({"rotate", "0 " + value(r_.range(-90, 90) * kOne, true) + " 0"});
      feat("shape:body-properties");
    }
    if (r_.chance(12)) {
      s.body.props.push_back({"material", material_for()});
      body.bare = false;
      feat("shape:body-properties");
    }
    --shape_depth_;
    args_ = saved;
    s.ext = body.ext;
    s.feature = body.feature;
    s.lip = body.lip;
    s.unbounded = body.unbounded;
    s.bare = body.bare;
    s.done = true;
    feat("shape:def");
  } else {
    return o;
  }
  const ShapeDef& s = shapes_[index];
  o.b.keyword = s.name;
  o.b.object = o.b.instance = true;
  feat("shape:instance");
  for (const Arg& a : s.args) {
    if (a.has_default && !r_.chance(55)) continue;
    Q u = pick(a.lo, a.hi, 10);
    std::string t;
    if (r_.chance(12) && params_.size() < 6 && a.hi - a.lo >= 200) {
      Q u1 = pick(a.lo, u, 10), u2 = pick(u, a.hi, 10);
      if (u2 <= u1) u1 = a.lo, u2 = a.hi;
      t = new_param(u1, u2).name;
      feat("shape:arg:live");
      feat("live:shape-argument");
    } else {
      t = value(u, false, u == 0 && a.sign != Sign::Any);
    }
    o.b.props.push_back({a.name, t});
    feat("shape:arg:given");
  }
  o.ext = s.ext;
  o.feature = s.feature;  // the arguments' smallest values
  o.lip = s.lip;
  o.unbounded = s.unbounded;
  o.bare = s.bare;
  if (level < max_depth_ && objects_left_ >= 1 && r_.chance(8)) {
    std::vector<Obj> kids = list(level + 1, budget, 1, 0, true, false, &o);
    for (Obj& k : kids) o.b.kids.push_back(std::move(k.b));
    feat("shape:instance-with-children");
  }
  return o;
}

// ---------------------------------------------------------------------------
// Scene blocks.

void Generator::camera() {
  if (r_.chance(4)) {  // the default camera, 0 1 -5
    cam_y_ = kOne;
    feat("camera:default");
    return;
  }
  has_camera_ = true;
  camera_.keyword = "camera";
  camera_.one_line = r_.chance(60);
  // 4.2 to 7.8 units from the origin, at least 2 across, 1.2 to 5 up.
  const Q d = pick(42000, 78000);
  const Q y_max = std::min<Q>(50000, isqrt(d * d - 20000 * 20000));
  const Q y = pick(12000, y_max);
  const Q h = isqrt(d * d - y * y);
  const Q x = pick(-h, h);
  Q z = isqrt(h * h - x * x) / 100 * 100;
  if (r_.chance(80)) z = -z;
  cam_y_ = y;
  camera_.props.push_back({"position", vec({x / 100 * 100, y, z}, Sign::Any, "camera.position", false, false).s});
  if (r_.chance(60)) camera_.props.push_back({"target", "0 0 0"});
  else camera_.props.push_back({"target", vec({pick(-5000, 5000), pick(-3000, 5000), pick(-5000, 5000)}, Sign::Any, "camera.target", false, false).s});
  if (r_.chance(60)) {
    Q fov = pick(30, 80, 1) * kOne;
    if (r_.chance(20)) fov += 5000;
    camera_.props.push_back({"fov", value(fov)});
    feat("camera:fov");
  }
  if (r_.chance(15)) {
    camera_.props.push_back({"up", r_.chance(70) ? "0 1 0" : join({value(pick(-2000, 2000)), "1", value(pick(-2000, 2000))})});
    feat("camera:up");
  }
  if (r_.chance(30)) std::swap(camera_.props[0], camera_.props[1]);
  feat("camera");
}

void Generator::render_block() {
  const bool need_epsilon = min_feature_ < 120;  // 10 x the default epsilon, with a margin
  if (!need_epsilon && !r_.chance(40)) return;
  has_render_ = true;
  render_.keyword = "render";
  render_.one_line = r_.chance(40);
  auto add = [&](const std::string& name, const std::string& text) {
    render_.props.push_back({name, text});
    feat("render:" + name);
  };
  feat("render");
  if (r_.chance(30)) {
    static const char* q[] = {"draft", "balanced", "exact"};
    std::string v = q[r_.below(3)];
    add("quality", v);
    feat("render:quality:" + v);
  }
  Q max_steps = 0;
  if (r_.chance(25)) {
    max_steps = has_plane_ ? r_.range(1024, 2048) : r_.chance(20) ? r_.range(64, 255) : r_.range(256, 2048);
    add("max_steps", value(max_steps * kOne, true));
  }
  if (r_.chance(15)) add("shadow_steps", value(r_.range(16, 1024) * kOne, true));
  const bool exact = !render_.props.empty() && render_.props.back().text == "exact";
  if (need_epsilon || r_.chance(exact ? 50 : 25)) {
    // In millionths: 10 x epsilon stays under the smallest feature.
    static const std::int64_t eps_values[] = {50, 100, 500, 1000, 2000};
    std::int64_t e = eps_values[r_.weighted({15, 25, 25, 20, 15})];
    if (min_feature_ < kBig) e = std::min<std::int64_t>(e, std::max<std::int64_t>(min_feature_ * 100 / 12, 1));
    add("epsilon", e % 100 == 0 ? value(e / 100) : fixed(e, 6));
  }
  if (r_.chance(15)) {
    Q e = pick(0, 15000, 500);
    add("epsilon_pixels", value(e, false, e == 0));
  }
  if (r_.chance(25)) add("max_distance", value(pick(20, 100, 1) * kOne));
  if (r_.chance(15)) {
    Q w = pick(10000, 20000, 500);
    add("omega", value(w, false, w == 10000 || w == 20000));
  }
  if (r_.chance(20)) {
    static const char* n[] = {"central", "forward", "tetrahedral", "analytic"};
    std::string v = n[r_.below(4)];
    add("normals", v);
    feat("render:normals:" + v);
  }
  if (r_.chance(6)) {
    std::string v = r_.chance(40) ? "fp16" : "fp32";
    add("precision", v);
    feat("render:precision:" + v);
  }
  if (r_.chance(22)) {
    std::string v = r_.chance(65) ? "soft" : "hard";
    add("shadows", v);
    feat("render:shadows:" + v);
    if (v == "soft" && r_.chance(50)) add("softness", value(pick(2, 64, 1) * kOne));
  }
  if (r_.chance(16)) add("ambient_occlusion", value(r_.range(0, 16) * kOne, true));
  if (r_.chance(10)) add("ao_distance", value(pick(1000, 10000)));
  if (r_.chance(15)) add("background", r_.chance(30) ? value(pick(0, 10000)) : join({value(pick(0, 10000)), value(pick(0, 10000)), value(pick(0, 10000))}));
  if (r_.chance(8)) {
    Q s = std::min<Q>(kOne, kOne * 1000 / std::max(root_lip_, 1000) * 9 / 10);
    s = std::max<Q>(s / 100 * 100, 500);
    add("step_scale", value(s, false, s == kOne));
  }
  (void)max_steps;
  if (render_.props.size() > 1 && r_.chance(30)) std::swap(render_.props.front(), render_.props.back());
}

void Generator::lights() {
  int n = r_.weighted({10, 50, 30, 10});
  for (int i = 0; i < n; ++i) {
    Block l;
    l.one_line = r_.chance(60);
    if (r_.chance(60)) {
      l.keyword = "directional_light";
      feat("light:directional");
      if (r_.chance(85)) {
        std::array<Q, 3> d{pick(-10000, 10000), -pick(2000, 10000), pick(-10000, 10000)};
        l.props.push_back({"direction", vec(d, Sign::Any, "light.direction", false, false).s});
      }
    } else {
      l.keyword = "point_light";
      feat("light:point");
      if (r_.chance(85))
        l.props.push_back({"position", vec({pick(-40000, 40000), pick(25000, 60000), pick(-40000, 40000)}, Sign::Any, "light.position", false, false).s});
    }
    if (r_.chance(40)) l.props.push_back({"color", r_.chance(20) ? value(pick(3000, 10000)) : join({value(pick(3000, 10000)), value(pick(3000, 10000)), value(pick(3000, 10000))})});
    if (r_.chance(40)) l.props.push_back({"intensity", value(pick(2000, 15000))});
    int sh = r_.weighted({40, 30, 30});
    if (sh == 0) l.props.push_back({"shadows", "on"}), feat("light:shadows:on");
    else if (sh == 1) l.props.push_back({"shadows", "off"}), feat("light:shadows:off");
    else feat("light:shadows:default");
    lights_.push_back(l);
  }
  if (r_.chance(35)) {
    has_ambient_ = true;
    ambient_ = r_.chance(40) ? value(pick(0, 3000)) : join({value(pick(0, 3000)), value(pick(0, 3000)), value(pick(0, 3000))});
    feat("ambient");
  }
}

// ---------------------------------------------------------------------------
// Rendering the text.

void Generator::render(std::string& s, const Block& b, int indent, bool shape_body, const ShapeDef* shape) {
  const std::string pad = tabs_ ? std::string(static_cast<std::size_t>(indent), '\t') : std::string(static_cast<std::size_t>(indent) * 2, ' ');
  const std::string inner = tabs_ ? pad + "\t" : pad + "  ";
  s += pad;
  if (shape_body) {
    s += "shape " + shape->name;
    if (!shape->args.empty() || r_.chance(30)) {
      s += "(";
      for (std::size_t i = 0; i < shape->args.size(); ++i) {
        const Arg& a = shape->args[i];
        s += (i ? ", " : "") + a.name;
        if (a.has_default) s += " = " + a.def_text;
      }
      s += ")";
    }
  } else {
    if (!b.combine.empty()) s += b.combine + " ";
    s += b.keyword;
    if (!b.label.empty()) s += " " + b.label;
  }
  s += " {";
  const bool one_line = b.one_line && b.kids.empty() && b.raw_lines.empty();
  if (one_line) {
    for (std::size_t i = 0; i < b.props.size(); ++i) s += (i ? "; " : " ") + prop_line(b.props[i]);
    if (!b.props.empty() && r_.chance(5)) s += ";";
    s += b.drop_close ? "\n" : " }\n";
    return;
  }
  if (!b.comment.empty()) s += "  # " + b.comment;
  s += "\n";
  for (std::size_t i = 0; i < b.props.size(); ++i) {
    // Two short properties on one line with ';' now and then.
    if (i + 1 < b.props.size() && r_.chance(15)) {
      s += inner + prop_line(b.props[i]) + "; " + prop_line(b.props[i + 1]) + "\n";
      ++i;
      continue;
    }
    s += inner + prop_line(b.props[i]);
    if (r_.chance(3)) s += "  # " + b.props[i].name;
    s += "\n";
  }
  for (const std::string& l : b.raw_lines) s += inner + l + "\n";
  for (const Block& k : b.kids) render(s, k, indent + 1, false, nullptr);
  if (!b.drop_close) s += pad + "}\n";
}

std::string Generator::render_text() {
  std::string s = "# sdfc scene generator, seed " + std::to_string(out_.seed) + "\n";
  for (const ParamDef& p : params_) {
    std::vector<std::string> parts = {"default " + p.def_text, "min " + p.lo_text};
    if (!p.omit_max) parts.push_back("max " + p.hi_text);
    if (p.drawn_order) std::reverse(parts.begin(), parts.end());
    s += "param " + p.name + " {";
    for (std::size_t i = 0; i < parts.size(); ++i) s += (i ? "; " : " ") + parts[i];
    s += " }\n";
  }
  for (const LetDef& l : lets_) s += "let " + l.name + " = " + l.text + "\n";
  // Scene blocks before or after the objects: their order does not matter.
  std::vector<std::string> before, after;
  auto place = [&](std::string text) {
    if (invalid_missing_brace_ || r_.chance(75)) before.push_back(std::move(text));
    else after.push_back(std::move(text));
  };
  if (has_camera_) { std::string t; render(t, camera_, 0, false, nullptr); place(t); }
  if (has_render_) { std::string t; render(t, render_, 0, false, nullptr); place(t); }
  if (has_ambient_) place("ambient " + ambient_ + "\n");
  for (const Block& l : lights_) { std::string t; render(t, l, 0, false, nullptr); place(t); }
  for (const MaterialDef& m : materials_) { std::string t; render(t, m.block, 0, false, nullptr); place(t); }
  for (const ShapeDef& sh : shapes_) {
    std::string t;
    render(t, sh.body, 0, true, &sh);
    place(t);
  }
  for (const std::string& l : extra_top_) before.push_back(l + "\n");
  for (const std::string& t : before) s += (r_.chance(15) ? "\n" : "") + t;
  if (r_.chance(30)) s += "\n# objects\n";
  for (const Block& b : objects_) render(s, b, 0, false, nullptr);
  for (const Block& b : extra_blocks_) render(s, b, 0, false, nullptr);
  for (const std::string& t : after) s += t;
  if (unmatched_close_) s += "}\n";
  if (crlf_ || cr_) {
    std::string o;
    for (char c : s) {
      if (c == '\n') o += cr_ ? "\r" : "\r\n";
      else o += c;
    }
    s = o;
  }
  return s;
}

// ---------------------------------------------------------------------------
// The scene.

GeneratedScene Generator::run() {
  camera();
  // The objects: 1 to 4 at the top, within about 2.5 units of the origin,
  // and now and then a floor among them.
  const bool floor = r_.chance(12) && objects_left_ >= 2;
  if (floor) --objects_left_;
  const int top = static_cast<int>(std::min<Q>(r_.range(1, 4), objects_left_));
  Obj scene;
  std::vector<Obj> items = list(1, 25000, top, 0, false, true, &scene);
  if (floor) {
    Obj f;
    const std::size_t at = static_cast<std::size_t>(r_.below(items.size() + 1));
    f.b.keyword = "plane";
    f.b.object = f.b.primitive = true;
    f.b.first = at == 0;
    if (at > 0 && r_.chance(30)) f.b.combine = "union";
    if (at == 0 && !items.empty()) items[0].b.first = false;
    f.b.props.push_back({"position", "0 " + value(-pick(5000, 25000)) + " 0"});
    int n = r_.weighted({50, 25, 25});
    if (n == 1) f.b.props.push_back({"normal", "0 1 0"});
    if (n == 2) f.b.props.push_back({"normal", join({value(pick(-1000, 1000)), "1", value(pick(-1000, 1000))})});
    if (r_.chance(50)) f.b.props.push_back({"material", material_for()});
    else f.bare = true;
    f.b.one_line = r_.chance(70);
    feat("primitive:plane");
    feat("plane:floor");
    has_plane_ = true;
    scene.bare = scene.bare || f.bare;
    items.insert(items.begin() + static_cast<std::ptrdiff_t>(at), std::move(f));
  }
  for (Obj& o : items) objects_.push_back(std::move(o.b));
  min_feature_ = scene.feature;
  root_lip_ = scene.lip;
  out_.features["nesting:max-level:" + std::to_string(max_level_)] += 1;
  render_block();
  lights();
  // A declared `default` material replaces the built-in one; only where an object gets it.
  if (scene.bare && r_.chance(10)) {
    MaterialDef m;
    m.name = "default";
    m.block.keyword = "material";
    m.block.label = "default";
    m.block.props.push_back({"diffuse", join({value(pick(2000, 10000)), value(pick(2000, 10000)), value(pick(2000, 10000))})});
    m.block.one_line = true;
    materials_.push_back(m);
    feat("material:default");
  }
  tabs_ = r_.chance(5);
  crlf_ = r_.chance(3);
  cr_ = !crlf_ && r_.chance(2);
  if (crlf_) feat("style:crlf");
  if (cr_) feat("style:cr");
  if (tabs_) feat("style:tabs");
  // One deliberate error, drawn after the valid scene so that the valid part is the same.
  const std::uint64_t threshold = opt_.invalid_share >= 1 ? 1000000u
                                  : opt_.invalid_share <= 0 ? 0u
                                                            : static_cast<std::uint64_t>(opt_.invalid_share * 1000000.0);
  if (r_.below(1000000) < threshold) inject();
  out_.source = render_text();
  for (const ParamDef& p : params_) out_.parameters.emplace_back(p.name, qd(p.bind));
  return out_;
}

// ---------------------------------------------------------------------------
// Invalid scenes: exactly one error.

std::string Generator::some_param_name() {
  if (!params_.empty() && r_.chance(60)) return params_[r_.below(params_.size())].name;
  const Q lo = pick(1000, 5000);
  const Q hi = pick(6000, 12000);
  return new_param(lo, hi).name;
}

void Generator::inject() {
  for (int tries = 0; tries < 40; ++tries) {
    int kind = static_cast<int>(r_.below(46));
    if (inject_kind(kind)) return;
  }
  inject_kind(1);  // an unknown property always fits
}

bool Generator::inject_kind(int kind) {
  std::vector<Block*> blocks = object_blocks();
  std::vector<Block*> prims, indep, firsts, laters, plainb;
  for (Block* b : blocks) {
    if (b->primitive) prims.push_back(b);
    if (!b->instance) plainb.push_back(b);
    for (const Prop& p : b->props)
      if (p.flags & (kIndep | kIndepVec)) { indep.push_back(b); break; }
    if (b->first) firsts.push_back(b);
    else laters.push_back(b);
  }
  auto any_of = [&](std::vector<Block*>& v) { return v[r_.below(v.size())]; };
  auto indep_prop = [&](Block* b) -> Prop* {
    std::vector<Prop*> ps;
    for (Prop& p : b->props)
      if (p.flags & (kIndep | kIndepVec)) ps.push_back(&p);
    return ps[r_.below(ps.size())];
  };
  auto new_top = [&](const std::string& text_kw) -> Block& {
    Block b;
    b.keyword = text_kw;
    b.object = true;
    b.first = false;
    b.one_line = true;
    extra_blocks_.push_back(b);
    return extra_blocks_.back();
  };
  switch (kind) {
    case 0: {  // negative or zero size
      if (indep.empty()) return false;
      Block* b = any_of(indep);
      Prop* p = indep_prop(b);
      Q v = r_.chance(20) ? 0 : -pick(100, 15000);
      if (p->flags & kIndepVec) p->text = join({value(pick(2000, 9000)), plain(v), value(pick(2000, 9000))});
      else p->text = plain(v);
      invalid(v == 0 ? "zero-size" : "negative-size", "'" + b->keyword + "' " + p->name + " " + plain(v));
      return true;
    }
    case 1: {  // unknown property
      static const char* typos[] = {"radus", "positon", "rotation", "colour", "sise", "hieght", "materail", "blnd", "twisted", "scael"};
      Block* b = blocks.empty() ? &new_top("sphere") : any_of(blocks);
      std::string t = typos[r_.below(10)];
      b->props.push_back({t, value(pick(1000, 9000))});
      invalid("unknown-property", "unknown property '" + t + "' in '" + b->keyword + "'");
      return true;
    }
    case 2: {  // misspelt blend style
      if (laters.empty()) return false;
      Block* b = any_of(laters);
      static const char* typos[] = {"smoth", "chamfr", "stair", "colums", "grove", "tounge", "soft", "round"};
      std::string t = typos[r_.below(8)];
      b->set("blend", t + " " + value(pick(500, 3000)));
      invalid("unknown-blend", "blend style '" + t + "'");
      return true;
    }
    case 3: {  // blend with an operator it does not work with
      if (laters.empty()) return false;
      Block* b = any_of(laters);
      if (b->combine == "intersect" || b->combine == "subtract") {
        static const char* styles[] = {"chamfer 0.2", "stairs 0.3 3", "columns 0.3 4", "tongue 0.1 0.1"};
        b->set("blend", styles[r_.below(4)]);
      } else {
        b->set("blend", "groove 0.1 0.1");
      }
      invalid("blend-mismatch", "'" + b->find("blend")->text + "' with " + (b->combine.empty() ? "union" : b->combine));
      return true;
    }
    case 4: {  // stairs/columns count out of range
      if (laters.empty()) return false;
      Block* b = any_of(laters);
      static const char* counts[] = {"0", "101", "2.5", "-3", "1000"};
      std::string c = counts[r_.below(5)];
      b->combine = r_.chance(50) ? "" : "union";
      b->set("blend", std::string(r_.chance(50) ? "stairs 0.3 " : "columns 0.3 ") + c);
      invalid("count-out-of-range", "blend count " + c);
      return true;
    }
    case 5: {  // repeat_polar count out of range
      if (plainb.empty()) return false;
      Block* b = any_of(plainb);
      static const char* counts[] = {"0", "1025", "2.5", "-4", "100000"};
      std::string c = counts[r_.below(5)];
      b->set("repeat_polar", c);
      invalid("count-out-of-range", "repeat_polar " + c);
      return true;
    }
    case 6: {  // repeat_count not whole / too large
      if (plainb.empty()) return false;
      Block* b = any_of(plainb);
      static const char* counts[] = {"1.5 0 0", "0 2000000 0", "0 0 0.25"};
      int i = static_cast<int>(r_.below(3));
      b->set("repeat", "1 1 1");
      b->set("repeat_count", counts[i]);
      invalid("count-out-of-range", std::string("repeat_count ") + counts[i]);
      return true;
    }
    case 7: {  // render knob out of range
      if (!has_render_) {
        has_render_ = true;
        render_.keyword = "render";
      }
      static const char* knobs[][2] = {{"max_steps", "0"},           {"max_steps", "20000"}, {"shadow_steps", "0"},
                                        {"ambient_occlusion", "65"}, {"omega", "2.5"},       {"omega", "0.5"},
                                        {"epsilon", "0"},            {"max_steps", "12.5"},  {"softness", "0"},
                                        {"step_scale", "1.5"},       {"epsilon_pixels", "-1"}, {"ao_distance", "0"}};
      int i = static_cast<int>(r_.below(12));
      render_.set(knobs[i][0], knobs[i][1]);
      invalid("render-out-of-range", std::string("render ") + knobs[i][0] + " " + knobs[i][1]);
      return true;
    }
    case 8: {  // unknown name in an expression
      if (indep.empty()) return false;
      Block* b = any_of(indep);
      Prop* p = indep_prop(b);
      static const char* names[] = {"radiuss", "sz", "heigth", "undefined_k", "Size", "PI"};
      std::string n = names[r_.below(6)];
      std::string t = r_.chance(50) ? n : "0.5 * " + n + " + 0.1";
      if (p->flags & kIndepVec) t = "0.5 " + t + " 0.5";
      p->text = t;
      invalid("unknown-name", "unknown name '" + n + "'");
      return true;
    }
    case 9: {  // unknown function
      if (indep.empty()) return false;
      Block* b = any_of(indep);
      Prop* p = indep_prop(b);
      // None of them the language's (pow, exp and floor are, since the motion functions).
      static const char* calls[] = {"tan(0.5)", "cbrt(8)", "log(2)", "exp2(0)", "sinh(1)", "ceil(1.5)"};
      std::string c = calls[r_.below(6)];
      p->text = (p->flags & kIndepVec) ? "0.5 " + c + " 0.5" : c;
      invalid("unknown-function", c);
      return true;
    }
    case 10: {  // a block never closed
      invalid_missing_brace_ = 1;
      Block* b = &objects_.back();
      if (!b->kids.empty() && r_.chance(50)) b = &b->kids.back();
      b->drop_close = true;
      invalid("missing-brace", "the '{' of '" + b->keyword + "' is never closed");
      return true;
    }
    case 11:  // an extra '}'
      unmatched_close_ = true;
      invalid("unmatched-brace", "a '}' that closes no block");
      return true;
    case 12: {  // a param where live values are not allowed
      if (plainb.empty()) return false;
      Block* b = any_of(plainb);
      std::string pn = some_param_name();
      static const char* props[] = {"rotate", "twist", "onion", "displace", "elongate", "repeat"};
      int i = static_cast<int>(r_.below(6));
      std::string t;
      switch (i) {
        case 0: t = "0 " + pn + " 0"; break;
        case 1: t = pn + " * 10"; break;
        case 2: t = pn + " / 10"; break;
        case 3: t = pn + " / 20 4"; break;
        case 4: t = pn + " 0 0"; break;
        default: t = "0 " + pn + " * 8 0"; break;
      }
      b->set(props[i], t);
      if (i == 5)  // a count needs its period: without one it would be a second error
        b->props.erase(std::remove_if(b->props.begin(), b->props.end(), [](const Prop& p) { return p.name == "repeat_count"; }), b->props.end());
      invalid("live-not-allowed", std::string("param '") + pn + "' drives '" + props[i] + "'");
      return true;
    }
    case 13: {  // a param in a primitive's baked size (round_box, capped_torus angle, ...)
      std::vector<Block*> baked;
      for (Block* b : prims)
        if (b->keyword == "round_box" || b->keyword == "box_frame" || b->keyword == "capped_torus" || b->keyword == "link" ||
            b->keyword == "pyramid" || b->keyword == "capsule" || b->keyword == "capped_cone" || b->keyword == "round_cone" ||
            b->keyword == "rounded_cylinder")
          baked.push_back(b);
      if (baked.empty()) return false;
      Block* b = any_of(baked);
      std::string pn = some_param_name();
      std::string prop = b->keyword == "capped_torus" ? (r_.chance(50) ? "angle" : "radius")
                         : b->keyword == "link"       ? "length"
                         : b->keyword == "round_box" || b->keyword == "box_frame" || b->keyword == "pyramid" ? "size"
                                                                                                              : "height";
      // The value itself stays valid for any default: only its liveness is wrong.
      std::string t = prop == "angle" ? "90 + " + pn : prop == "size" ? "2 + " + pn : "3 + " + pn;
      if (prop == "radius") t = "3 + " + pn;
      b->set(prop, t);
      if (prop == "size" && b->keyword != "pyramid") b->props.erase(std::remove_if(b->props.begin(), b->props.end(), [](const Prop& p) { return p.name == "rounding" || p.name == "thickness"; }), b->props.end());
      if (b->keyword == "capsule" || b->keyword == "round_cone" || b->keyword == "rounded_cylinder" || b->keyword == "capped_torus")
        b->props.erase(std::remove_if(b->props.begin(), b->props.end(), [](const Prop& p) { return p.name == "radius" && p.text.find(" + ") == std::string::npos; }), b->props.end());
      if (b->keyword == "capped_torus" || b->keyword == "round_cone" || b->keyword == "capsule" || b->keyword == "rounded_cylinder")
        b->props.erase(std::remove_if(b->props.begin(), b->props.end(), [](const Prop& p) { return p.name == "tube" || p.name == "bottom_radius" || p.name == "top_radius" || p.name == "rounding"; }), b->props.end());
      invalid("live-not-allowed", "param '" + pn + "' drives '" + b->keyword + "' " + prop);
      return true;
    }
    case 14: {  // a live value that leaves the property's range
      if (indep.empty()) return false;
      Block* b = any_of(indep);
      Prop* p = indep_prop(b);
      const Q lo = pick(1000, 4000);
      const Q hi = pick(5000, 9000);
      ParamDef& pd = new_param(lo, hi);
      std::string t = pd.name + " - " + plain(pd.lo + pick(100, 2000));
      p->text = (p->flags & kIndepVec) ? "0.5 0.5 " + t : t;
      invalid("live-out-of-range", "'" + p->name + " " + t + "' can be negative");
      return true;
    }
    case 15: {  // a live smooth blend radius that can be 0
      if (laters.empty()) return false;
      Block* b = any_of(laters);
      ParamDef& pd = new_param(0, pick(1000, 5000));
      b->set("blend", "smooth " + pd.name);
      invalid("live-out-of-range", "a live blend radius that can be 0");
      return true;
    }
    case 16: {  // a param's default outside its range
      ParamDef p;
      p.name = fresh_param_name();
      p.lo = pick(0, 5000), p.hi = p.lo + pick(1000, 5000);
      p.def = r_.chance(50) ? p.hi + pick(100, 5000) : p.lo - pick(100, 5000);
      p.bind = p.lo;
      p.def_text = plain(p.def), p.lo_text = plain(p.lo), p.hi_text = plain(p.hi);
      params_.push_back(p);
      invalid("param-default-out-of-range", "param '" + p.name + "' default " + plain(p.def) + " outside [" + plain(p.lo) + ", " + plain(p.hi) + "]");
      return true;
    }
    case 17: {  // a param without its range
      const Q lo = pick(1000, 4000);
      const Q hi = pick(5000, 9000);
      ParamDef& p = new_param(lo, hi);
      p.omit_max = true;
      invalid("param-missing-range", "param '" + p.name + "' has no max");
      return true;
    }
    case 18: {  // a property set twice
      if (plainb.empty()) return false;
      Block* b = any_of(plainb);
      if (b->props.empty()) b->props.push_back({"position", "0 0 0"});
      Prop p = b->props[r_.below(b->props.size())];
      b->props.push_back(p);
      invalid("duplicate-property", "'" + p.name + "' twice in '" + b->keyword + "'");
      return true;
    }
    case 19: {  // an unknown material
      Block* b = blocks.empty() ? &new_top("sphere") : any_of(blocks);
      static const char* names[] = {"rde", "golden", "nosuch", "Jade"};
      std::string n = names[r_.below(4)];
      for (const MaterialDef& m : materials_)
        if (m.name == n) return false;
      b->set("material", n);
      invalid("unknown-material", "material '" + n + "'");
      return true;
    }
    case 20: {  // a material defined twice
      std::string n = materials_.empty() ? material_for() : materials_[r_.below(materials_.size())].name;
      if (n == "default" || materials_.size() == 1) {
        // the first use of a new material: an object uses it
        if (!blocks.empty()) any_of(blocks)->set("material", n);
        else new_top("sphere").set("material", n);
      }
      MaterialDef m;
      m.name = n;
      m.block.keyword = "material";
      m.block.label = n;
      m.block.props.push_back({"diffuse", "0.5 0.5 0.5"});
      m.block.one_line = true;
      materials_.push_back(m);
      invalid("duplicate-definition", "material '" + n + "' defined twice");
      return true;
    }
    case 21: {  // a second camera
      Block c;
      c.keyword = "camera";
      c.one_line = true;
      c.props.push_back({"position", "0 2 -6"});
      if (!has_camera_) {
        has_camera_ = true;
        camera_ = c;
        camera_.props[0].text = "0 1 -5";
      }
      extra_top_.push_back("camera { position 1 2 -6 }");
      invalid("duplicate-definition", "a second camera");
      return true;
    }
    case 22: {  // camera target = position
      if (!has_camera_) return false;
      Prop* p = camera_.find("position");
      camera_.set("target", p->text);
      invalid("inconsistent-values", "camera position equals its target");
      return true;
    }
    case 23: {  // a number too large for 32-bit floats
      if (indep.empty()) return false;
      Block* b = any_of(indep);
      Prop* p = indep_prop(b);
      static const char* big[] = {"1e31", "2e35", "1e300"};
      std::string t = big[r_.below(3)];
      p->text = (p->flags & kIndepVec) ? "1 " + t + " 1" : t;
      invalid("value-too-large", "'" + p->name + " " + t + "'");
      return true;
    }
    case 24: {  // a reserved name
      static const char* names[] = {"sin", "pi", "group", "union", "mix", "let", "shape"};
      std::string n = names[r_.below(7)];
      if (r_.chance(50)) extra_top_.push_back("let " + n + " = 2");
      else extra_top_.push_back("param " + n + " { default 1; min 0; max 2 }");
      invalid("reserved-name", "'" + n + "' as a name");
      return true;
    }
    case 25: {  // the wrong number of values
      if (plainb.empty()) return false;
      Block* b = any_of(plainb);
      int i = static_cast<int>(r_.below(3));
      if (i == 0) b->set("position", "1 2");
      else if (i == 1) b->set("rotate", "45");
      else b->set("scale", "1 2");
      invalid("wrong-value-count", "'" + std::string(i == 0 ? "position" : i == 1 ? "rotate" : "scale") + "' with the wrong count");
      return true;
    }
    case 26: {  // a vector where a number belongs
      if (indep.empty()) return false;
      Block* b = any_of(indep);
      Prop* p = indep_prop(b);
      if (p->flags & kIndepVec) return false;
      p->text = "(0.5 0.5 0.5)";
      invalid("wrong-value-kind", "a vector for '" + p->name + "'");
      return true;
    }
    case 27: {  // a shape argument not given
      extra_top_.push_back("shape needy(w) { sphere { radius w } }");
      Block& b = new_top("needy");
      b.props.push_back({"position", "0 0.5 0"});
      invalid("missing-argument", "shape 'needy' used without its argument 'w'");
      return true;
    }
    case 28: {  // a shape that uses itself
      extra_top_.push_back("shape loop(r = 0.3) {\n  sphere { radius r }\n  loop { position 1 0 0 }\n}");
      new_top("loop");
      invalid("recursive-shape", "shape 'loop' uses itself");
      return true;
    }
    case 29: {  // division by zero
      if (indep.empty()) return false;
      Block* b = any_of(indep);
      Prop* p = indep_prop(b);
      std::string t = r_.chance(50) ? "1 / 0" : "0.5 / (1 - 1)";
      p->text = (p->flags & kIndepVec) ? "1 " + t + " 1" : t;
      invalid("division-by-zero", t);
      return true;
    }
    case 30: {  // the square root of a negative number
      if (indep.empty()) return false;
      Block* b = any_of(indep);
      Prop* p = indep_prop(b);
      p->text = (p->flags & kIndepVec) ? "1 sqrt(-1) 1" : "sqrt(-0.25)";
      invalid("domain-error", "sqrt of a negative number");
      return true;
    }
    case 31: {  // a size bounded by another, beyond it
      static const char* kinds[] = {"round_box { size 1; rounding 0.6 }", "capsule { height 1; radius 0.7 }",
                                    "capped_torus { radius 0.5; tube 0.6 }", "box_frame { size 1; thickness 0.5 }",
                                    "rounded_cylinder { radius 0.4; height 1; rounding 0.45 }", "round_cone { height 1; bottom_radius 0.5 }",
                                    "capped_cone { bottom_radius 0; top_radius 0 }", "link { radius 0.3; tube 0.3 }",
                                    "capped_torus { angle 400 }", "capped_torus { angle 0 }"};
      int i = static_cast<int>(r_.below(10));
      std::string k = kinds[i];
      std::string kw = k.substr(0, k.find(' '));
      std::string props = k.substr(k.find('{') + 2, k.size() - k.find('{') - 4);
      Block& b = new_top(kw);
      b.primitive = true;
      b.props.push_back({"__raw", props});
      invalid("dependent-range", k);
      return true;
    }
    case 32: {  // a word that is not one of the choices
      int i = static_cast<int>(r_.below(6));
      if (i <= 1) {
        if (plainb.empty()) return false;
        Block* b = any_of(plainb);
        if (i == 0) b->set("twist", "30 w");
        else b->set("mirror", "q");
      } else if (i == 2 || i == 3) {
        if (!has_render_) has_render_ = true, render_.keyword = "render";
        if (i == 2) render_.set("normals", "fancy");
        else render_.set("quality", "ultra");
      } else if (i == 4) {
        if (lights_.empty()) return false;
        lights_[r_.below(lights_.size())].set("shadows", "maybe");
      } else {
        if (!has_render_) has_render_ = true, render_.keyword = "render";
        render_.set("precision", "fp64");
      }
      invalid("invalid-choice", "a word that is not one of the choices");
      return true;
    }
    case 33: {  // a character outside the language
      if (plainb.empty()) return false;
      Block* b = any_of(plainb);
      static const char* chars[] = {"@", "$", "`", "\xe2\x80\xa6", "!"};
      std::string c = chars[r_.below(5)];
      b->raw_lines.push_back(c);
      invalid("unexpected-character", "character '" + c + "'");
      return true;
    }
    case 34: {  // a malformed number
      if (indep.empty()) return false;
      Block* b = any_of(indep);
      Prop* p = indep_prop(b);
      static const char* bad[] = {"1.5x", "1.2.3", "0.5m", "2e"};
      std::string t = bad[r_.below(4)];
      p->text = (p->flags & kIndepVec) ? "1 " + t + " 1" : t;
      invalid("invalid-number", t);
      return true;
    }
    case 35: {  // a group with no objects
      Block& b = new_top("group");
      b.props.push_back({"position", "0 1 0"});
      invalid("empty-group", "a group with no objects");
      return true;
    }
    case 36: {  // let inside a block
      if (plainb.empty()) return false;
      Block* b = any_of(plainb);
      b->raw_lines.push_back("let inner = 1");
      invalid("not-at-top-level", "'let' inside '" + b->keyword + "'");
      return true;
    }
    case 37: {  // a name on an object
      if (plainb.empty()) return false;
      Block* b = any_of(plainb);
      b->label = "thing";
      invalid("object-name", "'" + b->keyword + " thing { ... }'");
      return true;
    }
    case 38: {  // a light inside an object
      if (plainb.empty()) return false;
      Block* b = any_of(plainb);
      b->raw_lines.push_back("point_light { position 0 3 0 }");
      invalid("misplaced-block", "a light inside '" + b->keyword + "'");
      return true;
    }
    case 39: {  // subtract/intersect/blend on the first object of a list
      if (firsts.empty()) return false;
      Block* b = any_of(firsts);
      int i = static_cast<int>(r_.below(3));
      if (i == 0) b->combine = "subtract";
      else if (i == 1) b->combine = "intersect";
      else b->set("blend", "smooth 0.2");
      invalid("misplaced-combine", "an operator or blend on the first object of a list");
      return true;
    }
    case 40: {  // ambient with a negative component
      has_ambient_ = true;
      ambient_ = "0.1 -0.2 0.1";
      invalid("negative-value", "ambient 0.1 -0.2 0.1");
      return true;
    }
    case 41: {  // onion with a zero thickness / negative round / negative smooth k
      if (plainb.empty()) return false;
      Block* b = any_of(plainb);
      int i = static_cast<int>(r_.below(3));
      if (i == 0) b->set("onion", "0.05 0");
      else if (i == 1) b->set("round", "-0.1");
      else if (!b->first) b->set("blend", "smooth -0.2");
      else return false;
      invalid("negative-value", i == 0 ? "onion 0.05 0" : i == 1 ? "round -0.1" : "blend smooth -0.2");
      return true;
    }
    case 42: {  // repeat_count without a period on that axis
      if (plainb.empty()) return false;
      Block* b = any_of(plainb);
      b->set("repeat", "2 0 0");
      b->set("repeat_count", "2 3 0");
      invalid("missing-value", "repeat_count on an axis without a period");
      return true;
    }
    case 43: {  // an axis named twice
      if (plainb.empty()) return false;
      Block* b = any_of(plainb);
      b->set("mirror", "x x");
      invalid("inconsistent-values", "mirror x x");
      return true;
    }
    case 44: {  // an unknown block
      static const char* kws[] = {"sphre", "cube", "light", "spot_light", "torsu"};
      std::string k = kws[r_.below(5)];
      Block& b = new_top(k);
      b.props.push_back({"position", "0 1 0"});
      invalid("unknown-block", "unknown block '" + k + "'");
      return true;
    }
    default: {  // camera fov / light values out of range
      int i = static_cast<int>(r_.below(4));
      if (i == 0) {
        if (!has_camera_) has_camera_ = true, camera_.keyword = "camera";
        camera_.set("fov", r_.chance(50) ? "180" : "0");
      } else if (i == 1) {
        if (lights_.empty()) return false;
        lights_[r_.below(lights_.size())].set("intensity", "-1");
      } else if (i == 2) {
        Block l;
        l.keyword = "directional_light";
        l.one_line = true;
        l.props.push_back({"direction", "0 0 0"});
        lights_.push_back(l);
      } else {
        if (!has_camera_) return false;
        camera_.set("up", "0 0 0");
      }
      invalid("value-out-of-range", "a camera or light value out of range");
      return true;
    }
  }
}

}  // namespace

GeneratedScene generate_scene(std::uint64_t seed, const GeneratorOptions& options) {
  return Generator(seed, options).run();
}

}  // namespace sdfc::differential
