// Writes a TriangleMesh as a self-contained glTF 2.0 file that loadGltf reads back exactly.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "../compute/mesh.h"

namespace svgen {

// .glb (case-insensitive) gives a binary GLB; anything else a .gltf JSON file with the buffer
// embedded as a base64 data: URI. One node, one mesh, one shared float32 POSITION accessor and
// one primitive per run of consecutive triangles with the same colour (materials deduplicated,
// colour as baseColorFactor), so triangle order, positions and indices survive a round trip.
// A mesh without triangleColors is written without materials. Returns false with a one-line
// error for an empty or inconsistent mesh or an unwritable path.
bool writeGltf(const std::string& path, const TriangleMesh& mesh, std::string& error);

// One node of writeGltfNodes: meshes[mesh] placed by translation, rotation (a unit quaternion,
// x, y, z, w) and scale, as glTF's node TRS.
struct GltfNode {
    uint32_t mesh = 0;
    glm::vec3 translation{0.0f};
    glm::vec4 rotation{0.0f, 0.0f, 0.0f, 1.0f};
    glm::vec3 scale{1.0f};
};

// Several meshes, each written like writeGltf's one (its own POSITION accessor, a primitive per
// colour run, materials deduplicated across all of them), and one root node per entry of nodes,
// so that nodes sharing a mesh stay one mesh in the file (what `gltf-transform instance` turns
// into EXT_mesh_gpu_instancing). Returns false with a one-line error as writeGltf does, also for
// a node naming a mesh that is not there or a non-finite transform.
bool writeGltfNodes(const std::string& path, const std::vector<TriangleMesh>& meshes, const std::vector<GltfNode>& nodes,
                    std::string& error);

// Standard base64 (RFC 4648, with padding).
std::string base64Encode(const std::vector<uint8_t>& bytes);

}  // namespace svgen
