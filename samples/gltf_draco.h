// KHR_draco_mesh_compression, decoded next to tinygltf with Debian's Draco (1.5): tinygltf's own
// Draco path allocates before anything is checked, so svgen calls the decoder itself once the
// primitive's buffer view and declared counts have been validated.
#pragma once
#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "scene.h"

namespace svgen::gltf {

// One decoded Draco mesh: per attribute (by the glTF name the extension maps it to) count *
// components floats, and the triangle list.
struct DracoMesh {
    uint64_t points = 0;
    std::map<std::string, std::vector<float>> attributes;
    std::vector<uint32_t> indices;
};

// What the primitive declares: the accessors' counts and each attribute's unique id and
// component count. Decoding fails with a named reason (LoadError) when the stream is not a
// Draco triangle mesh, is truncated or corrupt, or decodes to other counts than declared.
struct DracoDeclared {
    uint64_t points = 0;
    uint64_t indices = 0;
    std::map<std::string, std::pair<uint32_t, int>> attributes;  // name -> (unique id, components)
};
DracoMesh decodeDracoStream(const unsigned char* data, size_t size, const DracoDeclared& declared, const std::string& what);

// The member of a Draco extension object that holds the primitive's "indices" while tinygltf
// parses: tinygltf 2.7 refuses a primitive whose index accessor has no buffer view, which is how
// every Draco primitive is written.
constexpr const char* kDracoIndicesKey = "svgen:indices";

// Moves "indices" of every primitive with the extension into its extension object (above).
// Returns whether the document changed.
bool prepareDracoPrimitives(nlohmann::json& document);

// Decodes every primitive with the extension: its POSITION, JOINTS_n and WEIGHTS_n (what svgen
// reads) and indices go to new buffers, and the primitive is pointed at new accessors. The
// declared counts, all primitives together, are held to the scene budget before each decode.
void decodeDracoPrimitives(tinygltf::Model& model, const SceneBudget& budget);

}  // namespace svgen::gltf
