// glTF 2.0 loading, camera framing and the default light.
//
// Design: tinygltf only parses the container (JSON or GLB, buffers and data URIs); images are
// neither decoded nor read from disk. tinygltf 2.7 trusts every offset and count it hands back,
// so each accessor, buffer view and index is re-validated here before a byte is read, with
// overflow-safe uint64 arithmetic. Validation failures throw LoadError internally and come out
// of loadGltf as a one-line message; nothing is added to the scene unless loading succeeds.
// Node walks are bounded in depth and total visits so cycles and exponential DAGs cannot hang.
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>

#include "scene.h"

#include "load_guard.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace svgen {
namespace {

using tinygltf::Accessor;
using tinygltf::Model;

[[noreturn]] void fail(const std::string& message) { throw LoadError(message); }

constexpr uint64_t kMaxAccessorCount = uint64_t(1) << 26;
constexpr uint64_t kMaxSceneTriangles = uint64_t(1) << 26;
constexpr uint64_t kMaxNodeVisits = uint64_t(1) << 20;
constexpr int kMaxNodeDepth = 256;
const glm::vec3 kDefaultColor(0.8f);

bool ignoreImage(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int,
                 void*) {
    return true;
}

std::string lowerExtension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

bool hasGlbMagic(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    char magic[4] = {};
    return in.read(magic, 4) && std::memcmp(magic, "glTF", 4) == 0;
}

void parseFile(const std::string& path, Model& model, std::vector<std::string>& notes) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) fail("cannot read '" + path + "': no such file");
    tinygltf::TinyGLTF parser;
    parser.SetImageLoader(&ignoreImage, nullptr);
    std::string err, warn;
    const bool binary = lowerExtension(path) == ".glb" || hasGlbMagic(path);
    const bool ok = binary ? parser.LoadBinaryFromFile(&model, &err, &warn, path)
                           : parser.LoadASCIIFromFile(&model, &err, &warn, path);
    if (!ok) {
        const std::string why = oneLine(err.empty() ? warn : err);
        fail("cannot read '" + path + "': " + (why.empty() ? "unknown tinygltf error" : why));
    }
    if (!oneLine(warn).empty()) notes.push_back("tinygltf: " + oneLine(warn));
}

// --- Validated byte access -------------------------------------------------------------------

struct ByteRange {
    const unsigned char* data = nullptr;
    uint64_t size = 0;
};

bool fits(uint64_t offset, uint64_t length, uint64_t size) { return offset <= size && length <= size - offset; }

ByteRange bufferViewRange(const Model& model, int viewIndex, const std::string& owner) {
    if (viewIndex < 0 || size_t(viewIndex) >= model.bufferViews.size())
        fail(owner + " references missing buffer view " + std::to_string(viewIndex));
    const tinygltf::BufferView& view = model.bufferViews[size_t(viewIndex)];
    if (view.buffer < 0 || size_t(view.buffer) >= model.buffers.size())
        fail("buffer view " + std::to_string(viewIndex) + " references missing buffer " + std::to_string(view.buffer));
    const std::vector<unsigned char>& data = model.buffers[size_t(view.buffer)].data;
    if (!fits(view.byteOffset, view.byteLength, data.size()))
        fail("buffer view " + std::to_string(viewIndex) + " exceeds buffer " + std::to_string(view.buffer));
    return {data.data() + view.byteOffset, view.byteLength};
}

uint64_t elementSize(const Accessor& accessor, int index) {
    const int component = tinygltf::GetComponentSizeInBytes(uint32_t(accessor.componentType));
    const int components = tinygltf::GetNumComponentsInType(uint32_t(accessor.type));
    if (component <= 0 || components <= 0)
        fail("accessor " + std::to_string(index) + " has an invalid component type or type");
    return uint64_t(component) * uint64_t(components);
}

