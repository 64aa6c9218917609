#include "mask_png.h"

#include <stdexcept>

#include <svgen/samples/usage_error.h>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>

namespace embed {

void writeMaskPng(const std::string& path, const std::vector<uint8_t>& pixels, uint32_t width, uint32_t height) {
    if (pixels.size() != size_t(width) * height) throw std::logic_error("writeMaskPng: pixel count does not match the size");
    if (!stbi_write_png(path.c_str(), int(width), int(height), 1, pixels.data(), int(width)))
        throw svgen::cli::UsageError("cannot write '" + path + "'");
}

}  // namespace embed
