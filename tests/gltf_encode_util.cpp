// Test-time glTF writers (see gltf_encode_util.h).
//
// Design: a tiny document builder (JSON via nlohmann, binary chunks as byte vectors) and one
// function per variant that fills it with the encoders' output; .gltf files carry their buffers
// as data URIs, .glb files buffer 0 as the BIN chunk. Draco's point count after encoding is read
// back with its own decoder, since the encoder may split or merge points: the accessors must
// declare what the stream decodes to.
#include "gltf_encode_util.h"

#include <draco/compression/decode.h>
#include <draco/compression/encode.h>
#include <draco/mesh/triangle_soup_mesh_builder.h>
#include <meshoptimizer.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "../samples/gltf_writer.h"

namespace gltf_encode {

namespace {

using nlohmann::json;
constexpr int kI16 = 5122, kU16 = 5123, kU32 = 5125, kFloat = 5126;

struct Doc {
    json doc = {{"asset", {{"version", "2.0"}}}, {"bufferViews", json::array()}, {"accessors", json::array()}};
    std::vector<std::vector<uint8_t>> buffers{{}};
    std::vector<bool> fallback{false};

    int buffer(bool isFallback) {
        buffers.emplace_back();
        fallback.push_back(isFallback);
        return int(buffers.size()) - 1;
    }
    size_t append(int b, const void* data, size_t size) {
        std::vector<uint8_t>& bin = buffers[size_t(b)];
        while (bin.size() % 4) bin.push_back(0);
        const size_t offset = bin.size();
        const auto* p = static_cast<const uint8_t*>(data);
        bin.insert(bin.end(), p, p + size);
        return offset;
    }
    int view(const void* data, size_t size, int stride = 0) {
        json v = {{"buffer", 0}, {"byteOffset", append(0, data, size)}, {"byteLength", size}};
        if (stride) v["byteStride"] = stride;
        doc["bufferViews"].push_back(v);
        return int(doc["bufferViews"].size()) - 1;
    }
    int accessor(int view, int componentType, size_t count, const char* type, bool normalized = false) {
        json a = {{"componentType", componentType}, {"count", count}, {"type", type}};
        if (view >= 0) a["bufferView"] = view;
        if (normalized) a["normalized"] = true;
        doc["accessors"].push_back(a);
        return int(doc["accessors"].size()) - 1;
    }
    void use(const std::string& ext, bool required) {
        doc["extensionsUsed"].push_back(ext);
        if (required) doc["extensionsRequired"].push_back(ext);
    }
    void write(const std::string& path) {
        const bool glb = path.size() > 4 && path.substr(path.size() - 4) == ".glb";
        doc["buffers"] = json::array();
        for (size_t b = 0; b < buffers.size(); ++b) {
            if (b == 0 && buffers[0].empty()) {
                doc["buffers"].push_back({{"byteLength", 1}, {"uri", "data:application/octet-stream;base64,AA=="}});
                continue;
            }
            json buffer = {{"byteLength", buffers[b].size()}};
            if (fallback[b]) buffer["extensions"] = fallbackExt;
            else if (!(glb && b == 0)) buffer["uri"] = "data:application/octet-stream;base64," + svgen::base64Encode(buffers[b]);
            doc["buffers"].push_back(buffer);
        }
        std::ofstream out(path, std::ios::binary);
        std::string text = doc.dump();
        if (!glb) {
            out << text;
            return;
        }
        while (text.size() % 4) text += ' ';
        std::vector<uint8_t> bin = buffers[0];
        while (bin.size() % 4) bin.push_back(0);
        const auto u32 = [&](uint32_t v) { out.write(reinterpret_cast<const char*>(&v), 4); };
        out.write("glTF", 4);
        u32(2);
        u32(uint32_t(12 + 8 + text.size() + 8 + bin.size()));
        u32(uint32_t(text.size()));
        u32(0x4E4F534Au);
        out << text;
        u32(uint32_t(bin.size()));
        u32(0x004E4942u);
        out.write(reinterpret_cast<const char*>(bin.data()), std::streamsize(bin.size()));
    }
    json fallbackExt;
};

void singleNode(Doc& d, json primitive, json node = json::object()) {
    d.doc["meshes"] = json::array({{{"primitives", json::array({primitive})}}});
    node["mesh"] = 0;
    d.doc["nodes"] = json::array({node});
    d.doc["scenes"] = json::array({{{"nodes", {0}}}});
    d.doc["scene"] = 0;
}

// Quantization to [0, 65535] per axis; the node's translation and scale undo it.
std::vector<uint16_t> quantize(const svgen::TriangleMesh& m, int components, json& node, bool normalized) {
    const svgen::Bounds b = m.bounds();
    const glm::vec3 extent = glm::max(b.max - b.min, glm::vec3(1e-6f));
    const float steps = normalized ? 65535.0f : 32767.0f;
    std::vector<uint16_t> q(m.positions.size() * size_t(components), 0);
    for (size_t i = 0; i < m.positions.size(); ++i)
        for (int k = 0; k < 3; ++k) {
            const float t = (m.positions[i][k] - b.min[k]) / extent[k];
            q[i * size_t(components) + size_t(k)] = uint16_t(std::lround(std::clamp(t, 0.0f, 1.0f) * steps));
        }
    const glm::vec3 scale = normalized ? extent : extent / steps;
    node["translation"] = {b.min.x, b.min.y, b.min.z};
    node["scale"] = {scale.x, scale.y, scale.z};
    return q;
}

// A compressed view: the stream in buffer `source`, the fallback in buffer `fallback`.
int meshoptView(Doc& d, int source, int fallback, const std::vector<unsigned char>& stream, size_t count, size_t stride,
                const char* mode, const char* filter, bool khr) {
    const std::string ext = khr ? "KHR_meshopt_compression" : "EXT_meshopt_compression";
    json e = {{"buffer", source}, {"byteOffset", d.append(source, stream.data(), stream.size())}, {"byteLength", stream.size()},
              {"byteStride", stride}, {"count", count}, {"mode", mode}};
    if (filter) e["filter"] = filter;
    const size_t size = count * stride;
    const size_t offset = d.buffers[size_t(fallback)].size();
    d.buffers[size_t(fallback)].resize(offset + ((size + 3) / 4) * 4);  // only its length is written
    json v = {{"buffer", fallback}, {"byteOffset", offset}, {"byteLength", size}, {"extensions", {{ext, e}}}};
    if (std::string(mode) == "ATTRIBUTES") v["byteStride"] = stride;
    d.doc["bufferViews"].push_back(v);
    return int(d.doc["bufferViews"].size()) - 1;
}

std::vector<unsigned char> encodeVertices(const void* data, size_t count, size_t stride) {
    std::vector<unsigned char> out(meshopt_encodeVertexBufferBound(count, stride));
    out.resize(meshopt_encodeVertexBuffer(out.data(), out.size(), data, count, stride));
    return out;
}

void writeMeshopt(Doc& d, const svgen::TriangleMesh& m, Variant v, bool khr) {
    const std::string ext = khr ? "KHR_meshopt_compression" : "EXT_meshopt_compression";
    d.use(ext, true);
    const int source = 0, fallback = d.buffer(true);
    d.fallbackExt = {{ext, {{"fallback", true}}}};
    json node = json::object();
    int position = -1;
    const size_t n = m.positions.size();
    if (v == Variant::MeshoptQuantized) {
        d.use("KHR_mesh_quantization", true);
        const std::vector<uint16_t> q = quantize(m, 4, node, true);
        position = d.accessor(meshoptView(d, source, fallback, encodeVertices(q.data(), n, 8), n, 8, "ATTRIBUTES", nullptr, khr),
                              kU16, n, "VEC3", true);
    } else if (v == Variant::MeshoptExponential) {
        std::vector<uint32_t> encoded(n * 3);
        meshopt_encodeFilterExp(encoded.data(), n, 12, 18, &m.positions[0].x);
        position = d.accessor(meshoptView(d, source, fallback, encodeVertices(encoded.data(), n, 12), n, 12, "ATTRIBUTES",
                                          "EXPONENTIAL", khr),
                              kFloat, n, "VEC3");
    } else {
        position = d.accessor(meshoptView(d, source, fallback, encodeVertices(m.positions.data(), n, 12), n, 12, "ATTRIBUTES",
                                          nullptr, khr),
                              kFloat, n, "VEC3");
    }
    const size_t ni = m.indices.size();
    std::vector<unsigned char> stream;
    const char* mode = "TRIANGLES";
    if (v == Variant::MeshoptExponential) {
        stream.resize(meshopt_encodeIndexSequenceBound(ni, n));
        stream.resize(meshopt_encodeIndexSequence(stream.data(), stream.size(), m.indices.data(), ni));
        mode = "INDICES";
    } else {
        stream.resize(meshopt_encodeIndexBufferBound(ni, n));
        stream.resize(meshopt_encodeIndexBuffer(stream.data(), stream.size(), m.indices.data(), ni));
    }
    const int indices = d.accessor(meshoptView(d, source, fallback, stream, ni, 4, mode, nullptr, khr), kU32, ni, "SCALAR");
    singleNode(d, {{"attributes", {{"POSITION", position}}}, {"indices", indices}}, node);
}

void writeDraco(Doc& d, const svgen::TriangleMesh& m) {
    d.use("KHR_draco_mesh_compression", true);
    draco::TriangleSoupMeshBuilder builder;
    const uint32_t faces = m.triangleCount();
    builder.Start(int(faces));
    const int att = builder.AddAttribute(draco::GeometryAttribute::POSITION, 3, draco::DT_FLOAT32);
    for (uint32_t f = 0; f < faces; ++f)
        builder.SetAttributeValuesForFace(att, draco::FaceIndex(f), &m.positions[m.indices[3 * f]].x,
                                          &m.positions[m.indices[3 * f + 1]].x, &m.positions[m.indices[3 * f + 2]].x);
    const std::unique_ptr<draco::Mesh> mesh = builder.Finalize();
    draco::Encoder encoder;
    encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, 14);
    draco::EncoderBuffer buffer;
    if (!encoder.EncodeMeshToBuffer(*mesh, &buffer).ok()) throw std::runtime_error("Draco encoding failed");
    // What the stream decodes to, which the accessors must declare.
    draco::DecoderBuffer in;
    in.Init(buffer.data(), buffer.size());
    draco::Decoder decoder;
    auto decoded = decoder.DecodeMeshFromBuffer(&in);
    if (!decoded.ok()) throw std::runtime_error("Draco round trip failed");
    const draco::Mesh& back = *decoded.value();
    const uint32_t id = back.GetNamedAttribute(draco::GeometryAttribute::POSITION)->unique_id();
    const int view = d.view(buffer.data(), buffer.size());
    const int position = d.accessor(-1, kFloat, back.num_points(), "VEC3");
    const int indices = d.accessor(-1, kU32, size_t(back.num_faces()) * 3, "SCALAR");
    json ext = {{"bufferView", view}, {"attributes", {{"POSITION", id}}}};
    singleNode(d, {{"attributes", {{"POSITION", position}}}, {"indices", indices}, {"extensions", {{"KHR_draco_mesh_compression", ext}}}});
}

}  // namespace