void copyDense(const Model& model, const Accessor& accessor, int index, uint64_t elem, std::vector<unsigned char>& out) {
    const std::string name = "accessor " + std::to_string(index);
    const ByteRange range = bufferViewRange(model, accessor.bufferView, name);
    const uint64_t declared = model.bufferViews[size_t(accessor.bufferView)].byteStride;
    const uint64_t stride = declared ? declared : elem;
    if (stride < elem) fail(name + " byteStride " + std::to_string(stride) + " is smaller than its element size");
    if (accessor.count == 0) return;
    const uint64_t span = (uint64_t(accessor.count) - 1) * stride + elem;
    if (!fits(accessor.byteOffset, span, range.size))
        fail(name + " exceeds buffer view " + std::to_string(accessor.bufferView));
    const unsigned char* src = range.data + accessor.byteOffset;
    for (uint64_t i = 0; i < accessor.count; ++i) std::memcpy(out.data() + i * elem, src + i * stride, elem);
}

uint32_t readUnsigned(const unsigned char* p, int componentType) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return *p;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            uint16_t v;
            std::memcpy(&v, p, 2);
            return v;
        }
        default: {
            uint32_t v;
            std::memcpy(&v, p, 4);
            return v;
        }
    }
}

uint64_t unsignedSize(int componentType) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return 4;
        default: return 0;
    }
}

ByteRange sparseSection(const Model& model, int view, int offset, uint64_t bytes, const std::string& name) {
    const ByteRange range = bufferViewRange(model, view, name);
    if (offset < 0 || !fits(uint64_t(offset), bytes, range.size))
        fail(name + " exceeds buffer view " + std::to_string(view));
    return {range.data + offset, bytes};
}

void applySparse(const Model& model, const Accessor& accessor, int index, uint64_t elem, std::vector<unsigned char>& out) {
    const std::string name = "sparse accessor " + std::to_string(index);
    const auto& sparse = accessor.sparse;
    if (sparse.count < 1 || uint64_t(sparse.count) > accessor.count) fail(name + " has an invalid count");
    const uint64_t count = uint64_t(sparse.count);
    const uint64_t indexSize = unsignedSize(sparse.indices.componentType);
    if (indexSize == 0) fail(name + " has an invalid index component type");
    const ByteRange indices =
        sparseSection(model, sparse.indices.bufferView, sparse.indices.byteOffset, count * indexSize, name);
    const ByteRange values = sparseSection(model, sparse.values.bufferView, sparse.values.byteOffset, count * elem, name);
    for (uint64_t i = 0; i < count; ++i) {
        const uint32_t target = readUnsigned(indices.data + i * indexSize, sparse.indices.componentType);
        if (target >= accessor.count) fail(name + " index " + std::to_string(target) + " is out of range");
        std::memcpy(out.data() + uint64_t(target) * elem, values.data + i * elem, elem);
    }
}

// The accessor's elements, tightly packed, with any sparse substitution applied.
std::vector<unsigned char> accessorBytes(const Model& model, int index, uint64_t& elem) {
    if (index < 0 || size_t(index) >= model.accessors.size()) fail("missing accessor " + std::to_string(index));
    const Accessor& accessor = model.accessors[size_t(index)];
    elem = elementSize(accessor, index);
    if (accessor.count > kMaxAccessorCount)
        fail("accessor " + std::to_string(index) + " count " + std::to_string(accessor.count) + " is too large");
    std::vector<unsigned char> out(accessor.count * elem, 0);
    if (accessor.bufferView >= 0) copyDense(model, accessor, index, elem, out);
    if (accessor.sparse.isSparse) applySparse(model, accessor, index, elem, out);
    return out;
}

std::vector<glm::vec3> readPositions(const Model& model, int index) {
    if (index < 0 || size_t(index) >= model.accessors.size()) fail("missing POSITION accessor " + std::to_string(index));
    const Accessor& accessor = model.accessors[size_t(index)];
    if (accessor.type != TINYGLTF_TYPE_VEC3) fail("POSITION accessor " + std::to_string(index) + " is not VEC3");
    if (accessor.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) fail("unsupported POSITION component type");
    uint64_t elem = 0;
    const std::vector<unsigned char> bytes = accessorBytes(model, index, elem);
    std::vector<glm::vec3> positions(accessor.count);
    if (!bytes.empty()) std::memcpy(positions.data(), bytes.data(), bytes.size());
    for (const glm::vec3& p : positions)
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            fail("POSITION accessor " + std::to_string(index) + " has non-finite values");
    return positions;
}

