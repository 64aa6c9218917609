// PNG files for Image8 (OpenImageIO): part of svgen_eval, which the CLI and the tests link; the
// svgen library itself never touches files.
#pragma once
#include <string>

#include "image.h"

namespace svgen {

bool writePng(const std::string& path, const Image8& image, std::string& error);
bool readPng(const std::string& path, Image8& image, std::string& error);  // keeps the file's channels

}  // namespace svgen
