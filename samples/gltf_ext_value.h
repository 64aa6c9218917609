// Reading an extension's members from tinygltf's Value tree, validated: tinygltf keeps
// extension objects as parsed JSON and checks nothing in them. Failures throw LoadError.
#pragma once
#include <tiny_gltf.h>

#include <cstdint>
#include <string>

namespace svgen::gltf {

// The object of the named extension, or null when absent; LoadError when it is not an object.
const tinygltf::Value* extensionObject(const tinygltf::ExtensionMap& extensions, const std::string& name,
                                       const std::string& owner);

// An integer member in [0, max]; def when absent and not required.
uint64_t uintMember(const tinygltf::Value& object, const std::string& key, bool required, uint64_t def, uint64_t max,
                    const std::string& what);

// A string member; def when absent and not required.
std::string stringMember(const tinygltf::Value& object, const std::string& key, bool required, const std::string& def,
                         const std::string& what);

// A bool member; false when absent.
bool boolMember(const tinygltf::Value& object, const std::string& key, const std::string& what);

// length bytes at offset of the buffer, after checking the buffer exists and holds them.
const unsigned char* bufferBytes(const tinygltf::Model& model, uint64_t buffer, uint64_t offset, uint64_t length,
                                 const std::string& what);

// Appends a buffer holding bytes and a buffer view over all of it; returns the view's index.
int appendBufferView(tinygltf::Model& model, std::vector<unsigned char> bytes, uint64_t byteStride);

}  // namespace svgen::gltf