std::vector<uint32_t> readIndices(const Model& model, int index, uint64_t vertexCount) {
    if (index < 0) {
        std::vector<uint32_t> sequential(vertexCount);
        for (uint64_t i = 0; i < vertexCount; ++i) sequential[i] = uint32_t(i);
        return sequential;
    }
    if (size_t(index) >= model.accessors.size()) fail("missing index accessor " + std::to_string(index));
    const Accessor& accessor = model.accessors[size_t(index)];
    const uint64_t size = unsignedSize(accessor.componentType);
    if (accessor.type != TINYGLTF_TYPE_SCALAR || size == 0)
        fail("index accessor " + std::to_string(index) + " is not an unsigned integer scalar");
    uint64_t elem = 0;
    const std::vector<unsigned char> bytes = accessorBytes(model, index, elem);
    std::vector<uint32_t> indices(accessor.count);
    for (uint64_t i = 0; i < accessor.count; ++i) {
        indices[i] = readUnsigned(bytes.data() + i * size, accessor.componentType);
        if (indices[i] >= vertexCount)
            fail("index " + std::to_string(indices[i]) + " in accessor " + std::to_string(index) + " is out of range");
    }
    return indices;
}

// --- Primitives ------------------------------------------------------------------------------

std::vector<uint32_t> toTriangleList(const std::vector<uint32_t>& v, int mode) {
    std::vector<uint32_t> out;
    const size_t n = v.size();
    if (mode == TINYGLTF_MODE_TRIANGLES) {
        out.assign(v.begin(), v.begin() + long(n - n % 3));
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
        for (size_t i = 0; i + 2 < n; ++i) {
            const bool odd = i % 2 == 1;
            out.insert(out.end(), {v[i], v[odd ? i + 2 : i + 1], v[odd ? i + 1 : i + 2]});
        }
    } else {
        for (size_t i = 1; i + 1 < n; ++i) out.insert(out.end(), {v[0], v[i], v[i + 1]});
    }
    return out;
}

const char* modeName(int mode) {
    switch (mode) {
        case TINYGLTF_MODE_POINTS: return "POINTS";
        case TINYGLTF_MODE_LINE: return "LINES";
        case TINYGLTF_MODE_LINE_LOOP: return "LINE_LOOP";
        case 3: return "LINE_STRIP";
        default: return "unknown";
    }
}

glm::vec3 materialColor(const Model& model, int material) {
    if (material < 0) return kDefaultColor;
    if (size_t(material) >= model.materials.size()) fail("primitive references missing material " + std::to_string(material));
    const std::vector<double>& f = model.materials[size_t(material)].pbrMetallicRoughness.baseColorFactor;
    if (f.size() < 3) return kDefaultColor;
    const glm::vec3 color{float(f[0]), float(f[1]), float(f[2])};
    if (!std::isfinite(color.x) || !std::isfinite(color.y) || !std::isfinite(color.z))
        fail("material " + std::to_string(material) + " has a non-finite baseColorFactor");
    return color;
}

struct Walker {
    const Model& model;
    Scene& scene;
    std::vector<bool> onPath;
    uint64_t visits = 0;

    void addMesh(int meshIndex, const glm::dmat4& world);
    void addPrimitive(const tinygltf::Mesh& mesh, size_t p, const glm::dmat4& world, bool flip,
                      std::map<int, uint32_t>& positionBase);
    uint32_t appendPositions(int accessor, const glm::dmat4& world);
    void visit(int node, const glm::dmat4& parent, int depth);
};

uint32_t Walker::appendPositions(int accessor, const glm::dmat4& world) {
    const std::vector<glm::vec3> local = readPositions(model, accessor);
    TriangleMesh& mesh = scene.mesh;
    if (mesh.positions.size() + local.size() > kMaxSceneTriangles * 3) fail("scene is too large");
    const uint32_t base = uint32_t(mesh.positions.size());
    for (const glm::vec3& p : local) {
        const glm::dvec4 w = world * glm::dvec4(glm::dvec3(p), 1.0);
        const glm::vec3 out(w);
        if (!std::isfinite(out.x) || !std::isfinite(out.y) || !std::isfinite(out.z))
            fail("transformed POSITION accessor " + std::to_string(accessor) + " is not finite");
        mesh.positions.push_back(out);
    }
    return base;
}

