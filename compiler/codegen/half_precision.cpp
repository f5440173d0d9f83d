#include "codegen/half_precision.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <string>
#include <string_view>

namespace sdfc::codegen {

namespace {

constexpr double kHalfMax = 65504;

// length() in half precision squares the components, so it overflows to
// infinity once they pass 256, and a shape's distance is then infinite (an
// overestimate the march steps through) wherever p / size is that large:
// 13 units from a 0.05-wide ellipsoid (the differential tester, seed 8319).
// With the largest component factored out it overflows only where the length does.
constexpr std::string_view kHalfLength = R"(// length() without overflow while the length fits half precision.
float16_t half_length(float16_t v) { return abs(v); }
float16_t half_length(f16vec2 v) {
  float16_t s = max(abs(v.x), abs(v.y));
  return s > 0.0hf ? s * length(v / s) : 0.0hf;
}
float16_t half_length(f16vec3 v) {
  float16_t s = max(abs(v.x), max(abs(v.y), abs(v.z)));
  return s > 0.0hf ? s * length(v / s) : 0.0hf;
}

)";

bool identifier_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool identifier_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

std::string_view half_type(std::string_view word) {
  if (word == "float") return "float16_t";
  if (word == "vec2") return "f16vec2";
  if (word == "vec3") return "f16vec3";
  if (word == "vec4") return "f16vec4";
  if (word == "mat2") return "f16mat2";
  if (word == "mat3") return "f16mat3";
  return {};
}

// One line of the emitter's text retyped (comments are line comments, so a
// line is retyped on its own).
void retype(std::string_view in, HalfPrecisionText& out, bool& uses_length) {
  std::size_t i = 0;
  while (i < in.size()) {
    char c = in[i];
    if (c == '/' && i + 1 < in.size() && in[i + 1] == '/') {  // a comment, as it is
      std::size_t end = in.find('\n', i);
      end = end == std::string_view::npos ? in.size() : end;
      out.text += in.substr(i, end - i);
      i = end;
    } else if (identifier_start(c)) {
      std::size_t end = i;
      while (end < in.size() && identifier_char(in[end])) ++end;
      std::string_view word = in.substr(i, end - i);
      constexpr std::string_view kParams = ".params[";
      if (word == "pc" && in.substr(end, kParams.size()) == kParams) {  // a live parameter, 32-bit in the push constants
        std::size_t close = in.find(']', end);
        out.text += "float16_t(";
        out.text += in.substr(i, close + 1 - i);
        out.text += ")";
        i = close + 1;
        continue;
      }
      std::string_view half = half_type(word);
      if (word == "length") half = "half_length", uses_length = true;
      out.text += half.empty() ? word : half;
      i = end;
    } else if (digit(c) || (c == '.' && i + 1 < in.size() && digit(in[i + 1]))) {
      std::size_t end = i;
      bool is_float = false;
      while (end < in.size() && (digit(in[end]) || in[end] == '.')) is_float |= in[end++] == '.';
      if (end < in.size() && (in[end] == 'e' || in[end] == 'E')) {
        is_float = true;
        ++end;
        if (end < in.size() && (in[end] == '+' || in[end] == '-')) ++end;
        while (end < in.size() && digit(in[end])) ++end;
      }
      std::string_view number = in.substr(i, end - i);
      out.text += number;
      if (is_float && (end >= in.size() || !identifier_char(in[end]))) {  // no suffix of its own
        out.text += "hf";
        if (!out.out_of_range && std::abs(std::strtod(std::string(number).c_str(), nullptr)) > kHalfMax)
          out.out_of_range = std::string(number);
      }
      i = end;
    } else {
      out.text += c;
      ++i;
    }
  }
}

// A primitive's half-precision formula squares and multiplies its
// coordinates over its size, so far from a small shape an intermediate
// overflows 65504 and the distance comes out infinite or NaN: a pyramid
// 0.31 wide a few units away, under a smooth blend that then made a NaN
// (the differential tester, seed 4729). Where the half result is not
// finite, the 32-bit formula (beside it for the material and the gradient;
// the line's 32-bit literals pick that overload, the half coordinates
// widen) gives the distance, within half precision's range: far from the
// shape, so rare, and a step or two per ray.
// The emitter writes each primitive as `float dN = sd_NAME(...);`.
std::string full_precision_fallback(std::string_view line) {
  const std::size_t start = line.find_first_not_of(' ');
  constexpr std::string_view kFloat = "float d";
  if (start == std::string_view::npos || line.substr(start, kFloat.size()) != kFloat) return {};
  const std::size_t name_end = line.find(" = sd_", start);
  const std::size_t end = line.find(");", name_end);
  if (name_end == std::string_view::npos || end == std::string_view::npos) return {};
  const std::string_view name = line.substr(start + 6, name_end - start - 6);
  const std::string_view call = line.substr(name_end + 3, end + 1 - name_end - 3);
  std::string out(start, ' ');
  out += "if (!(abs(" + std::string(name) + ") <= 65504.0hf)) " + std::string(name) + " = float16_t(clamp(" +
         std::string(call) + ", -65504.0, 65504.0));\n";
  return out;
}

}  // namespace

HalfPrecisionText to_half_precision(std::string_view in) {
  HalfPrecisionText out;
  out.text.reserve(in.size() + in.size() / 4);
  bool uses_length = false;
  for (std::size_t at = 0; at < in.size();) {
    std::size_t end = in.find('\n', at);
    end = end == std::string_view::npos ? in.size() : end + 1;
    const std::string_view line = in.substr(at, end - at);
    retype(line, out, uses_length);
    out.text += full_precision_fallback(line);
    at = end;
  }
  if (uses_length) out.text = std::string(kHalfLength) + out.text;
  return out;
}

}  // namespace sdfc::codegen
