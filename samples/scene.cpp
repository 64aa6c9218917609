// glTF 2.0 loading, camera framing and the default light.
//
// Design: loading runs in four steps, and nothing scene-sized is allocated before the last but
// compressed data, decoded in step 2 within the scene budget.
//   1. Preflight: a SAX scan of the JSON (the .gltf text or the GLB JSON chunk) names what
//      tinygltf would misreport or silently ignore: glTF 1.0, required extensions svgen lacks,
//      members of the wrong JSON type.
//   2. tinygltf parses the container (JSON or GLB, buffers and data URIs); images are neither
//      decoded nor read from disk. Files with meshopt fallback buffers or Draco primitives are
//      first prepared so that tinygltf 2.7 accepts them, and their compressed data is then
//      decoded next to tinygltf, budget-checked, into buffers of its own (gltf_meshopt.h,
//      gltf_draco.h). extensionsUsed gets its notes from the table (gltf_extensions.h).
//   3. Plan: walk the node hierarchy, validate every accessor and buffer view range the scene
//      uses (tinygltf 2.7 trusts them all), count vertices and triangles after instancing and
//      hold them to the SceneBudget (EXT_mesh_gpu_instancing: instances x triangles, counted
//      before any instance is read); note what the build will skip. All arithmetic is
//      overflow-safe uint64.
//   4. Build: decode and transform into the world-space soup, reserved to the planned size.
// Validation failures throw LoadError internally and come out of loadGltf as a one-line
// message; nothing is added to the scene unless loading succeeds. Node walks are bounded in
// depth, node visits and primitive instances, so cycles and exponential DAGs cannot hang.
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>
#undef TINYGLTF_IMPLEMENTATION  // later includes of tiny_gltf.h (gltf_read.h) take the declarations only

#include "scene.h"

#include "gltf_animation.h"
#include "gltf_draco.h"
#include "gltf_extensions.h"
#include "gltf_instancing.h"
#include "gltf_lights_cameras.h"
#include "gltf_meshopt.h"
#include "load_guard.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <set>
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
constexpr uint64_t kMaxSceneVertices = 3 * kMaxSceneTriangles;
constexpr uint64_t kMaxNodeVisits = uint64_t(1) << 20;
constexpr uint64_t kMaxPrimitiveInstances = uint64_t(1) << 22;
constexpr uint64_t kMaxFileBytes = uint64_t(1) << 32;
constexpr int kMaxNodeDepth = 256;
constexpr size_t kMaxNotes = 100;  // distinct notes kept; the rest are counted
const glm::vec3 kDefaultColor(0.8f);

uint64_t saturatingAdd(uint64_t a, uint64_t b) { return a > UINT64_MAX - b ? UINT64_MAX : a + b; }
uint64_t saturatingMul(uint64_t a, uint64_t b) { return b != 0 && a > UINT64_MAX / b ? UINT64_MAX : a * b; }

bool ignoreImage(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int,
                 void*) {
    return true;
}

bool hasGlbMagic(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    char magic[4] = {};
    return in.read(magic, 4) && std::memcmp(magic, "glTF", 4) == 0;
}

// --- Preflight: what tinygltf would misreport or silently ignore -------------------------------

enum class JsonKind { Object, Array, String, Number, Boolean, Null };

const char* kindName(JsonKind kind) {
    switch (kind) {
        case JsonKind::Object: return "an object";
        case JsonKind::Array: return "an array";
        case JsonKind::String: return "a string";
        case JsonKind::Number: return "a number";
        case JsonKind::Boolean: return "a boolean";
        default: return "null";
    }
}

struct MemberRule {
    const char* pattern;  // array elements written as []
    JsonKind kind;
};

// Members svgen reads whose wrong type tinygltf skips without a word, leaving a scene that is
// silently wrong.
constexpr MemberRule kMemberRules[] = {
    {"accessors", JsonKind::Array},
    {"asset", JsonKind::Object},
    {"asset.version", JsonKind::String},
    {"buffers", JsonKind::Array},
    {"bufferViews", JsonKind::Array},
    {"extensionsRequired", JsonKind::Array},
    {"extensionsRequired[]", JsonKind::String},
    {"materials", JsonKind::Array},
    {"materials[]", JsonKind::Object},
    {"materials[].pbrMetallicRoughness", JsonKind::Object},
    {"materials[].pbrMetallicRoughness.baseColorFactor", JsonKind::Array},
    {"meshes", JsonKind::Array},
    {"meshes[]", JsonKind::Object},
    {"meshes[].primitives", JsonKind::Array},
    {"meshes[].primitives[]", JsonKind::Object},
    {"meshes[].primitives[].attributes", JsonKind::Object},
    {"meshes[].primitives[].indices", JsonKind::Number},
    {"meshes[].primitives[].material", JsonKind::Number},
    {"meshes[].primitives[].mode", JsonKind::Number},
    {"nodes", JsonKind::Array},
    {"nodes[]", JsonKind::Object},
    {"nodes[].children", JsonKind::Array},
    {"nodes[].matrix", JsonKind::Array},
    {"nodes[].mesh", JsonKind::Number},
    {"nodes[].rotation", JsonKind::Array},
    {"nodes[].scale", JsonKind::Array},
    {"nodes[].translation", JsonKind::Array},
    {"scene", JsonKind::Number},
    {"scenes", JsonKind::Array},
    {"scenes[]", JsonKind::Object},
    {"scenes[].nodes", JsonKind::Array},
};
constexpr size_t kMaxRuleDepth = 5;  // JSON containers above the deepest rule's value
// Nesting a document may have (real files stay under 10): tinygltf copies "extras" and
// "extensions" recursively, so a deeper document would overflow the stack (found while fuzzing).
constexpr size_t kMaxJsonDepth = 64;

// Collections that glTF 1.0 writes as objects keyed by id and glTF 2.0 as arrays.
constexpr const char* kCollections[] = {"accessors", "buffers", "bufferViews", "materials", "meshes", "nodes", "scenes"};

// A SAX pass over the document that keeps only what the verdict needs: no DOM is built.
class DocumentScan : public nlohmann::json_sax<nlohmann::json> {
public:
    bool rootIsObject = false;
    bool sawAsset = false;
    std::optional<std::string> version;  // asset.version: a string as written, a number as text
    bool versionIsNumber = false;
    std::string collectionAsObject;      // a top-level collection written glTF 1.0 style
    std::string typeProblem;             // the first member of the wrong type
    std::vector<std::string> required;   // extensionsRequired
    bool tooDeep = false;                // nested deeper than kMaxJsonDepth: the scan stopped there

