// Stable codes for every kind of diagnostic, for tools that read
// --diagnostics-format=json or sarif (editors, CI annotations). A code never
// changes meaning and is never reused; grammar/reference.md's "Diagnostic
// codes" table documents each one (tests/compiler/diagnostic_codes_test.cpp
// keeps the two in step). Numbering: E1xx characters and numbers, E2xx syntax,
// E3xx includes, E4xx names and structure, E5xx values, E6xx limits and
// precision, E7xx command line and output, E9xx internal; W1xx warnings.
#pragma once
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace sdfc {

// X(Name, "CODE", "what it means")
#define SDFC_DIAGNOSTIC_CODES(X)                                                                    \
  X(Unclassified, "E000", "a diagnostic without a code of its own (a bug in sdfc if ever seen)")    \
  X(UnexpectedCharacter, "E101", "a character that is not part of the language, or a byte that is not UTF-8 text") \
  X(UnterminatedString, "E102", "a string is not closed with '\"' before the end of its line") \
  X(InvalidNumber, "E103", "a malformed number, e.g. '1.5x', '1.2.3' or a lone '.'") \
  X(NumberOutOfRange, "E104", "a number too large even for a 64-bit float") \
  X(UnexpectedToken, "E201", "the parser expected one thing (a name, '{', a value, ',' or ')') and found another") \
  X(ExpectedLineEnd, "E202", "a property, let or include goes on past its values (end it with a new line or ';')") \
  X(UnmatchedCloseBrace, "E203", "a '}' that closes no block") \
  X(UnclosedBlock, "E204", "a block's '{' is never closed by a '}'") \
  X(NotAtTopLevel, "E205", "'include', 'let' or 'shape' inside a block: they belong at the top level of a file") \
  X(IncludeNotFound, "E301", "an included file cannot be opened (no name given, missing, a directory or unreadable)") \
  X(IncludeCycle, "E302", "a file includes itself, directly or through other files") \
  X(IncludeTooDeep, "E303", "includes nest deeper than the limit") \
  X(IncludeTooLarge, "E304", "an included file is larger than the limit for a scene file") \
  X(IncludeUnavailable, "E305", "'include' in a scene compiled from memory, which has no directory to include from") \
  X(UnknownProperty, "E401", "a property that the block does not have") \
  X(DuplicateProperty, "E402", "a property set more than once in one block") \
  X(UnknownBlock, "E403", "a block that is no object, shape or scene block") \
  X(UnknownName, "E404", "a name in a value that is no let, parameter, shape argument or constant") \
  X(UnknownFunction, "E405", "a call of a function that does not exist") \
  X(UnknownMaterial, "E406", "an object names a material that is not defined") \
  X(DuplicateDefinition, "E407", "a let, parameter, shape, shape argument, material, camera or render block defined twice") \
  X(ReservedName, "E408", "a built-in name, property or block used as the name of a let, parameter, shape or argument") \
  X(MisplacedBlock, "E409", "a block where it cannot appear (e.g. a light inside an object)") \
  X(BadBlockName, "E410", "a name on a block that takes none, or a param or material without a name") \
  X(MisplacedCombine, "E411", "'union', 'intersect', 'subtract' or 'blend' with no object before it to act on") \
  X(BlendMismatch, "E412", "a blend style used with an operator it does not work with") \
  X(NoObjects, "E413", "a scene, group or shape with no objects in it") \
  X(RecursiveShape, "E414", "a shape that uses itself, directly or through other shapes") \
  X(MissingValue, "E415", "a value that must be given is not (a shape argument without default, a param's range, a let's value)") \
  X(WrongValueCount, "E501", "the wrong number of values for a property, let, argument or function call") \
  X(WrongValueKind, "E502", "a value of the wrong kind, e.g. a name where a number belongs or a vector where a number does") \
  X(InvalidChoice, "E503", "a word that is not one of those allowed there (an axis, 'on' or 'off', a blend style)") \
  X(ValueOutOfRange, "E504", "a value outside the range its property allows") \
  X(InconsistentValues, "E505", "values that are each allowed but do not go together (e.g. a camera's position equal to its target)") \
  X(ValueTooLarge, "E506", "a value too large to compute with in 32-bit floats, or not finite") \
  X(DivisionByZero, "E507", "a division by zero, or by a live value that can be zero") \
  X(DomainError, "E508", "a function applied outside its domain (the square root of a negative number)") \
  X(LiveValueNotAllowed, "E509", "a live parameter drives a value that is baked into the shader") \
  X(LiveValueOutOfRange, "E510", "a live value that can leave the range its property allows as its parameter varies") \
  X(NotRepresentable, "E601", "values combine into numbers the GPU's 32-bit floats cannot hold (too large, or too small to be normal)") \
  X(ShadingOverflow, "E602", "a light or material so bright that shading with it overflows 32-bit floats") \
  X(NestingTooDeep, "E603", "blocks, or the parts of one expression, nest deeper than the limit") \
  X(TooManyOperators, "E604", "an expression with more binary operators than the limit") \
  X(LiveExpressionTooLarge, "E605", "a live value that would be more operations in the shader than the limit") \
  X(TooManyObjects, "E606", "a scene with more objects than the limit") \
  X(TooManyLights, "E607", "a scene with more lights than the limit") \
  X(TooManyParameters, "E608", "a scene with more live parameters than the limit") \
  X(InterpreterLimit, "E609", "the scene is too large or too deeply nested for the interpreter backend") \
  X(UnreadableInput, "E701", "the scene file cannot be read (missing, a directory, unreadable)")   \
  X(SourceTooLarge, "E702", "the scene file is larger than the limit for a scene file")            \
  X(BadParameterValue, "E703", "a --param NAME=VALUE names no live parameter or gives a bad value") \
  X(BadQualityFlag, "E704", "a quality flag's value is not allowed")                                \
  X(PassPipeline, "E705", "--passes or --print-ir-after names no pass")                              \
  X(ShaderGeneration, "E706", "the scene cannot be made into a shader (e.g. too large)")            \
  X(Internal, "E901", "an internal compiler error: a bug in sdfc, please report it")                \
  X(UnusedMaterial, "W101", "a material that no object uses") \
  X(CameraInsideObject, "W102", "the camera is inside an object or on its surface") \
  X(FeatureBelowEpsilon, "W103", "an object has a feature smaller than 10 x epsilon, which the hit test blurs") \
  X(BeyondMaxDistance, "W104", "an object lies beyond max_distance, so it is never drawn") \
  X(FloatPrecisionLoss, "W105", "part of the scene is so far away that floating-point spacing there is coarser than epsilon") \
  X(SlowHorizon, "W106", "rays towards a plane's horizon need more than max_steps steps") \
  X(LoopLimit, "W107", "a pixel may take more loop iterations than Mesa's lavapipe allows") \
  X(UnboundedDistortion, "W108", "a distortion of an unbounded shape cannot be bounded; the march uses a fixed step scale") \
  X(SlowDistortion, "W109", "a distortion raises the Lipschitz bound, so rays near it take shorter, slower steps") \
  X(InterpreterPrecision, "W701", "the interpreter backend ignores the scene's precision")          \
  X(ShaderNote, "W702", "a note from code generation (e.g. a fallback it took)")                     \
  X(InterpreterNormals, "W703", "the interpreter backend differences normals ('normals analytic' is for the specialized shader)")

enum class DiagnosticCode : std::uint16_t {
#define SDFC_CODE_ENUM(name, code, summary) name,
  SDFC_DIAGNOSTIC_CODES(SDFC_CODE_ENUM)
#undef SDFC_CODE_ENUM
};

struct DiagnosticCodeInfo {
  DiagnosticCode code;
  std::string_view id;       // "E201"
  std::string_view name;     // "UnexpectedToken"
  std::string_view summary;  // one line, as in the reference
};

std::span<const DiagnosticCodeInfo> all_diagnostic_codes();
const DiagnosticCodeInfo& info(DiagnosticCode code);
std::optional<DiagnosticCode> diagnostic_code_from_id(std::string_view id);

}  // namespace sdfc
