// glTF 2.0 writer.
//
// Design: the JSON is built with nlohmann::json; the binary payload is one buffer holding all
// positions (float32 VEC3, one accessor with min/max) followed by all indices (uint32, one
// accessor per primitive at its byte offset). Primitives are runs of equal-coloured consecutive
// triangles, which keeps the triangle order intact for exact round trips.
#include "gltf_writer.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include <nlohmann/json.hpp>

namespace svgen {
namespace {

using nlohmann::json;

constexpr int kFloat = 5126;
constexpr int kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962;
constexpr int kElementArrayBuffer = 34963;

struct Run {
    uint32_t firstTriangle = 0;
    uint32_t triangleCount = 0;
    int material = -1;
};

std::string validate(const TriangleMesh& mesh) {
    if (mesh.triangleCount() == 0) return "mesh has no triangles";
    if (mesh.indices.size() % 3 != 0) return "index count is not a multiple of 3";
    if (!mesh.triangleColors.empty() && mesh.triangleColors.size() != mesh.triangleCount())
        return "triangleColors size does not match the triangle count";
    for (uint32_t i : mesh.indices)
        if (i >= mesh.positions.size()) return "index " + std::to_string(i) + " is out of range";
    for (const glm::vec3& p : mesh.positions)
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return "non-finite position";
    for (const glm::vec3& c : mesh.triangleColors)
        if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z)) return "non-finite colour";
    return {};
}

// Consecutive triangles with equal colour become one primitive; materials are deduplicated.
std::vector<Run> colourRuns(const TriangleMesh& mesh, std::vector<glm::vec3>& materials) {
    std::vector<Run> runs;
    for (uint32_t t = 0; t < mesh.triangleCount(); ++t) {
        int material = -1;
        if (!mesh.triangleColors.empty()) {
            const glm::vec3 c = mesh.triangleColors[t];
            const auto it = std::find(materials.begin(), materials.end(), c);
            material = int(it - materials.begin());
            if (it == materials.end()) materials.push_back(c);
        }
        if (runs.empty() || runs.back().material != material) runs.push_back({t, 0, material});
        ++runs.back().triangleCount;
    }
    return runs;
}

void appendBytes(std::vector<uint8_t>& out, const void* data, size_t size) {
    const auto* p = static_cast<const uint8_t*>(data);
    out.insert(out.end(), p, p + size);
}

json positionAccessor(const TriangleMesh& mesh, size_t byteOffset) {
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (const glm::vec3& p : mesh.positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    json a = {{"bufferView", 0}, {"componentType", kFloat}, {"count", mesh.positions.size()}, {"type", "VEC3"},
              {"min", {lo.x, lo.y, lo.z}}, {"max", {hi.x, hi.y, hi.z}}};
    if (byteOffset != 0) a["byteOffset"] = byteOffset;
    return a;
}

json materialJson(glm::vec3 c) {
    return {{"pbrMetallicRoughness", {{"baseColorFactor", {double(c.x), double(c.y), double(c.z), 1.0}},
                                      {"metallicFactor", 0.0}, {"roughnessFactor", 1.0}}}};
}

// nodes empty: one node holding meshes[0] (writeGltf's file).
json buildDocument(const std::vector<TriangleMesh>& meshes, const std::vector<GltfNode>& nodes, size_t& binSize,
                   std::vector<uint8_t>& bin) {
    std::vector<glm::vec3> materials;
    std::vector<std::vector<Run>> runs;
    for (const TriangleMesh& mesh : meshes) runs.push_back(colourRuns(mesh, materials));
    std::vector<size_t> positionOffsets, indexOffsets;
    for (const TriangleMesh& mesh : meshes) {
        positionOffsets.push_back(bin.size());
        appendBytes(bin, mesh.positions.data(), mesh.positions.size() * sizeof(glm::vec3));
    }
    const size_t indexOffset = bin.size();
    for (const TriangleMesh& mesh : meshes) {
        indexOffsets.push_back(bin.size() - indexOffset);
        appendBytes(bin, mesh.indices.data(), mesh.indices.size() * sizeof(uint32_t));
    }
    binSize = bin.size();

    json accessors = json::array();
    json meshesJson = json::array();
    for (size_t m = 0; m < meshes.size(); ++m) {
        const size_t position = accessors.size();
        accessors.push_back(positionAccessor(meshes[m], positionOffsets[m]));
        json primitives = json::array();
        for (const Run& run : runs[m]) {
            accessors.push_back({{"bufferView", 1}, {"byteOffset", indexOffsets[m] + size_t(run.firstTriangle) * 12},
                                 {"componentType", kUnsignedInt}, {"count", size_t(run.triangleCount) * 3},
                                 {"type", "SCALAR"}});
            json prim = {{"attributes", {{"POSITION", position}}}, {"indices", accessors.size() - 1}, {"mode", 4}};
            if (run.material >= 0) prim["material"] = run.material;
            primitives.push_back(prim);
        }
        meshesJson.push_back({{"primitives", primitives}});
    }
    json nodesJson = json::array(), roots = json::array();
    if (nodes.empty()) nodesJson.push_back({{"mesh", 0}});
    for (const GltfNode& n : nodes)
        nodesJson.push_back({{"mesh", n.mesh},
                             {"translation", {n.translation.x, n.translation.y, n.translation.z}},
                             {"rotation", {n.rotation.x, n.rotation.y, n.rotation.z, n.rotation.w}},
                             {"scale", {n.scale.x, n.scale.y, n.scale.z}}});
    for (size_t i = 0; i < nodesJson.size(); ++i) roots.push_back(i);
    json doc = {
        {"asset", {{"version", "2.0"}, {"generator", "svgen"}}},
        {"scene", 0},
        {"scenes", json::array({{{"nodes", roots}}})},
        {"nodes", nodesJson},
        {"meshes", meshesJson},
        {"accessors", accessors},
        {"bufferViews", json::array({{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", indexOffset}, {"target", kArrayBuffer}},
                                     {{"buffer", 0}, {"byteOffset", indexOffset}, {"byteLength", binSize - indexOffset},
                                      {"target", kElementArrayBuffer}}})},
        {"buffers", json::array({{{"byteLength", binSize}}})},
    };
    if (!materials.empty()) {
        doc["materials"] = json::array();
        for (const glm::vec3& c : materials) doc["materials"].push_back(materialJson(c));
    }
    return doc;
}

void padTo4(std::vector<uint8_t>& bytes, uint8_t fill) {
    while (bytes.size() % 4 != 0) bytes.push_back(fill);
}

void appendU32(std::vector<uint8_t>& out, uint32_t v) { appendBytes(out, &v, 4); }

std::vector<uint8_t> glbBytes(const json& doc, std::vector<uint8_t> bin) {
    const std::string text = doc.dump();
    std::vector<uint8_t> jsonChunk(text.begin(), text.end());
    padTo4(jsonChunk, ' ');
    padTo4(bin, 0);
    std::vector<uint8_t> out;
    appendBytes(out, "glTF", 4);
    appendU32(out, 2);
    appendU32(out, uint32_t(12 + 8 + jsonChunk.size() + 8 + bin.size()));
    appendU32(out, uint32_t(jsonChunk.size()));
    appendBytes(out, "JSON", 4);
    out.insert(out.end(), jsonChunk.begin(), jsonChunk.end());
    appendU32(out, uint32_t(bin.size()));
    appendBytes(out, "BIN\0", 4);
    out.insert(out.end(), bin.begin(), bin.end());
    return out;
}

bool isGlbPath(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext == ".glb";
}

bool writeFile(const std::string& path, const void* data, size_t size, std::string& error) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (out) out.write(static_cast<const char*>(data), std::streamsize(size));
    if (out) out.close();
    if (!out) error = "cannot write '" + path + "'";
    return bool(out);
}

}  // namespace

