// EXT_mesh_gpu_instancing: a node's instances, each placed like a child node of it. For now
// the loader bakes every instance into the triangle soup (the API that takes instances is
// another issue); the scene budget counts instances x triangles before anything is read.
#pragma once
#include <tiny_gltf.h>

#include <cstdint>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

namespace svgen::gltf {

// How many instances the node's extension declares (its attribute accessors' common count,
// validated without reading them); nothing when the node has no extension.
std::optional<uint64_t> instanceCount(const tinygltf::Model& model, int node);

// The instances' local matrices T * R * S from TRANSLATION, ROTATION and SCALE (float, or the
// integer forms KHR_mesh_quantization allows), in order; empty when the node has none.
std::vector<glm::dmat4> instanceMatrices(const tinygltf::Model& model, int node);

}  // namespace svgen::gltf
