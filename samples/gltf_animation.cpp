#include "gltf_animation.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include <glm/gtc/type_ptr.hpp>

#include "load_guard.h"

namespace svgen::gltf {
namespace {

[[noreturn]] void fail(const std::string& message) { throw LoadError(message); }

using Channel = AnimationChannel;

int targetCount(const tinygltf::Model& model, int meshIndex) {
    const tinygltf::Mesh& mesh = model.meshes[size_t(meshIndex)];
    size_t n = 0;
    for (const tinygltf::Primitive& p : mesh.primitives) n = std::max(n, p.targets.size());
    return int(n);
}

int meshOfNode(const tinygltf::Model& model, int node) { return model.nodes[size_t(node)].mesh; }

// The paths glTF 2.0 animates; others (an extension's) are skipped.
std::optional<Channel::Path> pathOf(const std::string& path) {
    if (path == "translation") return Channel::Path::Translation;
    if (path == "rotation") return Channel::Path::Rotation;
    if (path == "scale") return Channel::Path::Scale;
    if (path == "weights") return Channel::Path::Weights;
    return std::nullopt;
}

Channel::Interpolation interpolationOf(const std::string& name, const std::string& where) {
    if (name.empty() || name == "LINEAR") return Channel::Interpolation::Linear;
    if (name == "STEP") return Channel::Interpolation::Step;
    if (name == "CUBICSPLINE") return Channel::Interpolation::CubicSpline;
    fail(where + ": unknown interpolation '" + name + "'");
}

Channel readChannel(const tinygltf::Model& model, const tinygltf::Animation& anim, const tinygltf::AnimationChannel& ch,
                    const std::string& where) {
    Channel c;
    if (ch.target_node < 0 || size_t(ch.target_node) >= model.nodes.size()) fail(where + ": targets missing node " + std::to_string(ch.target_node));
    if (ch.sampler < 0 || size_t(ch.sampler) >= anim.samplers.size()) fail(where + ": missing sampler " + std::to_string(ch.sampler));
    const tinygltf::AnimationSampler& sampler = anim.samplers[size_t(ch.sampler)];
    c.node = ch.target_node;
    c.path = *pathOf(ch.target_path);
    c.interpolation = interpolationOf(sampler.interpolation, where);
    c.times = readFloats(model, sampler.input, TINYGLTF_TYPE_SCALAR, false, where + " input");
    if (c.times.empty()) fail(where + ": sampler input has no keyframes");
    for (size_t i = 1; i < c.times.size(); ++i)
        if (c.times[i] < c.times[i - 1]) fail(where + ": keyframe times decrease at keyframe " + std::to_string(i));
    int type = TINYGLTF_TYPE_VEC3;
    c.width = 3;
    if (c.path == Channel::Path::Rotation) type = TINYGLTF_TYPE_VEC4, c.width = 4;
    if (c.path == Channel::Path::Weights) {
        const int mesh = meshOfNode(model, c.node);
        if (mesh < 0 || size_t(mesh) >= model.meshes.size() || targetCount(model, mesh) == 0)
            fail(where + ": animates the morph weights of node " + std::to_string(c.node) + ", which has no morph targets");
        type = TINYGLTF_TYPE_SCALAR;
        c.width = uint32_t(targetCount(model, mesh));
    }
    const bool normalized = c.path == Channel::Path::Rotation || c.path == Channel::Path::Weights;
    c.values = readFloats(model, sampler.output, type, normalized, where + " output");
    const uint64_t groups = c.interpolation == Channel::Interpolation::CubicSpline ? 3 : 1;
    if (c.values.size() != c.times.size() * groups * c.width)
        fail(where + ": sampler output holds " + std::to_string(c.values.size()) + " values; " + std::to_string(c.times.size()) +
             " keyframes need " + std::to_string(c.times.size() * groups * c.width));
    if (!model.nodes[size_t(c.node)].matrix.empty() && c.path != Channel::Path::Weights)
        fail(where + ": animates node " + std::to_string(c.node) + ", which has a matrix (glTF allows TRS only on animated nodes)");
    return c;
}

AnimatedNode restOf(const tinygltf::Node& n, int index) {
    AnimatedNode a;
    const auto bad = [index](const char* what) { fail("node " + std::to_string(index) + " has a malformed " + what); };
    if (n.matrix.size() == 16) {
        a.hasMatrix = true;
        a.matrix = glm::make_mat4(n.matrix.data());
    } else if (!n.matrix.empty()) {
        bad("matrix");
    }
    if (!n.translation.empty() && n.translation.size() != 3) bad("translation");
    if (!n.rotation.empty() && n.rotation.size() != 4) bad("rotation");
    if (!n.scale.empty() && n.scale.size() != 3) bad("scale");
    if (n.translation.size() == 3) a.translation = glm::dvec3(n.translation[0], n.translation[1], n.translation[2]);
    if (n.rotation.size() == 4) {
        const glm::dquat q(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);
        if (!(glm::length(q) > 0.0)) bad("rotation (zero quaternion)");
        a.rotation = glm::normalize(q);
    }
    if (n.scale.size() == 3) a.scale = glm::dvec3(n.scale[0], n.scale[1], n.scale[2]);
    return a;
}

}  // namespace

bool isAnimated(const tinygltf::Model& model) {
    if (!model.animations.empty() || !model.skins.empty()) return true;
    for (const tinygltf::Mesh& m : model.meshes)
        for (const tinygltf::Primitive& p : m.primitives)
            if (!p.targets.empty()) return true;
    return false;
}

AnimationBuild::AnimationBuild(const tinygltf::Model& model, std::vector<std::string>& notes)
    : model_(model), notes_(notes), targeted_(model.nodes.size(), 0), nodeSlots_(model.nodes.size(), -1),
      skinBases_(model.skins.size(), -1), morphBases_(model.nodes.size(), -1) {
    out_.nodes.reserve(model.nodes.size());
    for (size_t i = 0; i < model.nodes.size(); ++i) out_.nodes.push_back(restOf(model.nodes[i], int(i)));
    for (size_t i = 0; i < model.nodes.size(); ++i)
        for (int child : model.nodes[i].children) {
            if (child < 0 || size_t(child) >= model.nodes.size()) fail("node " + std::to_string(i) + " has missing child " + std::to_string(child));
            if (out_.nodes[size_t(child)].parent >= 0)
                fail("node " + std::to_string(child) + " has two parents; glTF requires the node hierarchy to be a forest");
            out_.nodes[size_t(child)].parent = int(i);
        }
    for (size_t i = 0; i < out_.nodes.size(); ++i) {  // a cycle would loop the world walk forever
        size_t steps = 0;
        for (int n = int(i); n >= 0; n = out_.nodes[size_t(n)].parent)
            if (++steps > out_.nodes.size()) fail("node " + std::to_string(i) + " is its own ancestor (cycle)");
    }
    out_.palette.push_back(PaletteSlot{});
    for (size_t a = 0; a < model.animations.size(); ++a) {
        const tinygltf::Animation& anim = model.animations[a];
        AnimationClip clip;
        clip.name = anim.name;
        clip.start = std::numeric_limits<float>::max();
        clip.end = -std::numeric_limits<float>::max();
        for (size_t c = 0; c < anim.channels.size(); ++c) {
            const std::string where = "animation " + std::to_string(a) + " channel " + std::to_string(c);
            const std::string& path = anim.channels[c].target_path;
            if (anim.channels[c].target_node < 0 || !pathOf(path)) {
                notes_.push_back(where + (anim.channels[c].target_node < 0 ? ": no target node" : ": target path '" + path + "' is not supported") +
                                 "; ignored");
                continue;
            }
            clip.channels.push_back(readChannel(model, anim, anim.channels[c], where));
            const Channel& ch = clip.channels.back();
            clip.start = std::min(clip.start, ch.times.front());
            clip.end = std::max(clip.end, ch.times.back());
            if (ch.path != Channel::Path::Weights) targeted_[size_t(ch.node)] = 1;
        }
        if (clip.channels.empty()) clip.start = clip.end = 0.0f;
        out_.clips.push_back(std::move(clip));
    }
}

bool AnimationBuild::moving(int node) const {
    for (int n = node; n >= 0; n = out_.nodes[size_t(n)].parent)
        if (targeted_[size_t(n)]) return true;
    return false;
}

uint32_t AnimationBuild::nodeSlot(int node) {
    if (nodeSlots_[size_t(node)] < 0) {
        nodeSlots_[size_t(node)] = int(out_.palette.size());
        PaletteSlot slot;
        slot.kind = PaletteSlot::Kind::NodeWorld;
        slot.node = node;
        out_.palette.push_back(slot);
    }
    return uint32_t(nodeSlots_[size_t(node)]);
}

uint32_t AnimationBuild::skinBase(int skinIndex) {
    if (skinIndex < 0 || size_t(skinIndex) >= model_.skins.size()) fail("node references missing skin " + std::to_string(skinIndex));
    if (skinBases_[size_t(skinIndex)] >= 0) return uint32_t(skinBases_[size_t(skinIndex)]);
    const tinygltf::Skin& skin = model_.skins[size_t(skinIndex)];
    const std::string where = "skin " + std::to_string(skinIndex);
    if (skin.joints.empty()) fail(where + " has no joints");
    std::vector<float> inverse;
    if (skin.inverseBindMatrices >= 0) {
        inverse = readFloats(model_, skin.inverseBindMatrices, TINYGLTF_TYPE_MAT4, false, where + " inverseBindMatrices");
        if (inverse.size() != 16 * skin.joints.size())
            fail(where + ": " + std::to_string(inverse.size() / 16) + " inverse bind matrices for " + std::to_string(skin.joints.size()) + " joints");
    }
    if (out_.palette.size() + skin.joints.size() > kMaxPalette) fail(where + ": the scene's joints and moving nodes exceed 65536");
    skinBases_[size_t(skinIndex)] = int(out_.palette.size());
    for (size_t j = 0; j < skin.joints.size(); ++j) {
        const int joint = skin.joints[j];
        if (joint < 0 || size_t(joint) >= model_.nodes.size()) fail(where + " names missing joint node " + std::to_string(joint));
        PaletteSlot slot;
        slot.kind = PaletteSlot::Kind::Joint;
        slot.node = joint;
        if (!inverse.empty()) slot.inverseBind = glm::dmat4(glm::make_mat4(&inverse[16 * j]));
        out_.palette.push_back(slot);
    }
    ++out_.skins;
    return uint32_t(skinBases_[size_t(skinIndex)]);
}

uint32_t AnimationBuild::morphBase(int node, int meshIndex) {
    if (morphBases_[size_t(node)] >= 0) return uint32_t(morphBases_[size_t(node)]);
    const int targets = targetCount(model_, meshIndex);
    MorphInstance m;
    m.node = node;
    m.weightBase = out_.deform.morphWeights;
    const std::vector<double>& nodeWeights = model_.nodes[size_t(node)].weights;
    const std::vector<double>& meshWeights = model_.meshes[size_t(meshIndex)].weights;
    const std::vector<double>& given = !nodeWeights.empty() ? nodeWeights : meshWeights;
    if (!given.empty() && given.size() != size_t(targets))
        fail("node " + std::to_string(node) + ": " + std::to_string(given.size()) + " morph weights for " + std::to_string(targets) + " targets");
    m.defaults.assign(size_t(targets), 0.0f);
    for (size_t k = 0; k < given.size(); ++k) {
        if (!std::isfinite(given[k])) fail("node " + std::to_string(node) + " has a non-finite morph weight");
        m.defaults[k] = float(given[k]);
    }
    out_.deform.morphWeights += uint32_t(targets);
    out_.morphs.push_back(m);
    morphBases_[size_t(node)] = int(m.weightBase);
    return m.weightBase;
}

void AnimationBuild::appendPrimitive(int node, int meshIndex, size_t primitive, const glm::dmat4& world, bool isMoving,
                                     const std::vector<glm::vec3>& local, std::vector<glm::vec3>& soup) {
    const tinygltf::Node& n = model_.nodes[size_t(node)];
    const tinygltf::Primitive& prim = model_.meshes[size_t(meshIndex)].primitives[primitive];
    const std::string where = "mesh " + std::to_string(meshIndex) + " primitive " + std::to_string(primitive);
    const size_t count = local.size();
    const uint32_t targets = uint32_t(prim.targets.size());
    const bool skinned = n.skin >= 0;
    const bool rigidMoving = !skinned && (isMoving || targets > 0);
    const uint32_t morphFirst = uint32_t(out_.deform.deltas.size());
    const uint32_t weightBase = targets ? morphBase(node, meshIndex) : 0;
    if (targets) {
        if (targets != uint32_t(targetCount(model_, meshIndex))) fail(where + ": primitives of one mesh must have the same morph targets");
        const uint64_t total = uint64_t(out_.deform.deltas.size()) + uint64_t(count) * targets;
        if (total > (uint64_t(1) << 26)) fail(where + ": morph targets hold more than 2^26 deltas");
        std::vector<std::vector<float>> deltas(targets);
        for (uint32_t k = 0; k < targets; ++k) {
            const auto it = prim.targets[k].find("POSITION");
            if (it == prim.targets[k].end()) continue;
            deltas[k] = readQuantizedFloats(model_, it->second, TINYGLTF_TYPE_VEC3, false, where + " morph target " + std::to_string(k));
            if (deltas[k].size() != 3 * count) fail(where + " morph target " + std::to_string(k) + ": POSITION count differs from the primitive's");
        }
        for (size_t v = 0; v < count; ++v)
            for (uint32_t k = 0; k < targets; ++k)
                out_.deform.deltas.push_back(deltas[k].empty() ? glm::vec3(0.0f) : glm::vec3(deltas[k][3 * v], deltas[k][3 * v + 1], deltas[k][3 * v + 2]));
    }
    std::vector<std::vector<uint32_t>> joints;
    std::vector<std::vector<float>> weights;
    uint32_t base = 0;
    if (skinned) {
        base = skinBase(n.skin);
        const size_t jointCount = model_.skins[size_t(n.skin)].joints.size();
        for (int set = 0;; ++set) {
            const auto j = prim.attributes.find("JOINTS_" + std::to_string(set));
            const auto w = prim.attributes.find("WEIGHTS_" + std::to_string(set));
            if (j == prim.attributes.end() || w == prim.attributes.end()) break;
            if (set >= 2) {
                notes_.push_back(where + ": influences past JOINTS_1/WEIGHTS_1 ignored (at most 8 per vertex)");
                break;
            }
            joints.push_back(readUnsigned(model_, j->second, TINYGLTF_TYPE_VEC4, where + " JOINTS_" + std::to_string(set)));
            weights.push_back(readFloats(model_, w->second, TINYGLTF_TYPE_VEC4, true, where + " WEIGHTS_" + std::to_string(set)));
            if (joints.back().size() != 4 * count || weights.back().size() != 4 * count)
                fail(where + ": JOINTS_" + std::to_string(set) + "/WEIGHTS_" + std::to_string(set) + " counts differ from POSITION's");
            for (size_t i = 0; i < joints.back().size(); ++i)
                if (weights.back()[i] != 0.0f && joints.back()[i] >= jointCount)
                    fail(where + ": joint " + std::to_string(joints.back()[i]) + " is past skin " + std::to_string(n.skin) + "'s " +
                         std::to_string(jointCount) + " joints");
        }
        if (joints.empty()) fail(where + ": skinned (node " + std::to_string(node) + ") but has no JOINTS_0/WEIGHTS_0");
    }
    const uint32_t slot = rigidMoving ? nodeSlot(node) : 0;
    bool notedZero = false;
    std::vector<DeformInfluence> influences;
    for (size_t v = 0; v < count; ++v) {
        influences.clear();
        glm::vec3 bind = local[v];
        if (skinned) {
            float sum = 0.0f;
            for (size_t set = 0; set < joints.size(); ++set)
                for (int i = 0; i < 4; ++i) {
                    const float w = weights[set][4 * v + size_t(i)];
                    if (w < 0.0f) fail(where + ": vertex " + std::to_string(v) + " has a negative weight");
                    if (w > 0.0f) influences.push_back({base + joints[set][4 * v + size_t(i)], w}), sum += w;
                }
            if (sum <= 0.0f) {
                if (!notedZero) notes_.push_back(where + ": vertices with all-zero weights follow the skin's first joint");
                notedZero = true;
                influences.assign(1, {base, 1.0f});
            } else {
                for (DeformInfluence& i : influences) i.weight /= sum;
            }
        } else if (rigidMoving) {
            influences.push_back({slot, 1.0f});
        } else {
            bind = glm::vec3(world * glm::dvec4(glm::dvec3(local[v]), 1.0));
            if (!std::isfinite(bind.x) || !std::isfinite(bind.y) || !std::isfinite(bind.z)) fail(where + ": transformed POSITION is not finite");
            influences.push_back({0, 1.0f});
        }
        out_.deform.vertices.push_back(deformVertex(bind, influences, morphFirst + uint32_t(v) * targets, targets, weightBase));
        soup.push_back(bind);
    }
}

SceneAnimation AnimationBuild::finish() {
    out_.deform.paletteSize = uint32_t(out_.palette.size());
    checkDeformMesh(out_.deform);
    return std::move(out_);
}

}  // namespace svgen::gltf
