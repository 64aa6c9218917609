// Test-time glTF writers for the compressed and instanced forms production pipelines write:
// every file is made with the libraries' own encoders (meshopt_encode*, draco::Encoder), so no
// compressed asset is committed. One node, one mesh, one primitive, no materials.
#pragma once
#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "../compute/mesh.h"

namespace gltf_encode {

enum class Variant {
    Quantized,          // KHR_mesh_quantization: normalized u16 positions, the node dequantizes
    QuantizedSigned,    // KHR_mesh_quantization: non-normalized i16 positions, the node dequantizes
    MeshoptFloat,       // EXT_meshopt_compression ATTRIBUTES (float) + TRIANGLES, lossless
    MeshoptQuantized,   // the same over normalized u16 positions (stride 8), as gltfpack writes
    MeshoptExponential, // ATTRIBUTES with the EXPONENTIAL filter + INDICES (index sequence)
    Draco,              // KHR_draco_mesh_compression, positions quantized to 14 bits
};
const char* variantName(Variant v);

// Changes a document before it is written (hostile-input tests): its JSON and its buffers'
// bytes (buffer 0 holds every compressed stream and the other views).
using Tamper = std::function<void(nlohmann::json& doc, std::vector<std::vector<uint8_t>>& buffers)>;

// Writes the mesh's positions and indices in the variant (.glb by extension, else .gltf with its
// buffers as data URIs; meshopt fallback buffers have no uri). khr: KHR_meshopt_compression
// instead of EXT_ for the meshopt variants.
void writeVariant(const std::string& path, const svgen::TriangleMesh& mesh, Variant variant, bool khr = false,
                  const Tamper& tamper = {});

// builtin:city-N's layout as a ground quad and one unit box placed N times: with
// EXT_mesh_gpu_instancing on one node, or as one node per building with the same TRS.
void writeCity(const std::string& path, int boxes, bool instanced);

// A document with one triangle and the given extensionsUsed / extensionsRequired (either may be
// empty), and optionally one material with the alphaMode.
void writeWithExtensions(const std::string& path, const std::string& used, const std::string& required,
                         const std::string& alphaMode = "");

}  // namespace gltf_encode
