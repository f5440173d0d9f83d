// The syntax tree: blocks, properties and values, exactly as written.
// It knows nothing of spheres or lights; the lowering checks meaning.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "diag/source.h"

namespace sdfc::ast {

// An arithmetic expression as written: `height / 2`, `sin(a) * r`, `(1 2 3) * s`.
struct Expr {
  enum class Kind { Number, Name, Negate, Binary, Call, Vector } kind = Kind::Number;
  char op = 0;        // Binary: '+', '-', '*' or '/'
  double number = 0;  // Number
  std::string name;   // Name; Call: the function
  Span span;          // the whole expression
  Span name_span;     // Call: the function's name
  std::vector<Expr> args;  // Negate: 1, Binary: 2, Call: the arguments, Vector: 3
};

struct Value {
  // Invalid: a malformed number, already reported; checks skip it without a second error.
  // A lone number or name stays Number or Name; anything more is an Expression.
  enum class Kind { Number, Name, Invalid, Expression } kind = Kind::Number;
  double number = 0;
  std::string name;
  Span span;
  std::shared_ptr<const Expr> expr;  // Expression
};

// `name value value ...` on one line.
struct Property {
  std::string name;
  Span name_span;
  std::vector<Value> values;
  Span span;  // name through last value
};

// How an object joins the shape built so far (`subtract sphere { ... }`).
enum class Combine { Union, Intersect, Subtract };

// `[combine] keyword [label] { properties and blocks }`
struct Block {
  std::optional<Combine> combine;
  Span combine_span;
  std::string keyword;
  Span keyword_span;
  std::string label;  // empty when absent
  Span label_span;
  std::vector<Property> properties;
  std::vector<Block> blocks;  // in source order
  Span span;                  // keyword through closing brace
  // Refused by the parser (nested too deep; already an error): its contents
  // are dropped, and nothing is reported about what it lacks.
  bool refused = false;
};

// `let NAME = value` (a number) or `let NAME = x y z` (a vector), at the top of a scene.
struct Let {
  std::string name;
  Span name_span;
  std::vector<Value> values;
  Span span;
};

// `shape NAME(arg = default, ...) { objects }`: objects defined once, placed
// as `NAME { position ...; arg value }`.
struct ShapeArgument {
  std::string name;
  Span name_span;
  std::vector<Value> default_values;  // empty: every use must give it
};
struct Shape {
  std::string name;
  Span name_span;
  std::vector<ShapeArgument> arguments;
  Block body;  // keyword "shape"; its blocks are the shape's objects
};

// A whole scene, its included files spliced in where they were included.
struct File {
  std::vector<Property> properties;
  std::vector<Block> blocks;
  std::vector<Let> lets;      // in source order: each sees only those before it
  std::vector<Shape> shapes;  // in source order
};

const char* combine_keyword(Combine c);

}  // namespace sdfc::ast