    bool null() override { return scalar(JsonKind::Null); }
    bool boolean(bool) override { return scalar(JsonKind::Boolean); }
    bool number_integer(number_integer_t v) override { return number(std::to_string(v)); }
    bool number_unsigned(number_unsigned_t v) override { return number(std::to_string(v)); }
    bool number_float(number_float_t, const string_t& text) override { return number(text); }
    bool binary(binary_t&) override { return scalar(JsonKind::Null); }
    bool string(string_t& value) override {
        const std::string pattern = begin(JsonKind::String);
        if (pattern == "asset.version") version = value;
        if (pattern == "extensionsRequired[]") required.push_back(value);
        return true;
    }
    bool start_object(std::size_t) override { return open(JsonKind::Object); }
    bool start_array(std::size_t) override { return open(JsonKind::Array); }
    bool end_object() override { return close(); }
    bool end_array() override { return close(); }
    bool key(string_t& name) override {
        stack_.back().key = name;
        return true;
    }
    bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override { return false; }

private:
    struct Frame {
        bool array = false;
        std::string key;
        uint64_t index = 0;  // elements begun so far: the current one is index - 1
    };
    std::vector<Frame> stack_;

    bool scalar(JsonKind kind) {
        begin(kind);
        return true;
    }
    bool number(const std::string& text) {
        if (begin(JsonKind::Number) == "asset.version") {
            version = text;
            versionIsNumber = true;
        }
        return true;
    }
    bool open(JsonKind kind) {
        const std::string pattern = begin(kind);
        if (pattern == "asset") sawAsset = kind == JsonKind::Object;
        if (stack_.size() >= kMaxJsonDepth) {
            tooDeep = true;
            return false;
        }
        stack_.push_back({kind == JsonKind::Array, {}, 0});
        return true;
    }
    bool close() {
        stack_.pop_back();
        return true;
    }

    // Records a value starting at the current position; returns its path pattern ("" when no
    // rule can apply: too deep, or a scalar element of an array other than extensionsRequired).
    std::string begin(JsonKind kind) {
        if (stack_.empty()) {
            rootIsObject = kind == JsonKind::Object;
            return "";
        }
        Frame& parent = stack_.back();
        if (parent.array) ++parent.index;
        const bool container = kind == JsonKind::Object || kind == JsonKind::Array;
        if (!rootIsObject || stack_.size() > kMaxRuleDepth || (parent.array && !container && stack_.size() > 2)) return "";
        const std::string where = pattern();
        check(where, kind);
        return where;
    }
    std::string pattern() const { return describe(false); }
    std::string path() const { return describe(true); }
    std::string describe(bool indices) const {
        std::string out;
        for (size_t i = 0; i < stack_.size(); ++i) {
            const Frame& f = stack_[i];
            if (f.array) out += indices ? "[" + std::to_string(f.index - 1) + "]" : "[]";
            else out += (i == 0 ? "" : ".") + f.key;
        }
        return out;
    }
    void check(const std::string& where, JsonKind kind) {
        if (stack_.size() == 1 && kind == JsonKind::Object && collectionAsObject.empty())
            for (const char* c : kCollections)
                if (where == c) collectionAsObject = c;
        if (!typeProblem.empty()) return;
        for (const MemberRule& rule : kMemberRules)
            if (where == rule.pattern && kind != rule.kind)
                typeProblem = path() + " is " + kindName(kind) + "; glTF 2.0 requires " + kindName(rule.kind);
    }
};

// The JSON of a .gltf, or a GLB's JSON chunk; "" when the container is too broken to find it
// (tinygltf then says why). GLB versions other than 2 are rejected here.
std::string documentText(const std::string& path, bool binary) {
    std::error_code ec;
    const uintmax_t size = std::filesystem::file_size(path, ec);
    if (ec) return "";
    if (size > kMaxFileBytes) fail("cannot read '" + path + "': file is larger than 4 GiB");
    std::ifstream in(path, std::ios::binary);
    uint64_t offset = 0, length = size;
    if (binary) {
        unsigned char header[20] = {};
        in.read(reinterpret_cast<char*>(header), sizeof header);
        const auto le32 = [&](int at) {
            return uint32_t(header[at]) | uint32_t(header[at + 1]) << 8 | uint32_t(header[at + 2]) << 16 |
                   uint32_t(header[at + 3]) << 24;
        };
        if (in.gcount() >= 8 && le32(4) == 1)
            fail("cannot read '" + path + "': glTF 1.0 is not supported (GLB version 1); only glTF 2.0 is read");
        if (in.gcount() >= 8 && le32(4) != 2)
            fail("cannot read '" + path + "': GLB version " + std::to_string(le32(4)) +
                 " is not supported; only glTF 2.0 is read");
        if (in.gcount() < 20 || le32(16) != 0x4E4F534Au || le32(12) > size - 20) return "";
        offset = 20;
        length = le32(12);
    }
    std::string text(size_t(length), '\0');
    in.seekg(std::streamoff(offset));
    if (length && !in.read(&text[0], std::streamsize(length))) return "";
    return text;
}

void judgeVersion(const DocumentScan& scan, const std::string& where) {
    const std::string only = "; only glTF 2.0 is read";
    if (!scan.version) {
        if (!scan.collectionAsObject.empty())
            fail(where + "glTF 1.0 is not supported (\"" + scan.collectionAsObject + "\" is an object keyed by id, as in glTF 1.0)" +
                 only);
        fail(where + (scan.sawAsset ? "asset has no \"version\"" : "there is no \"asset\" object") +
             " (glTF 2.0 requires \"asset\": {\"version\": \"2.0\"})");
    }
    const std::string& v = *scan.version;
    const std::string major = v.substr(0, v.find('.'));
    const std::string written = scan.versionIsNumber ? "the number " + v : "\"" + v + "\"";
    if (major == "1") fail(where + "glTF 1.0 is not supported (asset.version is " + written + ")" + only);
    if (scan.versionIsNumber) fail(where + "asset.version is " + written + "; glTF 2.0 requires the string \"2.0\"");
    if (major != "2") fail(where + "glTF version " + written + " is not supported" + only);
}

