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

// Standard base64 (RFC 4648, with padding).
std::string base64Encode(const std::vector<uint8_t>& bytes);

}  // namespace svgen
