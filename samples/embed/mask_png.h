// One 8-bit grey PNG per mask (stb_image_write).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace embed {

// Throws svgen::cli::UsageError (exit 2, as svgen render) naming the path when the file cannot be written.
void writeMaskPng(const std::string& path, const std::vector<uint8_t>& pixels, uint32_t width, uint32_t height);

}  // namespace embed