void Walker::addPrimitive(const tinygltf::Mesh& mesh, size_t p, const glm::dmat4& world, bool flip,
                          std::map<int, uint32_t>& positionBase) {
    const tinygltf::Primitive& prim = mesh.primitives[p];
    const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN) {
        const std::string note =
            "mesh '" + mesh.name + "' primitive " + std::to_string(p) + ": mode " + modeName(mode) + " ignored";
        if (std::find(scene.notes.begin(), scene.notes.end(), note) == scene.notes.end()) scene.notes.push_back(note);
        return;
    }
    const auto position = prim.attributes.find("POSITION");
    if (position == prim.attributes.end())
        fail("mesh '" + mesh.name + "' primitive " + std::to_string(p) + " has no POSITION attribute");
    const int accessor = position->second;
    auto base = positionBase.find(accessor);
    if (base == positionBase.end()) base = positionBase.emplace(accessor, appendPositions(accessor, world)).first;
    const uint64_t vertexCount = model.accessors[size_t(accessor)].count;
    const std::vector<uint32_t> tris = toTriangleList(readIndices(model, prim.indices, vertexCount), mode);
    TriangleMesh& out = scene.mesh;
    if (out.indices.size() / 3 + tris.size() / 3 > kMaxSceneTriangles) fail("scene has too many triangles");
    for (size_t t = 0; t < tris.size(); t += 3) {
        const uint32_t a = tris[t], b = flip ? tris[t + 2] : tris[t + 1], c = flip ? tris[t + 1] : tris[t + 2];
        out.indices.insert(out.indices.end(), {base->second + a, base->second + b, base->second + c});
    }
    out.triangleColors.resize(out.triangleCount(), materialColor(model, prim.material));
}

void Walker::addMesh(int meshIndex, const glm::dmat4& world) {
    if (size_t(meshIndex) >= model.meshes.size()) fail("node references missing mesh " + std::to_string(meshIndex));
    const tinygltf::Mesh& mesh = model.meshes[size_t(meshIndex)];
    const bool flip = glm::determinant(glm::dmat3(world)) < 0.0;
    std::map<int, uint32_t> positionBase;
    for (size_t p = 0; p < mesh.primitives.size(); ++p) addPrimitive(mesh, p, world, flip, positionBase);
}

glm::dmat4 trsMatrix(const tinygltf::Node& node, int index) {
    auto malformed = [index](const char* what) { fail("node " + std::to_string(index) + " has a malformed " + what); };
    if (!node.translation.empty() && node.translation.size() != 3) malformed("translation");
    if (!node.rotation.empty() && node.rotation.size() != 4) malformed("rotation");
    if (!node.scale.empty() && node.scale.size() != 3) malformed("scale");
    glm::dmat4 t(1.0), r(1.0), s(1.0);
    if (!node.translation.empty()) t[3] = glm::dvec4(node.translation[0], node.translation[1], node.translation[2], 1.0);
    if (!node.rotation.empty()) {
        const glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
        const double len = glm::length(q);
        if (!(len > 0.0)) malformed("rotation (zero quaternion)");
        r = glm::mat4_cast(q / len);
    }
    if (!node.scale.empty()) s = glm::scale(glm::dmat4(1.0), glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
    return t * r * s;
}

glm::dmat4 localMatrix(const tinygltf::Node& node, int index) {
    if (!node.matrix.empty() && node.matrix.size() != 16) fail("node " + std::to_string(index) + " has a malformed matrix");
    const glm::dmat4 m = node.matrix.size() == 16 ? glm::make_mat4(node.matrix.data()) : trsMatrix(node, index);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) fail("node " + std::to_string(index) + " has a non-finite transform");
    return m;
}

void Walker::visit(int node, const glm::dmat4& parent, int depth) {
    if (node < 0 || size_t(node) >= model.nodes.size()) fail("reference to missing node " + std::to_string(node));
    if (onPath[size_t(node)]) fail("node " + std::to_string(node) + " is its own ancestor (cycle)");
    if (depth > kMaxNodeDepth) fail("node hierarchy is deeper than " + std::to_string(kMaxNodeDepth));
    if (++visits > kMaxNodeVisits) fail("node hierarchy has too many node instances");
    const tinygltf::Node& n = model.nodes[size_t(node)];
    const glm::dmat4 world = parent * localMatrix(n, node);
    if (n.mesh >= 0) addMesh(n.mesh, world);
    onPath[size_t(node)] = true;
    for (int child : n.children) visit(child, world, depth + 1);
    onPath[size_t(node)] = false;
}

