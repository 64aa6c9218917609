// KHR_draco_mesh_compression decoding.
//
// Design: for each primitive with the extension, the extension's buffer view is range-checked,
// the counts its accessors declare (POSITION's count, the index accessor's count) are held to
// the scene budget (all Draco primitives together), and the stream's header must say
// "triangular mesh" before the decoder runs
// on it. After decoding, the counts must equal the declared ones, every attribute the primitive
// maps must exist with the declared component count, and every point's value index and every
// face index is checked against what the decoder holds before it is read. The decoded
// attributes svgen reads are written as float (JOINTS as unsigned 16-bit) to a buffer of their
// own with fresh accessors, so the loader then reads them like any other primitive. Debian's
// Draco may still allocate from a hostile header before failing; std::bad_alloc is turned into
// a named error.
#include "gltf_draco.h"

#include "gltf_ext_value.h"
#include "load_guard.h"

#include <draco/compression/decode.h>

#include <cmath>
#include <cstring>
#include <new>

namespace svgen::gltf {

namespace {

[[noreturn]] void fail(const std::string& message) { throw LoadError(message); }

constexpr const char* kExt = "KHR_draco_mesh_compression";
constexpr uint64_t kMaxCount = uint64_t(1) << 26;

bool readsAttribute(const std::string& name) {
    return name == "POSITION" || name.rfind("JOINTS_", 0) == 0 || name.rfind("WEIGHTS_", 0) == 0;
}

std::unique_ptr<draco::Mesh> decodeMesh(const unsigned char* data, size_t size, const std::string& what) {
    draco::DecoderBuffer buffer;
    buffer.Init(reinterpret_cast<const char*>(data), size);
    const auto type = draco::Decoder::GetEncodedGeometryType(&buffer);
    if (!type.ok()) fail(what + ": not a Draco stream (" + type.status().error_msg_string() + ")");
    if (type.value() != draco::TRIANGULAR_MESH) fail(what + ": Draco stream is a point cloud, not a triangle mesh");
    draco::Decoder decoder;
    auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
    if (!decoded.ok()) fail(what + ": Draco stream is truncated or corrupt (" + decoded.status().error_msg_string() + ")");
    std::unique_ptr<draco::Mesh> mesh = std::move(decoded).value();
    if (!mesh) fail(what + ": Draco decoder returned no mesh");
    return mesh;
}

std::vector<float> readAttribute(const draco::Mesh& mesh, uint32_t id, int components, const std::string& what) {
    const draco::PointAttribute* attr = mesh.GetAttributeByUniqueId(id);
    if (!attr) fail(what + ": Draco stream has no attribute with id " + std::to_string(id));
    if (attr->num_components() != components)
        fail(what + ": Draco attribute " + std::to_string(id) + " has " + std::to_string(attr->num_components()) +
             " components, the accessor " + std::to_string(components));
    // Only numeric storage is read: the header's converter would load a DT_BOOL byte of any value
    // as bool (undefined behaviour, found by fuzz_draco).
    const draco::DataType type = attr->data_type();
    if (type == draco::DT_INVALID || type == draco::DT_BOOL || type >= draco::DT_TYPES_COUNT)
        fail(what + ": Draco attribute " + std::to_string(id) + " is not stored as numbers (data type " +
             std::to_string(int(type)) + ")");
    const uint64_t points = mesh.num_points();
    if (!attr->is_mapping_identity() && attr->indices_map_size() < points)
        fail(what + ": Draco attribute " + std::to_string(id) + " maps fewer points than the mesh has");
    std::vector<float> out(size_t(points) * size_t(components));
    for (uint64_t p = 0; p < points; ++p) {
        const draco::AttributeValueIndex value = attr->mapped_index(draco::PointIndex(uint32_t(p)));
        if (value.value() >= attr->size()) fail(what + ": Draco attribute " + std::to_string(id) + " value index out of range");
        if (!attr->ConvertValue<float>(value, int8_t(components), out.data() + p * uint64_t(components)))
            fail(what + ": Draco attribute " + std::to_string(id) + " cannot be read as numbers");
    }
    for (float v : out)
        if (!std::isfinite(v)) fail(what + ": Draco attribute " + std::to_string(id) + " has non-finite values");
    return out;
}

int componentsOf(const tinygltf::Accessor& a) { return tinygltf::GetNumComponentsInType(uint32_t(a.type)); }

const tinygltf::Accessor& accessorAt(const tinygltf::Model& model, int index, const std::string& what) {
    if (index < 0 || size_t(index) >= model.accessors.size()) fail(what + ": missing accessor " + std::to_string(index));
    return model.accessors[size_t(index)];
}

template <class T>
std::vector<unsigned char> bytesOf(const std::vector<T>& v) {
    std::vector<unsigned char> out(v.size() * sizeof(T));
    if (!out.empty()) std::memcpy(out.data(), v.data(), out.size());
    return out;
}

// A new accessor over a new buffer view holding the values, copied from the declared one.
int appendAccessor(tinygltf::Model& model, const tinygltf::Accessor& declared, std::vector<unsigned char> bytes, int componentType) {
    tinygltf::Accessor a;
    a.type = declared.type;
    a.count = declared.count;
    a.componentType = componentType;
    a.normalized = false;
    a.bufferView = appendBufferView(model, std::move(bytes), 0);
    model.accessors.push_back(a);
    return int(model.accessors.size()) - 1;
}

// Points and triangles the Draco primitives declared so far: the budget holds them together.
struct DracoTotals {
    uint64_t points = 0;
    uint64_t triangles = 0;
};

void decodePrimitive(tinygltf::Model& model, tinygltf::Primitive& prim, const tinygltf::Value& ext, const SceneBudget& budget,
                     DracoTotals& totals, const std::string& what) {
    if (prim.mode >= 0 && prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != TINYGLTF_MODE_TRIANGLE_STRIP)
        fail(what + ": " + kExt + " needs mode TRIANGLES or TRIANGLE_STRIP");
    if (prim.indices < 0 && ext.Has(kDracoIndicesKey))
        prim.indices = int(uintMember(ext, kDracoIndicesKey, true, 0, INT32_MAX, what));
    if (prim.indices < 0) fail(what + ": " + kExt + " primitive has no indices accessor");
    const uint64_t view = uintMember(ext, "bufferView", true, 0, UINT32_MAX, what);
    if (view >= model.bufferViews.size()) fail(what + " references missing buffer view " + std::to_string(view));
    const tinygltf::BufferView& bv = model.bufferViews[size_t(view)];
    if (bv.buffer < 0) fail(what + " buffer view " + std::to_string(view) + " references missing buffer " + std::to_string(bv.buffer));
    const unsigned char* data =
        bufferBytes(model, uint64_t(bv.buffer), bv.byteOffset, bv.byteLength, what + " buffer view " + std::to_string(view));
    if (!ext.Has("attributes") || !ext.Get("attributes").IsObject()) fail(what + ": " + kExt + " has no \"attributes\" object");
    const tinygltf::Value& attributes = ext.Get("attributes");

    DracoDeclared declared;
    declared.indices = accessorAt(model, prim.indices, what).count;
    const auto position = prim.attributes.find("POSITION");
    if (position == prim.attributes.end()) fail(what + " has no POSITION attribute");
    declared.points = accessorAt(model, position->second, what).count;
    for (const std::string& name : attributes.Keys()) {
        if (!readsAttribute(name)) continue;
        const auto it = prim.attributes.find(name);
        if (it == prim.attributes.end()) fail(what + ": " + kExt + " maps " + name + ", which the primitive does not have");
        const tinygltf::Accessor& a = accessorAt(model, it->second, what);
        if (a.count != declared.points) fail(what + ": " + name + " accessor count differs from POSITION's");
        declared.attributes[name] = {uint32_t(uintMember(attributes, name, true, 0, UINT32_MAX, what)), componentsOf(a)};
    }
    if (!declared.attributes.count("POSITION")) fail(what + ": " + kExt + " does not map POSITION");
    if (declared.points > kMaxCount || declared.indices > 3 * kMaxCount)
        fail(what + ": declares " + std::to_string(declared.points) + " points and " + std::to_string(declared.indices) +
             " indices, more than svgen decodes");
    totals.points += declared.points;
    totals.triangles += declared.indices / 3;
    enforceBudget(budget, totals.points, totals.triangles, what + ": Draco primitives declare", " up to this one");

    const DracoMesh mesh = decodeDracoStream(data, size_t(bv.byteLength), declared, what);
    for (const auto& [name, values] : mesh.attributes) {
        const tinygltf::Accessor declaredAccessor = model.accessors[size_t(prim.attributes[name])];
        if (name.rfind("JOINTS_", 0) == 0) {
            std::vector<uint16_t> joints(values.size());
            for (size_t i = 0; i < values.size(); ++i) {
                if (!(values[i] >= 0.0f && values[i] <= 65535.0f)) fail(what + ": Draco " + name + " value out of range");
                joints[i] = uint16_t(values[i]);
            }
            prim.attributes[name] = appendAccessor(model, declaredAccessor, bytesOf(joints), TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
        } else {
            prim.attributes[name] = appendAccessor(model, declaredAccessor, bytesOf(values), TINYGLTF_COMPONENT_TYPE_FLOAT);
        }
    }
    const tinygltf::Accessor declaredIndices = model.accessors[size_t(prim.indices)];
    prim.indices = appendAccessor(model, declaredIndices, bytesOf(mesh.indices), TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
    prim.mode = TINYGLTF_MODE_TRIANGLES;  // Draco decodes faces, whatever the strip order was
}

}  // namespace

DracoMesh decodeDracoStream(const unsigned char* data, size_t size, const DracoDeclared& declared, const std::string& what) {
    try {
        const std::unique_ptr<draco::Mesh> mesh = decodeMesh(data, size, what);
        if (mesh->num_points() != declared.points)
            fail(what + ": Draco stream decodes to " + std::to_string(mesh->num_points()) + " points, the accessors declare " +
                 std::to_string(declared.points));
        if (uint64_t(mesh->num_faces()) * 3 != declared.indices)
            fail(what + ": Draco stream decodes to " + std::to_string(uint64_t(mesh->num_faces()) * 3) +
                 " indices, the accessor declares " + std::to_string(declared.indices));
        DracoMesh out;
        out.points = mesh->num_points();
        for (const auto& [name, idAndComponents] : declared.attributes)
            out.attributes[name] = readAttribute(*mesh, idAndComponents.first, idAndComponents.second, what + " " + name);
        out.indices.reserve(size_t(declared.indices));
        for (uint32_t f = 0; f < mesh->num_faces(); ++f)
            for (const draco::PointIndex& p : mesh->face(draco::FaceIndex(f))) {
                if (p.value() >= out.points) fail(what + ": Draco face index out of range");
                out.indices.push_back(p.value());
            }
        return out;
    } catch (const std::bad_alloc&) {
        fail(what + ": Draco stream declares more data than can be decoded (out of memory)");
    }
}

bool prepareDracoPrimitives(nlohmann::json& document) {
    bool changed = false;
    if (!document.is_object() || !document.contains("meshes") || !document["meshes"].is_array()) return false;
    for (nlohmann::json& mesh : document["meshes"]) {
        if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array()) continue;
        for (nlohmann::json& prim : mesh["primitives"]) {
            if (!prim.is_object() || !prim.contains("indices") || !prim.contains("extensions")) continue;
            nlohmann::json& extensions = prim["extensions"];
            if (!extensions.is_object() || !extensions.contains(kExt) || !extensions[kExt].is_object()) continue;
            extensions[kExt][kDracoIndicesKey] = prim["indices"];
            prim.erase("indices");
            changed = true;
        }
    }
    return changed;
}

void decodeDracoPrimitives(tinygltf::Model& model, const SceneBudget& budget) {
    DracoTotals totals;
    for (size_t m = 0; m < model.meshes.size(); ++m)
        for (size_t p = 0; p < model.meshes[m].primitives.size(); ++p) {
            const std::string what = "mesh " + std::to_string(m) + " primitive " + std::to_string(p);
            tinygltf::Primitive& prim = model.meshes[m].primitives[p];
            const tinygltf::Value* ext = extensionObject(prim.extensions, kExt, what);
            if (ext) decodePrimitive(model, prim, *ext, budget, totals, what);
        }
}

}  // namespace svgen::gltf
