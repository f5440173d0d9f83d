// A seeded, deterministic, grammar-directed generator of sdfc scenes for
// differential testing (in the spirit of Csmith): every construct of
// grammar/reference.md, valid by construction, or with exactly one
// deliberate error. The same seed gives the same text on every platform,
// compiler and standard library: the generator has its own PRNG
// (xoshiro256** seeded by splitmix64), decides everything in integer
// arithmetic (numbers are integers in units of 1e-4, written out as
// decimals), never evaluates two draws in one expression (argument order is
// unspecified), and calls no function of libm. GENERATOR.md describes what
// it makes and why.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace sdfc::differential {

struct GeneratorOptions {
  int max_objects = 10;      // object blocks in all: top-level, nested, a shape's body (once) and each use of a shape (one each)
  int max_depth = 3;         // levels of object blocks in object blocks: a top-level object (or one in a shape's body) is level 1
  double invalid_share = 0;  // share of scenes deliberately made invalid (0..1)
};

struct GeneratedScene {
  std::uint64_t seed = 0;
  std::string source;        // the .sdf text
  bool meant_valid = true;   // false: one deliberate error was injected (which must get a diagnostic)
  std::string invalid_reason;  // what was broken, when !meant_valid
  // Each declared `param`, in declaration order, with the value the runner should bind (inside [min, max]).
  std::vector<std::pair<std::string, double>> parameters;

  // Added fields.
  // A short stable key of the injected error's kind ("negative-size", "missing-brace", ...), when !meant_valid.
  std::string invalid_kind;
  // The constructs the scene uses and how many times ("primitive:sphere", "blend:groove", "mod:twist:x",
  // "render:omega", "live:sphere.radius", "shape:arg:required", "expr:sin", "invalid:missing-brace", ...),
  // for coverage counts over many seeds. GENERATOR.md lists the families of keys.
  std::map<std::string, int> features;
};

GeneratedScene generate_scene(std::uint64_t seed, const GeneratorOptions& options = {});

}  // namespace sdfc::differential