std::vector<int> rootNodes(const Model& model) {
    if (!model.scenes.empty()) {
        if (model.defaultScene >= 0 && size_t(model.defaultScene) >= model.scenes.size())
            throw LoadError("default scene " + std::to_string(model.defaultScene) + " does not exist (" +
                            std::to_string(model.scenes.size()) + " scenes)");
        const int chosen = model.defaultScene >= 0 ? model.defaultScene : 0;
        return model.scenes[size_t(chosen)].nodes;
    }
    std::vector<bool> isChild(model.nodes.size(), false);
    for (const tinygltf::Node& n : model.nodes)
        for (int c : n.children)
            if (c >= 0 && size_t(c) < isChild.size()) isChild[size_t(c)] = true;
    std::vector<int> roots;
    for (size_t i = 0; i < model.nodes.size(); ++i)
        if (!isChild[i]) roots.push_back(int(i));
    return roots;
}

void buildScene(const Model& model, Scene& scene) {
    Walker walker{model, scene, std::vector<bool>(model.nodes.size(), false)};
    for (int root : rootNodes(model)) walker.visit(root, glm::dmat4(1.0), 0);
    if (scene.mesh.triangleCount() == 0) fail("scene has no triangles");
}

glm::vec3 safeCenter(const Bounds& b) { return b.empty() ? glm::vec3(0.0f) : b.center(); }

float safeRadius(const Bounds& b) {
    const float r = b.empty() ? 0.0f : b.radius();
    return std::isfinite(r) && r > 1e-6f ? r : 1.0f;
}

}  // namespace

bool loadGltf(const std::string& path, Scene& scene, std::string& error) {
    return guardedLoad(path, scene, error, [&](Scene& loaded) {
        Model model;
        parseFile(path, model, loaded.notes);
        buildScene(model, loaded);
    });
}

// Three-quarter view from above, pulled back just far enough that all eight corners of the
// bounds fit the frustum (a bounding sphere wastes most of the image on flat scenes).
Camera frameBounds(const Bounds& bounds, float aspect) {
    const glm::vec3 center = safeCenter(bounds);
    const float radius = safeRadius(bounds);
    const glm::vec3 half = bounds.empty() ? glm::vec3(radius) : glm::max(0.5f * (bounds.max - bounds.min), glm::vec3(1e-3f * radius));
    if (!(aspect > 0.0f) || !std::isfinite(aspect)) aspect = 1.0f;
    Camera cam;
    cam.fovYDegrees = 45.0f;
    const float tanY = std::tan(glm::radians(cam.fovYDegrees) * 0.5f), tanX = tanY * aspect;
    const glm::vec3 toEye = glm::normalize(glm::vec3(0.55f, 0.6f, 1.0f));
    const glm::vec3 right = glm::normalize(glm::cross(-toEye, glm::vec3(0.0f, 1.0f, 0.0f)));
    const glm::vec3 up = glm::cross(right, -toEye);
    float distance = 0.0f, nearest = std::numeric_limits<float>::max();
    for (int c = 0; c < 8; ++c) {
        const glm::vec3 o((c & 1) ? half.x : -half.x, (c & 2) ? half.y : -half.y, (c & 4) ? half.z : -half.z);
        const float z = glm::dot(o, toEye);
        distance = std::max({distance, z + std::abs(glm::dot(o, right)) / tanX, z + std::abs(glm::dot(o, up)) / tanY});
    }
    distance *= 1.04f;
    for (int c = 0; c < 8; ++c) {
        const glm::vec3 o((c & 1) ? half.x : -half.x, (c & 2) ? half.y : -half.y, (c & 4) ? half.z : -half.z);
        nearest = std::min(nearest, distance - glm::dot(o, toEye));
    }
    cam.target = center;
    cam.eye = center + distance * toEye;
    cam.up = glm::vec3(0.0f, 1.0f, 0.0f);
    cam.nearDist = std::max(1e-3f * distance, 0.5f * nearest);
    return cam;
}

// A point light above and to the side, low enough for shadows of a useful length.
Light defaultLight(const Bounds& bounds) {
    return Light::point(safeCenter(bounds) + safeRadius(bounds) * glm::vec3(-0.7f, 0.75f, 0.35f));
}

}  // namespace svgen
