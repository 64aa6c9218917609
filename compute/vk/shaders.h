#pragma once
#include <cstddef>
#include <cstdint>

namespace svgen::vk {
struct EmbeddedShader {
    const char* name;  // file name in shaders/, e.g. "facing.comp"
    const uint32_t* code;
    size_t size;       // bytes
};
// nullptr when no such shader was compiled into the binary.
const EmbeddedShader* findShader(const char* name);
using ShaderLookup = const EmbeddedShader* (*)(const char* name);
}  // namespace svgen::vk
