// EXT_meshopt_compression and KHR_meshopt_compression, decoded next to tinygltf with Debian's
// meshoptimizer 0.18: the document is prepared before tinygltf parses it (fallback buffers get a
// placeholder), and every compressed buffer view is decoded into a buffer of its own afterwards,
// so the loader's accessor checks then see plain data.
#pragma once
#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include <cstdint>
#include <string>
#include <vector>

#include "scene.h"

namespace svgen::gltf {

// Gives every buffer with no "uri" that a meshopt extension marks as a fallback a one-byte data
// URI, which tinygltf 2.7 needs (it refuses a .gltf buffer with no uri, and copies a GLB's BIN
// chunk into it). Returns whether the document changed.
bool prepareMeshoptFallbacks(nlohmann::json& document);

enum class MeshoptMode { Attributes, Triangles, Indices };
enum class MeshoptFilter { None, Octahedral, Quaternion, Exponential };

// One compressed stream as the extension describes it (validated by decodeMeshoptViews).
struct MeshoptStream {
    MeshoptMode mode = MeshoptMode::Attributes;
    MeshoptFilter filter = MeshoptFilter::None;
    uint64_t count = 0;
    uint64_t stride = 0;
    bool khr = false;  // KHR_meshopt_compression (named in errors)
};

// Decodes count * stride bytes from the stream. Throws LoadError naming the reason for streams
// that are truncated, corrupt, of a codec version meshoptimizer 0.18 does not decode, or whose
// decoded size exceeds maxBytes (checked before anything is allocated).
std::vector<unsigned char> decodeMeshoptStream(const unsigned char* data, size_t size, const MeshoptStream& stream,
                                               uint64_t maxBytes, const std::string& what);

// Decodes every buffer view that carries either extension into a new buffer and points the view
// at it. The decoded sizes together must fit budget.maxBytes. Views without the extension must
// not use a fallback buffer, and no stream may live in one.
void decodeMeshoptViews(tinygltf::Model& model, const SceneBudget& budget);

}  // namespace svgen::gltf