void judgeExtensions(const DocumentScan& scan, const std::string& where) {
    constexpr size_t kNamesListed = 5;
    const std::vector<std::string> missing = gltf::unsupportedRequired(scan.required);
    if (missing.empty()) return;
    std::string names;
    for (size_t i = 0; i < missing.size() && i < kNamesListed; ++i) names += (i ? ", " : "") + missing[i];
    if (missing.size() > kNamesListed) names += " and " + std::to_string(missing.size() - kNamesListed) + " more";
    fail(where + "requires extension" + (missing.size() > 1 ? "s " : " ") + names + ", not supported");
}

void preflight(const std::string& path, bool binary) {
    DocumentScan scan;
    const std::string where = "cannot read '" + path + "': ";
    {
        const std::string text = documentText(path, binary);
        const bool parsed = !text.empty() && nlohmann::json::sax_parse(text, &scan);
        if (scan.tooDeep)
            fail(where + "JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels (arrays and objects)");
        if (!parsed || !scan.rootIsObject) return;
    }
    judgeVersion(scan, where);
    judgeExtensions(scan, where);
    if (!scan.typeProblem.empty()) fail(where + scan.typeProblem);
}

uint32_t le32(const std::string& bytes, size_t at) {
    uint32_t v = 0;
    std::memcpy(&v, bytes.data() + at, 4);
    return v;
}
void appendLe32(std::string& out, uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); }

// The file as tinygltf 2.7 can load it when it has meshopt fallback buffers with no uri
// (gltf_meshopt.h) or Draco primitives (gltf_draco.h): false, and nothing read beyond the JSON,
// when it has neither. A GLB is reassembled around the rewritten JSON chunk, its other chunks as
// they were.
bool prepareDocument(const std::string& path, bool binary, std::string& out) {
    const std::string text = documentText(path, binary);
    // Only files that name either extension are parsed into a DOM (the preflight scan builds none).
    if (text.empty() || (text.find("meshopt_compression") == std::string::npos &&
                         text.find("KHR_draco_mesh_compression") == std::string::npos))
        return false;
    nlohmann::json document = nlohmann::json::parse(text, nullptr, false);
    if (document.is_discarded()) return false;
    const bool fallbacks = gltf::prepareMeshoptFallbacks(document);
    if (!gltf::prepareDracoPrimitives(document) && !fallbacks) return false;
    std::string json = document.dump();
    if (!binary) {
        out = std::move(json);
        return true;
    }
    std::ifstream in(path, std::ios::binary);
    const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const size_t rest = 20 + size_t(le32(file, 12));  // documentText checked the JSON chunk's length
    while (json.size() % 4) json += ' ';
    out = "glTF";
    appendLe32(out, 2);
    appendLe32(out, uint32_t(12 + 8 + json.size() + (file.size() - rest)));
    appendLe32(out, uint32_t(json.size()));
    appendLe32(out, 0x4E4F534Au);
    out += json;
    out.append(file, rest, std::string::npos);
    return true;
}

void parseFile(const std::string& path, Model& model, std::vector<std::string>& notes) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) fail("cannot read '" + path + "': it is a folder, not a file");
    if (!std::filesystem::is_regular_file(path, ec)) fail("cannot read '" + path + "': no such file");
    const bool binary = lowerExtension(path) == ".glb" || hasGlbMagic(path);
    preflight(path, binary);
    tinygltf::TinyGLTF parser;
    parser.SetImageLoader(&ignoreImage, nullptr);
    std::string err, warn;
    std::string prepared;  // the file made loadable (meshopt fallbacks, Draco indices), when it needs it
    const bool rewritten = prepareDocument(path, binary, prepared);
    const std::string baseDir = std::filesystem::path(path).parent_path().string();
    const auto* bytes = reinterpret_cast<const unsigned char*>(prepared.data());
    const bool ok = rewritten ? (binary ? parser.LoadBinaryFromMemory(&model, &err, &warn, bytes, unsigned(prepared.size()), baseDir)
                                        : parser.LoadASCIIFromString(&model, &err, &warn, prepared.data(),
                                                                     unsigned(prepared.size()), baseDir))
                              : binary ? parser.LoadBinaryFromFile(&model, &err, &warn, path)
                                       : parser.LoadASCIIFromFile(&model, &err, &warn, path);
    if (!ok) {
        const std::string why = oneLine(err.empty() ? warn : err);
        fail("cannot read '" + path + "': " + (why.empty() ? "unknown tinygltf error" : why));
    }
    if (!oneLine(warn).empty()) notes.push_back("tinygltf: " + oneLine(warn));
    for (const std::string& note : gltf::usedExtensionNotes(model.extensionsUsed)) notes.push_back(note);
}

// Decoded next to tinygltf, once its container is parsed: compressed buffer views, then Draco
// primitives (whose streams may sit in decoded views).
void decodeCompressed(Model& model, const SceneBudget& budget) {
    gltf::decodeMeshoptViews(model, budget);
    gltf::decodeDracoPrimitives(model, budget);
}

// --- Validated accessor layouts: every range checked, nothing allocated ------------------------

struct ByteRange {
    const unsigned char* data = nullptr;
    uint64_t size = 0;
};

struct SparseLayout {
    uint64_t count = 0;
    int indexType = 0;
    uint64_t indexSize = 0;
    ByteRange indices, values;
};

