#include "driver/parameter_values.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "lower/property_reader.h"

namespace sdfc {

std::string assign_parameters(ir::Module& module, std::span<const std::string> assignments) {
  std::vector<std::string> given;
  for (const std::string& assignment : assignments) {
    const std::size_t equals = assignment.find('=');
    if (equals == std::string::npos || equals == 0)
      return fmt::format("--param '{}': expected NAME=VALUE", assignment);
    const std::string name = assignment.substr(0, equals), text = assignment.substr(equals + 1);
    // The last would silently win: two values for one parameter is a mistake.
    if (std::find(given.begin(), given.end(), name) != given.end())
      return fmt::format("--param {} is given more than once", name);
    given.push_back(name);
    ir::Parameter* parameter = nullptr;
    std::vector<std::string> names;
    for (ir::Parameter& p : module.parameters) {
      names.push_back(p.name);
      if (p.name == name) parameter = &p;
    }
    if (!parameter) {
      if (names.empty()) return fmt::format("--param '{}': the scene declares no parameters", name);
      const std::string suggestion = did_you_mean(name, names);
      return fmt::format("--param '{}': no such parameter{}", name,
                         suggestion.empty() ? "" : fmt::format("; did you mean '{}'?", suggestion));
    }
    if (parameter->role != ir::ParameterRole::User)
      return fmt::format("--param {}: '{}' is the animation's clock; give the instant with --time SECONDS", name, name);
    double value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || error != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
      return fmt::format("--param {}: '{}' is not a number", name, text);
    if (value < parameter->min || value > parameter->max)
      return fmt::format("--param {}: {} is outside its declared range [{}, {}]", name, text, parameter->min,
                         parameter->max);
    parameter->value = value;
  }
  return {};
}

std::vector<float> parameter_push_values(const ir::Module& module) {
  std::vector<float> values;
  for (const ir::Parameter& p : module.parameters) values.push_back(static_cast<float>(p.value));
  return values;
}

}  // namespace sdfc
