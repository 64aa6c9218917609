// EXT_meshopt_compression / KHR_meshopt_compression decoding.
//
// Design: tinygltf 2.7 cannot load a file whose fallback buffer has no uri, so the JSON is
// prepared first (prepareMeshoptFallbacks: a one-byte data URI stands in for the fallback's
// data, which the extension says is never read). After tinygltf has parsed the container, every
// buffer view with either extension is decoded: its members are validated (mode, filter, stride
// rules of the extension, source range inside its buffer), the decoded size count * byteStride
// is added to a running total held to the scene budget before anything is allocated, the
// stream's header byte is checked against the codec versions meshoptimizer 0.18 decodes (so a
// newer stream gets a named error rather than "corrupt"), and the decoder writes into a buffer
// of its own that the view is pointed at. Filters run in place after the vertex decoder. The
// loader's own accessor checks then run on the decoded data as on any buffer.
#include "gltf_meshopt.h"

#include "gltf_ext_value.h"
#include "load_guard.h"

#include <meshoptimizer.h>

namespace svgen::gltf {

namespace {

[[noreturn]] void fail(const std::string& message) { throw LoadError(message); }

constexpr const char* kExt = "EXT_meshopt_compression";
constexpr const char* kKhr = "KHR_meshopt_compression";
constexpr uint64_t kMaxCount = uint64_t(1) << 28;
constexpr uint64_t kMaxStride = 256;

const char* extName(bool khr) { return khr ? kKhr : kExt; }

bool isFallback(const nlohmann::json& buffer) {
    if (!buffer.is_object() || buffer.contains("uri")) return false;
    const auto ext = buffer.find("extensions");
    if (ext == buffer.end() || !ext->is_object()) return false;
    for (const char* name : {kExt, kKhr}) {
        const auto e = ext->find(name);
        if (e != ext->end() && e->is_object()) {
            const auto f = e->find("fallback");
            if (f != e->end() && f->is_boolean() && f->get<bool>()) return true;
        }
    }
    return false;
}

MeshoptMode parseMode(const std::string& mode, const std::string& what) {
    if (mode == "ATTRIBUTES") return MeshoptMode::Attributes;
    if (mode == "TRIANGLES") return MeshoptMode::Triangles;
    if (mode == "INDICES") return MeshoptMode::Indices;
    fail(what + ": unknown mode \"" + mode + "\" (ATTRIBUTES, TRIANGLES or INDICES)");
}

MeshoptFilter parseFilter(const std::string& filter, bool khr, const std::string& what) {
    if (filter == "NONE") return MeshoptFilter::None;
    if (filter == "OCTAHEDRAL") return MeshoptFilter::Octahedral;
    if (filter == "QUATERNION") return MeshoptFilter::Quaternion;
    if (filter == "EXPONENTIAL") return MeshoptFilter::Exponential;
    if (filter == "COLOR" && khr)
        fail(what + ": filter COLOR is not decoded by meshoptimizer 0.18 (NONE, OCTAHEDRAL, QUATERNION and EXPONENTIAL are)");
    fail(what + ": unknown filter \"" + filter + "\"");
}

void checkStride(const MeshoptStream& s, const std::string& what) {
    const std::string stride = std::to_string(s.stride);
    if (s.mode == MeshoptMode::Attributes) {
        if (s.stride == 0 || s.stride % 4 != 0 || s.stride > kMaxStride)
            fail(what + ": ATTRIBUTES byteStride " + stride + " is not a multiple of 4 from 4 to 256");
    } else if (s.stride != 2 && s.stride != 4) {
        fail(what + ": index byteStride " + stride + " is not 2 or 4");
    }
    if (s.mode == MeshoptMode::Triangles && s.count % 3 != 0)
        fail(what + ": TRIANGLES count " + std::to_string(s.count) + " is not a multiple of 3");
    if (s.filter != MeshoptFilter::None && s.mode != MeshoptMode::Attributes)
        fail(what + ": filters apply to ATTRIBUTES only");
    if (s.filter == MeshoptFilter::Octahedral && s.stride != 4 && s.stride != 8)
        fail(what + ": OCTAHEDRAL filter needs byteStride 4 or 8, not " + stride);
    if (s.filter == MeshoptFilter::Quaternion && s.stride != 8)
        fail(what + ": QUATERNION filter needs byteStride 8, not " + stride);
}

// The header byte: high nibble the stream kind, low nibble its codec version.
void checkHeader(const unsigned char* data, size_t size, const MeshoptStream& s, const std::string& what) {
    if (size == 0) fail(what + ": compressed stream is empty");
    const unsigned kind = data[0] & 0xF0u, version = data[0] & 0x0Fu;
    const unsigned expected = s.mode == MeshoptMode::Attributes ? 0xA0u : s.mode == MeshoptMode::Triangles ? 0xE0u : 0xD0u;
    if (kind != expected) fail(what + ": stream header does not match mode (corrupt stream)");
    const unsigned newest = s.mode == MeshoptMode::Triangles ? 1u : s.mode == MeshoptMode::Indices ? 1u : 0u;
    if (version > newest)
        fail(what + ": " + (s.mode == MeshoptMode::Attributes ? "vertex" : "index") + " codec version " +
             std::to_string(version) + " is not decoded by meshoptimizer 0.18 (versions up to " + std::to_string(newest) + ")");
}

}  // namespace

bool prepareMeshoptFallbacks(nlohmann::json& document) {
    if (!document.is_object()) return false;
    const auto buffers = document.find("buffers");
    if (buffers == document.end() || !buffers->is_array()) return false;
    bool changed = false;
    for (nlohmann::json& buffer : *buffers)
        if (isFallback(buffer)) {
            buffer["uri"] = "data:application/octet-stream;base64,AA==";
            buffer["byteLength"] = 1;
            changed = true;
        }
    return changed;
}

std::vector<unsigned char> decodeMeshoptStream(const unsigned char* data, size_t size, const MeshoptStream& s,
                                               uint64_t maxBytes, const std::string& what) {
    if (s.count > kMaxCount) fail(what + ": count " + std::to_string(s.count) + " is too large");
    checkStride(s, what);
    const uint64_t bytes = s.count * s.stride;
    if (bytes > maxBytes)
        fail(what + ": decodes to " + std::to_string(bytes >> 20) + " MiB, over the budget of " +
             std::to_string(maxBytes >> 20) + " MiB (--max-scene-mb raises it)");
    checkHeader(data, size, s, what);
    std::vector<unsigned char> out(size_t(bytes), 0);
    int rc = 0;
    if (s.mode == MeshoptMode::Attributes) rc = meshopt_decodeVertexBuffer(out.data(), size_t(s.count), size_t(s.stride), data, size);
    else if (s.mode == MeshoptMode::Triangles) rc = meshopt_decodeIndexBuffer(out.data(), size_t(s.count), size_t(s.stride), data, size);
    else rc = meshopt_decodeIndexSequence(out.data(), size_t(s.count), size_t(s.stride), data, size);
    if (rc != 0) fail(what + ": compressed stream is truncated or corrupt (meshoptimizer error " + std::to_string(rc) + ")");
    if (s.filter == MeshoptFilter::Octahedral) meshopt_decodeFilterOct(out.data(), size_t(s.count), size_t(s.stride));
    if (s.filter == MeshoptFilter::Quaternion) meshopt_decodeFilterQuat(out.data(), size_t(s.count), size_t(s.stride));
    if (s.filter == MeshoptFilter::Exponential) meshopt_decodeFilterExp(out.data(), size_t(s.count), size_t(s.stride));
    return out;
}

// Buffers a meshopt extension marks as fallback: they hold no data svgen may read.
std::vector<bool> fallbackBuffers(const tinygltf::Model& model) {
    std::vector<bool> out(model.buffers.size(), false);
    for (size_t b = 0; b < model.buffers.size(); ++b)
        for (const char* name : {kExt, kKhr}) {
            const std::string what = "buffer " + std::to_string(b) + " " + name;
            const tinygltf::Value* e = extensionObject(model.buffers[b].extensions, name, "buffer " + std::to_string(b));
            if (e && boolMember(*e, "fallback", what)) out[b] = true;
        }
    return out;
}

void decodeMeshoptViews(tinygltf::Model& model, const SceneBudget& budget) {
    uint64_t decoded = 0;
    const size_t views = model.bufferViews.size();
    // The extension's fallback rule: only compressed views may point at a fallback buffer, and
    // no compressed stream may live in one.
    const std::vector<bool> fallback = fallbackBuffers(model);
    const auto isFallback = [&](int64_t b) { return b >= 0 && size_t(b) < fallback.size() && fallback[size_t(b)]; };
    for (size_t i = 0; i < views; ++i) {
        const tinygltf::BufferView& v = model.bufferViews[i];
        const bool compressed = v.extensions.count(kExt) || v.extensions.count(kKhr);
        if (!compressed && isFallback(v.buffer))
            fail("buffer view " + std::to_string(i) + " is not compressed but uses buffer " + std::to_string(v.buffer) +
                 ", a meshopt fallback buffer, which holds no data");
    }
    for (size_t i = 0; i < views; ++i) {
        const std::string what = "buffer view " + std::to_string(i);
        const tinygltf::Value* ext = extensionObject(model.bufferViews[i].extensions, kExt, what);
        const tinygltf::Value* khr = extensionObject(model.bufferViews[i].extensions, kKhr, what);
        if (ext && khr) fail(what + ": uses both " + std::string(kExt) + " and " + kKhr);
        if (!ext && !khr) continue;
        const tinygltf::Value& e = ext ? *ext : *khr;
        const std::string where = what + " " + extName(khr != nullptr);
        MeshoptStream s;
        s.khr = khr != nullptr;
        const uint64_t buffer = uintMember(e, "buffer", true, 0, UINT32_MAX, where);
        const uint64_t offset = uintMember(e, "byteOffset", false, 0, UINT64_MAX >> 12, where);
        const uint64_t length = uintMember(e, "byteLength", true, 0, UINT64_MAX >> 12, where);
        s.stride = uintMember(e, "byteStride", true, 0, kMaxStride, where);
        s.count = uintMember(e, "count", true, 0, kMaxCount, where);
        s.mode = parseMode(stringMember(e, "mode", true, "", where), where);
        s.filter = parseFilter(stringMember(e, "filter", false, "NONE", where), s.khr, where);
        if (isFallback(int64_t(buffer))) fail(where + ": the compressed stream is in a fallback buffer (" + std::to_string(buffer) + ")");
        const unsigned char* source = bufferBytes(model, buffer, offset, length, where);
        const uint64_t remaining = budget.maxBytes > decoded ? budget.maxBytes - decoded : 0;
        std::vector<unsigned char> bytes = decodeMeshoptStream(source, size_t(length), s, remaining, where);
        decoded += bytes.size();
        // The decoded elements sit s.stride apart, whatever the view says (animation and
        // instance views often declare no stride); a view that declares another is an error.
        const size_t declared = model.bufferViews[i].byteStride;
        if (s.mode == MeshoptMode::Attributes && declared != 0 && declared != s.stride)
            fail(where + ": byteStride " + std::to_string(s.stride) + " differs from the buffer view's " + std::to_string(declared));
        const int view = appendBufferView(model, std::move(bytes), 0);
        model.bufferViews[i].buffer = model.bufferViews[size_t(view)].buffer;
        model.bufferViews[i].byteOffset = 0;
        model.bufferViews[i].byteLength = model.bufferViews[size_t(view)].byteLength;
        if (s.mode == MeshoptMode::Attributes) model.bufferViews[i].byteStride = size_t(s.stride);
        model.bufferViews.pop_back();
    }
}

}  // namespace svgen::gltf