// Where an accessor's elements live, once every offset, stride and count has been checked.
struct AccessorLayout {
    uint64_t count = 0;
    uint64_t elem = 0;
    uint64_t stride = 0;
    ByteRange dense;  // data is null without a bufferView: the elements start as zeros
    std::optional<SparseLayout> sparse;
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

void layDense(const Model& model, const Accessor& accessor, int index, AccessorLayout& out) {
    const std::string name = "accessor " + std::to_string(index);
    const ByteRange range = bufferViewRange(model, accessor.bufferView, name);
    const uint64_t declared = model.bufferViews[size_t(accessor.bufferView)].byteStride;
    out.stride = declared ? declared : out.elem;
    if (out.stride < out.elem)
        fail(name + " byteStride " + std::to_string(out.stride) + " is smaller than its element size");
    if (out.count == 0) return;
    const uint64_t span = saturatingAdd(saturatingMul(out.count - 1, out.stride), out.elem);
    if (!fits(accessor.byteOffset, span, range.size))
        fail(name + " (" + plural(out.count, "element", "elements") + " of " + std::to_string(out.elem) + " bytes, stride " +
             std::to_string(out.stride) + ", offset " + std::to_string(accessor.byteOffset) + ") exceeds buffer view " +
             std::to_string(accessor.bufferView) + " (" + std::to_string(range.size) + " bytes)");
    out.dense = {range.data + accessor.byteOffset, span};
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
    if (offset < 0 || !fits(uint64_t(offset), bytes, range.size)) fail(name + " exceeds buffer view " + std::to_string(view));
    return {range.data + offset, bytes};
}

void laySparse(const Model& model, const Accessor& accessor, int index, AccessorLayout& out) {
    const std::string name = "sparse accessor " + std::to_string(index);
    const auto& sparse = accessor.sparse;
    if (sparse.count < 1 || uint64_t(sparse.count) > out.count) fail(name + " has an invalid count");
    SparseLayout s;
    s.count = uint64_t(sparse.count);
    s.indexType = sparse.indices.componentType;
    s.indexSize = unsignedSize(s.indexType);
    if (s.indexSize == 0) fail(name + " has an invalid index component type");
    s.indices = sparseSection(model, sparse.indices.bufferView, sparse.indices.byteOffset, s.count * s.indexSize, name);
    s.values = sparseSection(model, sparse.values.bufferView, sparse.values.byteOffset, s.count * out.elem, name);
    out.sparse = s;
}

AccessorLayout accessorLayout(const Model& model, int index) {
    if (index < 0 || size_t(index) >= model.accessors.size()) fail("missing accessor " + std::to_string(index));
    const Accessor& accessor = model.accessors[size_t(index)];
    AccessorLayout layout;
    layout.elem = elementSize(accessor, index);
    if (accessor.count > kMaxAccessorCount)
        fail("accessor " + std::to_string(index) + " count " + std::to_string(accessor.count) + " is too large (at most " +
             std::to_string(kMaxAccessorCount) + ")");
    layout.count = accessor.count;
    if (accessor.bufferView >= 0) layDense(model, accessor, index, layout);
    if (accessor.sparse.isSparse) laySparse(model, accessor, index, layout);
    return layout;
}

AccessorLayout positionLayout(const Model& model, int index) {
    if (index < 0 || size_t(index) >= model.accessors.size()) fail("missing POSITION accessor " + std::to_string(index));
    const Accessor& accessor = model.accessors[size_t(index)];
    if (accessor.type != TINYGLTF_TYPE_VEC3) fail("POSITION accessor " + std::to_string(index) + " is not VEC3");
    const int c = accessor.componentType;
    if (c != TINYGLTF_COMPONENT_TYPE_FLOAT && c != TINYGLTF_COMPONENT_TYPE_BYTE && c != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        c != TINYGLTF_COMPONENT_TYPE_SHORT && c != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT)
        fail("unsupported POSITION component type " + std::to_string(c) +
             " (float, or 8- and 16-bit integers as KHR_mesh_quantization allows)");
    return accessorLayout(model, index);
}

AccessorLayout indexLayout(const Model& model, int index) {
    if (index < 0 || size_t(index) >= model.accessors.size()) fail("missing index accessor " + std::to_string(index));
    const Accessor& accessor = model.accessors[size_t(index)];
    if (accessor.type != TINYGLTF_TYPE_SCALAR || unsignedSize(accessor.componentType) == 0)
        fail("index accessor " + std::to_string(index) + " is not an unsigned integer scalar");
    return accessorLayout(model, index);
}

// --- Decoding into memory the caller sized from a validated layout -----------------------------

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

// Writes layout.count tightly packed elements to out, which the caller zero-filled.
void decodeInto(const AccessorLayout& layout, int index, unsigned char* out) {
    if (layout.dense.data)
        for (uint64_t i = 0; i < layout.count; ++i)
            std::memcpy(out + i * layout.elem, layout.dense.data + i * layout.stride, layout.elem);
    if (!layout.sparse) return;
    const SparseLayout& s = *layout.sparse;
    for (uint64_t i = 0; i < s.count; ++i) {
        const uint32_t target = readUnsigned(s.indices.data + i * s.indexSize, s.indexType);
        if (target >= layout.count)
            fail("sparse accessor " + std::to_string(index) + " index " + std::to_string(target) + " is out of range");
        std::memcpy(out + uint64_t(target) * layout.elem, s.values.data + i * layout.elem, layout.elem);
    }
}

// One component as float: FLOAT as stored, integers as their value or, normalized, mapped to
// [0, 1] or [-1, 1] as glTF specifies.
float componentValue(const unsigned char* p, int componentType, bool normalized) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: {
            float v;
            std::memcpy(&v, p, 4);
            return v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? float(*p) / 255.0f : float(*p);
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            const float v = float(int8_t(*p));
            return normalized ? std::max(v / 127.0f, -1.0f) : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            const float v = float(readUnsigned(p, componentType));
            return normalized ? v / 65535.0f : v;
        }
        default: {
            int16_t s;
            std::memcpy(&s, p, 2);
            return normalized ? std::max(float(s) / 32767.0f, -1.0f) : float(s);
        }
    }
}

// count * components floats of a validated accessor.
std::vector<float> decodeFloats(const Model& model, int index, const std::string& what) {
    const Accessor& accessor = model.accessors[size_t(index)];
    const AccessorLayout layout = accessorLayout(model, index);
    std::vector<unsigned char> bytes(layout.count * layout.elem, 0);
    decodeInto(layout, index, bytes.data());
    const uint64_t components = uint64_t(tinygltf::GetNumComponentsInType(uint32_t(accessor.type)));
    std::vector<float> out(layout.count * components);
    for (size_t i = 0; i < out.size(); ++i) {
        out[i] = componentValue(bytes.data() + i * (layout.elem / components), accessor.componentType, accessor.normalized);
        if (!std::isfinite(out[i])) fail(what + " accessor " + std::to_string(index) + " has non-finite values");
    }
    return out;
}

std::vector<glm::vec3> readPositions(const Model& model, int index) {
    positionLayout(model, index);
    const std::vector<float> values = decodeFloats(model, index, "POSITION");
    std::vector<glm::vec3> positions(values.size() / 3);
    for (size_t i = 0; i < positions.size(); ++i) positions[i] = {values[3 * i], values[3 * i + 1], values[3 * i + 2]};
    return positions;
}

