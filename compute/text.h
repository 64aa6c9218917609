// Error text as svgen reports it: one line, whatever the source (driver, OpenImageIO, tinygltf).
#pragma once
#include <string>

namespace svgen {

// Whitespace runs (newlines included) collapsed to single spaces, trimmed.
std::string oneLine(const std::string& text);

}  // namespace svgen
