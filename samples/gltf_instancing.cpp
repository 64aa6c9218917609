// EXT_mesh_gpu_instancing attributes.
//
// Design: instanceCount reads only the accessors' declared counts (all must agree, and at least
// one attribute must exist), so the planner can hold instances x triangles to the budget
// before instanceMatrices decodes anything. Decoding goes through the loader's validated readers
// (gltf_read.h); a missing attribute is the identity, rotations are normalized (a zero
// quaternion is an error), and every matrix must be finite.
#include "gltf_instancing.h"

#include "gltf_ext_value.h"
#include "gltf_read.h"
#include "load_guard.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

namespace svgen::gltf {

namespace {

[[noreturn]] void fail(const std::string& message) { throw LoadError(message); }

constexpr const char* kExt = "EXT_mesh_gpu_instancing";
constexpr const char* kAttributes[] = {"TRANSLATION", "ROTATION", "SCALE"};

// The attribute accessors (-1 where absent); false when the node has no extension.
bool instanceAccessors(const tinygltf::Model& model, int node, int (&out)[3]) {
    const std::string what = "node " + std::to_string(node) + " " + kExt;
    const tinygltf::Value* ext = extensionObject(model.nodes[size_t(node)].extensions, kExt, "node " + std::to_string(node));
    if (!ext) return false;
    if (!ext->Has("attributes") || !ext->Get("attributes").IsObject()) fail(what + " has no \"attributes\" object");
    const tinygltf::Value& attributes = ext->Get("attributes");
    bool any = false;
    for (int i = 0; i < 3; ++i) {
        out[i] = attributes.Has(kAttributes[i]) ? int(uintMember(attributes, kAttributes[i], true, 0, INT32_MAX, what)) : -1;
        any = any || out[i] >= 0;
    }
    if (!any) fail(what + " has none of TRANSLATION, ROTATION and SCALE");
    return true;
}

}  // namespace

std::optional<uint64_t> instanceCount(const tinygltf::Model& model, int node) {
    int accessors[3];
    if (!instanceAccessors(model, node, accessors)) return std::nullopt;
    const std::string what = "node " + std::to_string(node) + " " + kExt;
    uint64_t count = UINT64_MAX;
    for (int i = 0; i < 3; ++i) {
        if (accessors[i] < 0) continue;
        const uint64_t n = accessorCount(model, accessors[i], what + " " + kAttributes[i]);
        if (count != UINT64_MAX && n != count) fail(what + ": attribute accessors have different counts");
        count = n;
    }
    return count;
}

std::vector<glm::dmat4> instanceMatrices(const tinygltf::Model& model, int node) {
    int accessors[3];
    if (!instanceAccessors(model, node, accessors)) return {};
    const std::string what = "node " + std::to_string(node) + " " + kExt;
    const uint64_t count = *instanceCount(model, node);
    std::vector<float> t, r, s;
    if (accessors[0] >= 0) t = readQuantizedFloats(model, accessors[0], TINYGLTF_TYPE_VEC3, true, what + " TRANSLATION");
    if (accessors[1] >= 0) r = readFloats(model, accessors[1], TINYGLTF_TYPE_VEC4, true, what + " ROTATION");
    if (accessors[2] >= 0) s = readQuantizedFloats(model, accessors[2], TINYGLTF_TYPE_VEC3, true, what + " SCALE");
    std::vector<glm::dmat4> out(size_t(count), glm::dmat4(1.0));
    for (size_t i = 0; i < out.size(); ++i) {
        glm::dmat4 m(1.0);
        if (!t.empty()) m = glm::translate(m, glm::dvec3(t[3 * i], t[3 * i + 1], t[3 * i + 2]));
        if (!r.empty()) {
            const glm::dquat q(r[4 * i + 3], r[4 * i], r[4 * i + 1], r[4 * i + 2]);
            const double len = glm::length(q);
            if (!(len > 0.0)) fail(what + " instance " + std::to_string(i) + " has a zero rotation quaternion");
            m = m * glm::mat4_cast(q / len);
        }
        if (!s.empty()) m = glm::scale(m, glm::dvec3(s[3 * i], s[3 * i + 1], s[3 * i + 2]));
        out[i] = m;
    }
    return out;
}

}  // namespace svgen::gltf