std::vector<uint32_t> readIndices(const Model& model, int index, uint64_t vertexCount) {
    if (index < 0) {
        std::vector<uint32_t> sequential(vertexCount);
        for (uint64_t i = 0; i < vertexCount; ++i) sequential[i] = uint32_t(i);
        return sequential;
    }
    const AccessorLayout layout = indexLayout(model, index);
    std::vector<unsigned char> bytes(layout.count * layout.elem, 0);
    decodeInto(layout, index, bytes.data());
    const int type = model.accessors[size_t(index)].componentType;
    std::vector<uint32_t> indices(layout.count);
    for (uint64_t i = 0; i < layout.count; ++i) {
        indices[i] = readUnsigned(bytes.data() + i * layout.elem, type);
        if (indices[i] >= vertexCount)
            fail("index " + std::to_string(indices[i]) + " in accessor " + std::to_string(index) + " is out of range");
    }
    return indices;
}

}  // namespace

namespace gltf {

uint64_t accessorCount(const Model& model, int index, const std::string& what) {
    if (index < 0 || size_t(index) >= model.accessors.size()) fail(what + ": missing accessor " + std::to_string(index));
    return model.accessors[size_t(index)].count;
}

std::vector<float> readFloats(const Model& model, int index, int type, bool allowNormalized, const std::string& what) {
    accessorCount(model, index, what);
    const Accessor& accessor = model.accessors[size_t(index)];
    const int c = accessor.componentType;
    const bool normalizedOk = allowNormalized && accessor.normalized &&
                              (c == TINYGLTF_COMPONENT_TYPE_BYTE || c == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                               c == TINYGLTF_COMPONENT_TYPE_SHORT || c == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
    if (accessor.type != type || (c != TINYGLTF_COMPONENT_TYPE_FLOAT && !normalizedOk))
        fail(what + ": accessor " + std::to_string(index) + " has the wrong type or component type");
    return decodeFloats(model, index, what + ":");
}

std::vector<float> readQuantizedFloats(const Model& model, int index, int type, bool allowUnsigned, const std::string& what) {
    accessorCount(model, index, what);
    const Accessor& accessor = model.accessors[size_t(index)];
    const int c = accessor.componentType;
    const bool integer = c == TINYGLTF_COMPONENT_TYPE_BYTE || c == TINYGLTF_COMPONENT_TYPE_SHORT ||
                         (allowUnsigned && (c == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE || c == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT));
    if (accessor.type != type || (c != TINYGLTF_COMPONENT_TYPE_FLOAT && !integer))
        fail(what + ": accessor " + std::to_string(index) + " has the wrong type or component type");
    return decodeFloats(model, index, what + ":");
}

std::vector<uint32_t> readUnsigned(const Model& model, int index, int type, const std::string& what) {
    accessorCount(model, index, what);
    const Accessor& accessor = model.accessors[size_t(index)];
    if (accessor.type != type || unsignedSize(accessor.componentType) == 0)
        fail(what + ": accessor " + std::to_string(index) + " is not of unsigned integers of the expected type");
    const AccessorLayout layout = accessorLayout(model, index);
    std::vector<unsigned char> bytes(layout.count * layout.elem, 0);
    decodeInto(layout, index, bytes.data());
    const uint64_t size = unsignedSize(accessor.componentType);
    std::vector<uint32_t> out(bytes.size() / size);
    for (size_t i = 0; i < out.size(); ++i) out[i] = svgen::readUnsigned(bytes.data() + i * size, accessor.componentType);
    return out;
}

}  // namespace gltf

namespace {

// --- Primitives --------------------------------------------------------------------------------

int primitiveMode(const tinygltf::Primitive& prim) { return prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode; }

bool isTriangleMode(int mode) {
    return mode == TINYGLTF_MODE_TRIANGLES || mode == TINYGLTF_MODE_TRIANGLE_STRIP || mode == TINYGLTF_MODE_TRIANGLE_FAN;
}

uint64_t trianglesFrom(uint64_t vertices, int mode) {
    if (mode == TINYGLTF_MODE_TRIANGLES) return vertices / 3;
    return vertices >= 3 ? vertices - 2 : 0;
}

std::vector<uint32_t> toTriangleList(const std::vector<uint32_t>& v, int mode) {
    std::vector<uint32_t> out;
    const size_t n = v.size();
    out.reserve(3 * trianglesFrom(n, mode));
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

std::string meshLabel(const tinygltf::Mesh& mesh, int index) {
    return mesh.name.empty() ? "mesh " + std::to_string(index) : "mesh '" + mesh.name + "'";
}

const tinygltf::Mesh& meshAt(const Model& model, int index) {
    if (size_t(index) >= model.meshes.size()) fail("node references missing mesh " + std::to_string(index));
    const tinygltf::Mesh& mesh = model.meshes[size_t(index)];
    if (mesh.primitives.empty()) fail(meshLabel(mesh, index) + " has no primitives");
    return mesh;
}

int positionAccessor(const tinygltf::Mesh& mesh, int meshIndex, size_t p) {
    const auto position = mesh.primitives[p].attributes.find("POSITION");
    if (position == mesh.primitives[p].attributes.end())
        fail(meshLabel(mesh, meshIndex) + " primitive " + std::to_string(p) + " has no POSITION attribute");
    return position->second;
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

// --- Node hierarchy ----------------------------------------------------------------------------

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

std::vector<int> rootNodes(const Model& model) {
    if (model.defaultScene >= 0 && size_t(model.defaultScene) >= model.scenes.size())
        fail("default scene " + std::to_string(model.defaultScene) + " does not exist (" +
             (model.scenes.empty() ? std::string("the file has no scenes") : plural(model.scenes.size(), "scene", "scenes")) +
             ")");
    if (!model.scenes.empty()) return model.scenes[size_t(std::max(model.defaultScene, 0))].nodes;
    std::vector<bool> isChild(model.nodes.size(), false);
    for (const tinygltf::Node& n : model.nodes)
        for (int c : n.children)
            if (c >= 0 && size_t(c) < isChild.size()) isChild[size_t(c)] = true;
    std::vector<int> roots;
    for (size_t i = 0; i < model.nodes.size(); ++i)
        if (!isChild[i]) roots.push_back(int(i));
    return roots;
}

using MeshVisit = std::function<void(int node, int mesh, const glm::dmat4& world)>;

// Calls onNode for every node instance of the scene, depth first in scene order, with its world matrix.
struct NodeWalk {
    const Model& model;
    const NodeVisit& onNode;
    std::vector<bool> onPath;
    uint64_t visits = 0;

    void visit(int node, const glm::dmat4& parent, int depth) {
        if (node < 0 || size_t(node) >= model.nodes.size()) fail("reference to missing node " + std::to_string(node));
        if (onPath[size_t(node)]) fail("node " + std::to_string(node) + " is its own ancestor (cycle)");
        if (depth > kMaxNodeDepth) fail("node hierarchy is deeper than " + std::to_string(kMaxNodeDepth));
        if (++visits > kMaxNodeVisits) fail("node hierarchy has too many node instances");
        const tinygltf::Node& n = model.nodes[size_t(node)];
        const glm::dmat4 world = parent * localMatrix(n, node);
        onNode(node, world);
        onPath[size_t(node)] = true;
        for (int child : n.children) visit(child, world, depth + 1);
        onPath[size_t(node)] = false;
    }
};

void forEachMeshInstance(const Model& model, const MeshVisit& onMesh) {
    forEachNodeInstance(model, [&](int node, const glm::dmat4& world) {
        if (model.nodes[size_t(node)].mesh >= 0) onMesh(node, model.nodes[size_t(node)].mesh, world);
    });
}

// --- Plan: what the scene expands to, validated and counted before anything is decoded --------

// Distinct notes; past kMaxNotes they are only counted.
struct NoteList {
    std::vector<std::string>& notes;
    std::set<std::string> seen;
    uint64_t unlisted = 0;

    void add(const std::string& text) {
        if (!seen.insert(text).second) return;
        if (notes.size() < kMaxNotes) notes.push_back(text);
        else ++unlisted;
    }
    void finish() {
        if (unlisted) notes.push_back(plural(unlisted, "more note", "more notes") + " not listed");
    }
};

struct Expansion {
    uint64_t vertices = 0;
    uint64_t triangles = 0;
    uint64_t primitives = 0;
    uint64_t instances = 0;  // nodes with a mesh

    Expansion times(uint64_t n) const {
        return {saturatingMul(vertices, n), saturatingMul(triangles, n), saturatingMul(primitives, n), saturatingMul(instances, n)};
    }
    void add(const Expansion& e) {
        vertices = saturatingAdd(vertices, e.vertices);
        triangles = saturatingAdd(triangles, e.triangles);
        primitives = saturatingAdd(primitives, e.primitives);
        instances = saturatingAdd(instances, e.instances);
    }
};

std::string truncationNote(const tinygltf::Primitive& prim, uint64_t corners) {
    return std::to_string(corners) + (prim.indices < 0 ? " vertices" : " indices") + " are not a multiple of 3; the last " +
           std::to_string(corners % 3) + " ignored";
}

// One instance of the mesh: the vertices its triangle primitives append (each POSITION accessor
// once) and the triangles they make. Notes what the build will skip.
Expansion meshExpansion(const Model& model, int meshIndex, NoteList& notes) {
    const tinygltf::Mesh& mesh = meshAt(model, meshIndex);
    Expansion e;
    e.instances = 1;
    e.primitives = mesh.primitives.size();
    std::set<int> positions;
    for (size_t p = 0; p < mesh.primitives.size(); ++p) {
        const tinygltf::Primitive& prim = mesh.primitives[p];
        const int mode = primitiveMode(prim);
        const std::string where = meshLabel(mesh, meshIndex) + " primitive " + std::to_string(p) + ": ";
        if (!isTriangleMode(mode)) {
            notes.add(where + "mode " + modeName(mode) + " ignored");
            continue;
        }
        const int position = positionAccessor(mesh, meshIndex, p);
        const uint64_t vertexCount = positionLayout(model, position).count;
        if (positions.insert(position).second) e.vertices += vertexCount;
        const uint64_t corners = prim.indices < 0 ? vertexCount : indexLayout(model, prim.indices).count;
        if (mode == TINYGLTF_MODE_TRIANGLES && corners % 3 != 0) notes.add(where + truncationNote(prim, corners));
        e.triangles += trianglesFrom(corners, mode);
        materialColor(model, prim.material);
    }
    return e;
}

std::string whyNoTriangles(const Model& model, const Expansion& plan) {
    if (plan.instances > 0) return "scene has no triangles";
    if (model.nodes.empty()) return "scene has no triangles: the file has no nodes";
    return "scene has no triangles: no node of the scene has a mesh";
}

void holdToLimits(const Expansion& total, const SceneBudget& budget) {
    enforceBudget(budget, total.vertices, total.triangles, "scene expands to", " after node instancing");
    if (total.triangles > kMaxSceneTriangles || total.vertices > kMaxSceneVertices)
        fail("scene expands to " + plural(total.triangles, "triangle", "triangles") + " and " +
             plural(total.vertices, "vertex", "vertices") + " after node instancing, more than svgen holds (" +
             std::to_string(kMaxSceneTriangles) + " and " + std::to_string(kMaxSceneVertices) + ")");
    if (total.primitives > kMaxPrimitiveInstances)
        fail("node instancing reaches " + std::to_string(total.primitives) + " primitives, more than svgen walks (" +
             std::to_string(kMaxPrimitiveInstances) + ")");
}

Expansion planScene(const Model& model, const SceneBudget& budget, Scene& scene) {
    NoteList notes{scene.notes, {}, 0};
    std::vector<std::optional<Expansion>> perMesh(model.meshes.size());
    Expansion total;
    std::vector<int> materials;
    forEachMeshInstance(model, [&](int node, int mesh, const glm::dmat4&) {
        if (size_t(mesh) >= perMesh.size()) fail("node references missing mesh " + std::to_string(mesh));
        if (!perMesh[size_t(mesh)]) {
            perMesh[size_t(mesh)] = meshExpansion(model, mesh, notes);
            for (const tinygltf::Primitive& prim : model.meshes[size_t(mesh)].primitives) materials.push_back(prim.material);
        }
        // EXT_mesh_gpu_instancing: the mesh once per instance, counted before any is read.
        const std::optional<uint64_t> instances = gltf::instanceCount(model, node);
        total.add(instances ? perMesh[size_t(mesh)]->times(*instances) : *perMesh[size_t(mesh)]);
    });
    const std::string alpha = gltf::alphaModeNote(model, materials);
    if (!alpha.empty()) notes.add(alpha);
    notes.finish();
    holdToLimits(total, budget);
    if (total.triangles == 0) fail(whyNoTriangles(model, total));
    return total;
}

// --- Build: decode and flatten into the world-space soup ---------------------------------------

struct SceneBuilder {
    const Model& model;
    TriangleMesh& out;
    gltf::AnimationBuild* animation = nullptr;  // animated models: every vertex also deforms

    // instance: the EXT_mesh_gpu_instancing placement under the node, null for none.
    uint32_t appendPositions(int node, int meshIndex, size_t primitive, int accessor, const glm::dmat4& world,
                             const glm::dmat4* instance) {
        std::vector<glm::vec3> local = readPositions(model, accessor);
        const uint32_t base = uint32_t(out.positions.size());
        if (animation) {  // positions at rest are filled in once the whole soup is built
            if (instance) {  // the instance sits between the node's motion and the mesh
                const tinygltf::Primitive& prim = model.meshes[size_t(meshIndex)].primitives[primitive];
                if (model.nodes[size_t(node)].skin >= 0 || !prim.targets.empty())
                    fail("node " + std::to_string(node) + ": EXT_mesh_gpu_instancing of a skinned or morphing mesh is not supported");
                for (glm::vec3& p : local) p = glm::vec3(*instance * glm::dvec4(glm::dvec3(p), 1.0));
            }
            animation->appendPrimitive(node, meshIndex, primitive, world, animation->moving(node), local, out.positions);
            return base;
        }
        const glm::dmat4 placed = instance ? world * *instance : world;
        for (const glm::vec3& p : local) {
            const glm::vec3 w(placed * glm::dvec4(glm::dvec3(p), 1.0));
            if (!std::isfinite(w.x) || !std::isfinite(w.y) || !std::isfinite(w.z))
                fail("transformed POSITION accessor " + std::to_string(accessor) + " is not finite");
            out.positions.push_back(w);
        }
        return base;
    }

    // Primitives of one mesh instance share vertices when they share POSITION and, in animated
    // models, every attribute and target that deforms them.
    static std::string vertexKey(const tinygltf::Primitive& prim, int position, bool animated) {
        std::string key = std::to_string(position);
        if (!animated) return key;
        for (const auto& [name, accessor] : prim.attributes)
            if (name.rfind("JOINTS_", 0) == 0 || name.rfind("WEIGHTS_", 0) == 0) key += "," + name + "=" + std::to_string(accessor);
        for (const auto& target : prim.targets) {
            const auto it = target.find("POSITION");
            key += ";t" + (it == target.end() ? std::string("-") : std::to_string(it->second));
        }
        return key;
    }

    void addPrimitive(int node, const tinygltf::Mesh& mesh, int meshIndex, size_t p, const glm::dmat4& world,
                      const glm::dmat4* instance, bool flip, std::map<std::string, uint32_t>& positionBase) {
        const tinygltf::Primitive& prim = mesh.primitives[p];
        const int mode = primitiveMode(prim);
        if (!isTriangleMode(mode)) return;
        const int accessor = positionAccessor(mesh, meshIndex, p);
        const std::string key = vertexKey(prim, accessor, animation != nullptr);
        auto base = positionBase.find(key);
        if (base == positionBase.end()) base = positionBase.emplace(key, appendPositions(node, meshIndex, p, accessor, world, instance)).first;
        const uint64_t vertexCount = model.accessors[size_t(accessor)].count;
        const std::vector<uint32_t> tris = toTriangleList(readIndices(model, prim.indices, vertexCount), mode);
        for (size_t t = 0; t < tris.size(); t += 3) {
            const uint32_t a = tris[t], b = flip ? tris[t + 2] : tris[t + 1], c = flip ? tris[t + 1] : tris[t + 2];
            out.indices.insert(out.indices.end(), {base->second + a, base->second + b, base->second + c});
        }
        out.triangleColors.resize(out.triangleCount(), materialColor(model, prim.material));
    }

    void addMesh(int node, int meshIndex, const glm::dmat4& world, const glm::dmat4* instance = nullptr) {
        const tinygltf::Mesh& mesh = meshAt(model, meshIndex);
        const bool flip = glm::determinant(glm::dmat3(instance ? world * *instance : world)) < 0.0;
        std::map<std::string, uint32_t> positionBase;
        for (size_t p = 0; p < mesh.primitives.size(); ++p)
            addPrimitive(node, mesh, meshIndex, p, world, instance, flip, positionBase);
    }
    // The node's mesh, once per EXT_mesh_gpu_instancing instance when it has the extension.
    void addNode(int node, int meshIndex, const glm::dmat4& world) {
        if (!gltf::instanceCount(model, node)) return addMesh(node, meshIndex, world);
        for (const glm::dmat4& instance : gltf::instanceMatrices(model, node)) addMesh(node, meshIndex, world, &instance);
    }
};

// The scene's motion, when the model has any (null otherwise).
std::shared_ptr<SceneAnimation> buildScene(const Model& model, const Expansion& plan, const SceneBudget& budget, Scene& scene) {
    TriangleMesh& mesh = scene.mesh;
    mesh.positions.reserve(plan.vertices);
    mesh.indices.reserve(3 * plan.triangles);
    mesh.triangleColors.reserve(plan.triangles);
    std::optional<gltf::AnimationBuild> animation;
    if (gltf::isAnimated(model)) animation.emplace(model, scene.notes);
    SceneBuilder builder{model, mesh, animation ? &*animation : nullptr};
    forEachMeshInstance(model, [&](int node, int index, const glm::dmat4& world) { builder.addNode(node, index, world); });
    if (!animation) return nullptr;
    auto motion = std::make_shared<SceneAnimation>(animation->finish());
    const uint64_t bytes = saturatingAdd(saturatingMul(motion->deform.vertices.size(), sizeof(gpu::DeformVertex)),
                                         saturatingMul(motion->deform.deltas.size(), 12));
    if (bytes > budget.maxBytes)
        fail("the scene's deforming vertices and morph targets take " + std::to_string(bytes >> 20) + " MiB, over the budget of " +
             std::to_string(budget.maxBytes >> 20) + " MiB (--max-scene-mb raises it)");
    mesh.positions = deformOnCpu(motion->deform, evaluatePose(*motion, -1, 0.0));
    return motion;
}

// What a node's motion does to what it carries: world(t) * world(rest)^-1.
glm::dmat4 nodeMotion(const std::vector<glm::dmat4>& rest, const std::vector<glm::dmat4>& now, int node) {
    if (node < 0 || size_t(node) >= rest.size() || std::abs(glm::determinant(rest[size_t(node)])) < 1e-300) return glm::dmat4(1.0);
    return now[size_t(node)] * glm::inverse(rest[size_t(node)]);
}

glm::vec3 movedPoint(const glm::dmat4& m, const glm::vec3& p) { return glm::vec3(m * glm::dvec4(glm::dvec3(p), 1.0)); }
glm::vec3 movedDirection(const glm::dmat4& m, const glm::vec3& d) {
    const glm::dvec3 v = glm::dmat3(m) * glm::dvec3(d);
    const double length = glm::length(v);
    return length > 0.0 ? glm::vec3(v / length) : d;
}

}  // namespace

void forEachNodeInstance(const Model& model, const NodeVisit& onNode) {
    NodeWalk walk{model, onNode, std::vector<bool>(model.nodes.size(), false)};
    for (int root : rootNodes(model)) walk.visit(root, glm::dmat4(1.0), 0);
}

uint64_t sceneBytes(uint64_t vertices, uint64_t triangles) {
    return saturatingAdd(saturatingMul(vertices, 12), saturatingMul(triangles, 24));
}

float largestCoordinate(const Bounds& bounds) {
    if (bounds.empty()) return 0.0f;
    const glm::vec3 m = glm::max(glm::abs(bounds.min), glm::abs(bounds.max));
    return std::max({m.x, m.y, m.z});
}

bool loadGltf(const std::string& path, Scene& scene, std::string& error, const SceneBudget& budget) {
    return guardedLoad(path, scene, error, [&](Scene& loaded) {
        Model model;
        parseFile(path, model, loaded.notes);
        decodeCompressed(model, budget);
        std::shared_ptr<SceneAnimation> motion = buildScene(model, planScene(model, budget, loaded), budget, loaded);
        addLightsAndCameras(model, nodePlacements(model), loaded);
        if (motion) {  // their rest placements, which poseScene moves with their nodes
            motion->lights = loaded.lights;
            motion->cameras = loaded.cameras;
            motion->restWorlds = nodeWorlds(*motion, -1, 0.0);
            loaded.animation = std::move(motion);
        }
    });
}

void poseScene(Scene& scene, const SceneTime& time) {
    if (!scene.animation) return;
    const SceneAnimation& a = *scene.animation;
    scene.mesh.positions = deformOnCpu(a.deform, evaluatePose(a, time.clip, time.seconds));
    poseViewpoints(scene, time);
}

void poseViewpoints(Scene& scene, const SceneTime& time) {
    if (!scene.animation) return;
    const SceneAnimation& a = *scene.animation;
    if (a.lights.empty() && a.cameras.empty()) return;
    const std::vector<glm::dmat4>& rest = a.restWorlds;
    const std::vector<glm::dmat4> now = nodeWorlds(a, time.clip, time.seconds);
    scene.lights = a.lights;
    for (SceneLight& l : scene.lights) {
        const glm::dmat4 m = nodeMotion(rest, now, l.node);
        if (l.light.position.w != 0.0f) l.light.position = glm::vec4(movedPoint(m, glm::vec3(l.light.position)), 1.0f);
        else l.light.position = glm::vec4(movedDirection(m, glm::vec3(l.light.position)), 0.0f);
        if (l.light.spotDirection != glm::vec3(0.0f)) l.light.spotDirection = movedDirection(m, l.light.spotDirection);
    }
    scene.cameras = a.cameras;
    for (SceneCamera& c : scene.cameras) {
        const glm::dmat4 m = nodeMotion(rest, now, c.node);
        c.camera.eye = movedPoint(m, c.camera.eye);
        c.camera.target = movedPoint(m, c.camera.target);
        c.camera.up = movedDirection(m, c.camera.up);
    }
}

// Three-quarter view from above, pulled back just far enough that all eight corners of the
// bounds fit the frustum (a bounding sphere wastes most of the image on flat scenes). Double
// precision: float squares overflow past 1e19.
Camera frameBounds(const Bounds& bounds, float aspect) {
    const bool empty = bounds.empty();
    const glm::dvec3 lo(bounds.min), hi(bounds.max);
    const glm::dvec3 center = empty ? glm::dvec3(0.0) : 0.5 * (lo + hi);
    const double extent = empty ? 0.0 : 0.5 * glm::length(hi - lo);
    const double radius = std::isfinite(extent) && extent > 1e-6 ? extent : 1.0;
    const glm::dvec3 half = empty ? glm::dvec3(radius) : glm::max(0.5 * (hi - lo), glm::dvec3(1e-3 * radius));
    const double aspectRatio = aspect > 0.0f && std::isfinite(aspect) ? double(aspect) : 1.0;
    Camera cam;
    cam.fovYDegrees = 45.0f;
    const double tanY = std::tan(glm::radians(double(cam.fovYDegrees)) * 0.5), tanX = tanY * aspectRatio;
    const glm::dvec3 toEye = glm::normalize(glm::dvec3(0.55, 0.6, 1.0));
    const glm::dvec3 right = glm::normalize(glm::cross(-toEye, glm::dvec3(0.0, 1.0, 0.0)));
    const glm::dvec3 up = glm::cross(right, -toEye);
    const auto corner = [&](int c) {
        return glm::dvec3((c & 1) ? half.x : -half.x, (c & 2) ? half.y : -half.y, (c & 4) ? half.z : -half.z);
    };
    double distance = 0.0, nearest = std::numeric_limits<double>::max();
    for (int c = 0; c < 8; ++c) {
        const glm::dvec3 o = corner(c);
        const double z = glm::dot(o, toEye);
        distance = std::max({distance, z + std::abs(glm::dot(o, right)) / tanX, z + std::abs(glm::dot(o, up)) / tanY});
    }
    distance *= 1.04;
    for (int c = 0; c < 8; ++c) nearest = std::min(nearest, distance - glm::dot(corner(c), toEye));
    cam.target = glm::vec3(center);
    cam.eye = glm::vec3(center + distance * toEye);
    cam.up = glm::vec3(0.0f, 1.0f, 0.0f);
    cam.nearDist = float(std::max(1e-3 * distance, 0.5 * nearest));
    return cam;
}

// A point light above and to the side, low enough for shadows of a useful length.
Light defaultLight(const Bounds& bounds) {
    const glm::vec3 center = bounds.empty() ? glm::vec3(0.0f) : bounds.center();
    const float r = bounds.empty() ? 0.0f : bounds.radius();
    const float radius = std::isfinite(r) && r > 1e-6f ? r : 1.0f;
    return Light::point(center + radius * glm::vec3(-0.7f, 0.75f, 0.35f));
}

}  // namespace svgen