std::string base64Encode(const std::vector<uint8_t>& bytes) {
    static const char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    for (size_t i = 0; i < bytes.size(); i += 3) {
        const size_t n = std::min<size_t>(3, bytes.size() - i);
        uint32_t v = uint32_t(bytes[i]) << 16;
        if (n > 1) v |= uint32_t(bytes[i + 1]) << 8;
        if (n > 2) v |= bytes[i + 2];
        out += kAlphabet[(v >> 18) & 63];
        out += kAlphabet[(v >> 12) & 63];
        out += n > 1 ? kAlphabet[(v >> 6) & 63] : '=';
        out += n > 2 ? kAlphabet[v & 63] : '=';
    }
    return out;
}

namespace {

bool writeDocument(const std::string& path, const std::vector<TriangleMesh>& meshes, const std::vector<GltfNode>& nodes,
                   std::string& error) {
    size_t bytes = 0;
    for (const TriangleMesh& mesh : meshes) {
        error = validate(mesh);
        if (!error.empty()) {
            error = "cannot write '" + path + "': " + error;
            return false;
        }
        bytes += mesh.positions.size() * sizeof(glm::vec3) + mesh.indices.size() * 4;
    }
    if (bytes > (size_t(1) << 31)) {
        error = "cannot write '" + path + "': mesh too large for one glTF buffer";
        return false;
    }
    size_t binSize = 0;
    std::vector<uint8_t> bin;
    json doc = buildDocument(meshes, nodes, binSize, bin);
    if (isGlbPath(path)) {
        const std::vector<uint8_t> glb = glbBytes(doc, std::move(bin));
        return writeFile(path, glb.data(), glb.size(), error);
    }
    doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64Encode(bin);
    const std::string text = doc.dump(1);
    return writeFile(path, text.data(), text.size(), error);
}

}  // namespace

bool writeGltf(const std::string& path, const TriangleMesh& mesh, std::string& error) {
    return writeDocument(path, {mesh}, {}, error);
}

bool writeGltfNodes(const std::string& path, const std::vector<TriangleMesh>& meshes, const std::vector<GltfNode>& nodes,
                    std::string& error) {
    const auto finite = [](auto v) {
        for (int k = 0; k < int(v.length()); ++k)
            if (!std::isfinite(v[k])) return false;
        return true;
    };
    if (meshes.empty() || nodes.empty()) {
        error = "cannot write '" + path + "': no meshes or no nodes";
        return false;
    }
    for (const GltfNode& n : nodes) {
        if (n.mesh >= meshes.size()) {
            error = "cannot write '" + path + "': node names mesh " + std::to_string(n.mesh) + ", which is not there";
            return false;
        }
        if (!finite(n.translation) || !finite(n.rotation) || !finite(n.scale)) {
            error = "cannot write '" + path + "': non-finite node transform";
            return false;
        }
    }
    return writeDocument(path, meshes, nodes, error);
}

}  // namespace svgen
