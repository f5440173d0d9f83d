#include "driver/depfile.h"

namespace sdfc {

namespace {

std::string escaped(std::string_view path) {
  std::string out;
  for (char c : path) {
    if (c == ' ' || c == '#' || c == '\\') out += '\\';
    if (c == '$') out += '$';
    out += c;
  }
  return out;
}

}  // namespace

std::string make_depfile(std::string_view target, std::string_view scene, const std::vector<std::string>& included) {
  std::string out = escaped(target) + ":";
  out += " " + escaped(scene);
  for (const std::string& f : included) out += " \\\n  " + escaped(f);
  return out + "\n";
}

}  // namespace sdfc
