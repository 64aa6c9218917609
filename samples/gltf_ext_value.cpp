// Validated reads of extension members, and the buffers the decoders append.
//
// Design: every accessor returns a checked value or throws LoadError naming the member
// ("<what>: \"byteStride\" ..."), so the decoders (meshopt, Draco, instancing) need no checks of
// their own on the JSON side. Numbers must be integral and in range as doubles before they are
// converted, so 1e300 or -1 cannot wrap.
#include "gltf_ext_value.h"

#include "load_guard.h"

#include <cmath>

namespace svgen::gltf {

namespace {
[[noreturn]] void fail(const std::string& message) { throw LoadError(message); }
}  // namespace

const tinygltf::Value* extensionObject(const tinygltf::ExtensionMap& extensions, const std::string& name,
                                       const std::string& owner) {
    const auto it = extensions.find(name);
    if (it == extensions.end()) return nullptr;
    if (!it->second.IsObject()) fail(owner + ": " + name + " is not an object");
    return &it->second;
}

uint64_t uintMember(const tinygltf::Value& object, const std::string& key, bool required, uint64_t def, uint64_t max,
                    const std::string& what) {
    if (!object.Has(key)) {
        if (required) fail(what + ": \"" + key + "\" is missing");
        return def;
    }
    const tinygltf::Value& v = object.Get(key);
    if (!v.IsNumber()) fail(what + ": \"" + key + "\" is not a number");
    const double d = v.GetNumberAsDouble();
    if (!(d >= 0.0) || d != std::floor(d) || d > double(max))
        fail(what + ": \"" + key + "\" is not an integer from 0 to " + std::to_string(max));
    return uint64_t(d);
}

std::string stringMember(const tinygltf::Value& object, const std::string& key, bool required, const std::string& def,
                         const std::string& what) {
    if (!object.Has(key)) {
        if (required) fail(what + ": \"" + key + "\" is missing");
        return def;
    }
    const tinygltf::Value& v = object.Get(key);
    if (!v.IsString()) fail(what + ": \"" + key + "\" is not a string");
    return v.Get<std::string>();
}

bool boolMember(const tinygltf::Value& object, const std::string& key, const std::string& what) {
    if (!object.Has(key)) return false;
    const tinygltf::Value& v = object.Get(key);
    if (!v.IsBool()) fail(what + ": \"" + key + "\" is not a boolean");
    return v.Get<bool>();
}

const unsigned char* bufferBytes(const tinygltf::Model& model, uint64_t buffer, uint64_t offset, uint64_t length,
                                 const std::string& what) {
    if (buffer >= model.buffers.size()) fail(what + " references missing buffer " + std::to_string(buffer));
    const std::vector<unsigned char>& data = model.buffers[size_t(buffer)].data;
    if (offset > data.size() || length > data.size() - offset)
        fail(what + " (" + std::to_string(length) + " bytes at offset " + std::to_string(offset) + ") exceeds buffer " +
             std::to_string(buffer) + " (" + std::to_string(data.size()) + " bytes)");
    return data.data() + offset;
}

int appendBufferView(tinygltf::Model& model, std::vector<unsigned char> bytes, uint64_t byteStride) {
    tinygltf::Buffer buffer;
    buffer.data = std::move(bytes);
    tinygltf::BufferView view;
    view.buffer = int(model.buffers.size());
    view.byteOffset = 0;
    view.byteLength = buffer.data.size();
    view.byteStride = size_t(byteStride);
    model.buffers.push_back(std::move(buffer));
    model.bufferViews.push_back(view);
    return int(model.bufferViews.size()) - 1;
}

}  // namespace svgen::gltf