const char* variantName(Variant v) {
    switch (v) {
        case Variant::Quantized: return "quantized";
        case Variant::QuantizedSigned: return "quantized_signed";
        case Variant::MeshoptFloat: return "meshopt_float";
        case Variant::MeshoptQuantized: return "meshopt_quantized";
        case Variant::MeshoptExponential: return "meshopt_exponential";
        default: return "draco";
    }
}

void writeVariant(const std::string& path, const svgen::TriangleMesh& mesh, Variant variant, bool khr, const Tamper& tamper) {
    Doc d;
    if (variant == Variant::Quantized || variant == Variant::QuantizedSigned) {
        d.use("KHR_mesh_quantization", true);
        json node = json::object();
        const bool normalized = variant == Variant::Quantized;
        const std::vector<uint16_t> q = quantize(mesh, 4, node, normalized);
        const int position = d.accessor(d.view(q.data(), q.size() * 2, 8), normalized ? kU16 : kI16, mesh.positions.size(),
                                        "VEC3", normalized);
        const int indices = d.accessor(d.view(mesh.indices.data(), mesh.indices.size() * 4), kU32, mesh.indices.size(), "SCALAR");
        singleNode(d, {{"attributes", {{"POSITION", position}}}, {"indices", indices}}, node);
    } else if (variant == Variant::Draco) {
        writeDraco(d, mesh);
    } else {
        writeMeshopt(d, mesh, variant, khr);
    }
    if (tamper) tamper(d.doc, d.buffers);
    d.write(path);
}

