// `precision fp16`: the scene's distance function in half precision. The
// emitter's 32-bit GLSL (the function and the shaders/ snippets it calls) is
// retyped token by token: float and vecN/matN become float16_t and
// f16vecN/f16matN, every float literal gets the `hf` suffix, a live parameter
// is converted where it is read. GLSL overloads by argument type, so the
// half-precision functions sit beside the 32-bit ones the material, the
// gradient and the lighting still use.
#pragma once
#include <optional>
#include <string>
#include <string_view>

namespace sdfc::codegen {

struct HalfPrecisionText {
  std::string text;
  // The first literal beyond half precision's largest finite value (65504), as written.
  std::optional<std::string> out_of_range;
};

HalfPrecisionText to_half_precision(std::string_view glsl);

}  // namespace sdfc::codegen
