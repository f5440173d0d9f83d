// The syntax tree: blocks, properties and values, exactly as written.
// It knows nothing of spheres or lights; the lowering checks meaning.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "diag/source.h"

namespace sdfc::ast {

struct Value {
  // Invalid: a malformed number, already reported; checks skip it without a second error.
  enum class Kind { Number, Name, Invalid } kind = Kind::Number;
  double number = 0;
  std::string name;
  Span span;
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

struct File {
  std::vector<Property> properties;
  std::vector<Block> blocks;
};

const char* combine_keyword(Combine c);

}  // namespace sdfc::ast