void writeCity(const std::string& path, int boxes, bool instanced) {
    Doc d;
    const std::vector<glm::vec3> unit = {{-0.5f, 0, -0.5f}, {0.5f, 0, -0.5f}, {0.5f, 0, 0.5f}, {-0.5f, 0, 0.5f},
                                         {-0.5f, 1, -0.5f}, {0.5f, 1, -0.5f}, {0.5f, 1, 0.5f}, {-0.5f, 1, 0.5f}};
    const std::vector<uint32_t> faces = {0, 1, 2, 0, 2, 3, 4, 6, 5, 4, 7, 6, 0, 4, 5, 0, 5, 1,
                                         1, 5, 6, 1, 6, 2, 2, 6, 7, 2, 7, 3, 3, 7, 4, 3, 4, 0};
    const int side = int(std::ceil(std::sqrt(double(boxes))));
    const float half = 0.5f * float(side) + 1.0f;
    const std::vector<glm::vec3> ground = {{-half, 0, -half}, {half, 0, -half}, {half, 0, half}, {-half, 0, half}};
    const std::vector<uint32_t> groundFaces = {0, 2, 1, 0, 3, 2};
    const int boxPos = d.accessor(d.view(unit.data(), unit.size() * 12), kFloat, unit.size(), "VEC3");
    const int boxIdx = d.accessor(d.view(faces.data(), faces.size() * 4), kU32, faces.size(), "SCALAR");
    const int groundPos = d.accessor(d.view(ground.data(), ground.size() * 12), kFloat, ground.size(), "VEC3");
    const int groundIdx = d.accessor(d.view(groundFaces.data(), groundFaces.size() * 4), kU32, groundFaces.size(), "SCALAR");
    d.doc["meshes"] = json::array({{{"primitives", {{{"attributes", {{"POSITION", groundPos}}}, {"indices", groundIdx}}}}},
                                   {{"primitives", {{{"attributes", {{"POSITION", boxPos}}}, {"indices", boxIdx}}}}}});
    d.doc["nodes"] = json::array({{{"mesh", 0}}});
    const auto draw = [](uint32_t box, uint32_t k) {
        uint32_t h = box * 0x9E3779B1u ^ (k + 1u) * 0x85EBCA77u;
        h ^= h >> 15, h *= 0x2C1B3C6Du, h ^= h >> 12, h *= 0x297A2D39u, h ^= h >> 15;
        return float(h >> 8) / float(1u << 24);
    };
    std::vector<float> t, r, s;
    for (int b = 0; b < boxes; ++b) {
        const uint32_t i = uint32_t(b);
        const float yaw = 1.5707964f * draw(i, 4);
        t.insert(t.end(), {-0.5f * float(side) + float(b % side) + 0.5f, 0.0f, -0.5f * float(side) + float(b / side) + 0.5f});
        r.insert(r.end(), {0.0f, std::sin(0.5f * yaw), 0.0f, std::cos(0.5f * yaw)});
        s.insert(s.end(), {0.2f + 0.3f * draw(i, 0), 0.3f + 2.7f * draw(i, 2) * draw(i, 3), 0.2f + 0.3f * draw(i, 1)});
    }
    std::vector<int> roots = {0};
    if (instanced) {
        d.use("EXT_mesh_gpu_instancing", false);
        const size_t n = size_t(boxes);
        json attributes = {{"TRANSLATION", d.accessor(d.view(t.data(), t.size() * 4), kFloat, n, "VEC3")},
                           {"ROTATION", d.accessor(d.view(r.data(), r.size() * 4), kFloat, n, "VEC4")},
                           {"SCALE", d.accessor(d.view(s.data(), s.size() * 4), kFloat, n, "VEC3")}};
        d.doc["nodes"].push_back({{"mesh", 1}, {"extensions", {{"EXT_mesh_gpu_instancing", {{"attributes", attributes}}}}}});
        roots.push_back(1);
    } else {
        for (int b = 0; b < boxes; ++b) {
            const size_t i = size_t(b);
            d.doc["nodes"].push_back({{"mesh", 1},
                                      {"translation", {t[3 * i], t[3 * i + 1], t[3 * i + 2]}},
                                      {"rotation", {r[4 * i], r[4 * i + 1], r[4 * i + 2], r[4 * i + 3]}},
                                      {"scale", {s[3 * i], s[3 * i + 1], s[3 * i + 2]}}});
            roots.push_back(b + 1);
        }
    }
    d.doc["scenes"] = json::array({{{"nodes", roots}}});
    d.doc["scene"] = 0;
    d.write(path);
}

void writeWithExtensions(const std::string& path, const std::string& used, const std::string& required,
                         const std::string& alphaMode) {
    Doc d;
    const std::vector<glm::vec3> tri = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    const int position = d.accessor(d.view(tri.data(), tri.size() * 12), kFloat, 3, "VEC3");
    json primitive = {{"attributes", {{"POSITION", position}}}};
    if (!alphaMode.empty()) {
        d.doc["materials"] = json::array({{{"alphaMode", alphaMode}}});
        primitive["material"] = 0;
    }
    if (!used.empty()) d.use(used, false);
    if (!required.empty()) d.use(required, true);
    singleNode(d, primitive);
    d.write(path);
}

}  // namespace gltf_encode
