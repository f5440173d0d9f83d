// Files from shaders/ compiled into the binary (see cmake/EmbedFiles.cmake).
#pragma once
#include <span>
#include <string_view>

namespace sdfc::embedded {

struct EmbeddedFile {
  std::string_view path;      // relative to shaders/, e.g. "sdf/sphere.glsl"
  std::string_view contents;
};

std::span<const EmbeddedFile> all_files();

// The contents of `path`; aborts on an unknown path (a build error, not a user error).
std::string_view file(std::string_view path);

}  // namespace sdfc::embedded
