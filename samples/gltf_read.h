// Validated accessor reads shared by the glTF loader's files (implemented in scene.cpp, where
// tinygltf's implementation and the range checks live). Every range is checked before anything is
// read; failures throw LoadError with a one-line message naming `what`.
#pragma once
#include <tiny_gltf.h>

#include <string>
#include <vector>

namespace svgen::gltf {

// Floats of an accessor of the given TINYGLTF_TYPE_*: FLOAT, or normalized (UNSIGNED_)BYTE/SHORT
// when allowNormalized; count * components values, finite.
std::vector<float> readFloats(const tinygltf::Model& model, int accessor, int type, bool allowNormalized, const std::string& what);
// Floats of an accessor as KHR_mesh_quantization allows them: FLOAT, or BYTE/SHORT (and, with
// allowUnsigned, UNSIGNED_BYTE/SHORT), normalized or not (then the integer value itself).
std::vector<float> readQuantizedFloats(const tinygltf::Model& model, int accessor, int type, bool allowUnsigned,
                                       const std::string& what);
// Unsigned integers (UNSIGNED_BYTE/SHORT/INT) of an accessor of the given type.
std::vector<uint32_t> readUnsigned(const tinygltf::Model& model, int accessor, int type, const std::string& what);
// The element count of an accessor (validated index).
uint64_t accessorCount(const tinygltf::Model& model, int accessor, const std::string& what);

}  // namespace svgen::gltf
