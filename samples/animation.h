// A glTF scene's motion, independent of tinygltf: the node hierarchy with rest TRS, skins, morph
// instances, animation clips, and the deforming mesh (compute/deform.h) of the scene's triangle
// soup. evaluatePose turns (clip, time) into the palette and morph weights the deform kernel and
// deformOnCpu read.
//
// glTF 2.0 rules followed (section 3.11 "Animations", 3.7.3 "Skins", 3.7.2.2 "Morph Targets"):
//  - channels replace a node's translation, rotation or scale, or its morph weights; LINEAR
//    (spherical linear for rotations, shortest arc), STEP and CUBICSPLINE (Hermite over the
//    in-tangent, value, out-tangent triples, tangents scaled by the keyframe interval; rotations
//    normalised after); time is clamped to each sampler's range;
//  - a skinned vertex is sum_j w_j * world(joint_j) * inverseBind_j * p: the skinned mesh node's
//    own transform is ignored;
//  - morphed positions are p + sum_k w_k * delta_k, with weights from the node, else the mesh,
//    else zero, replaced by an animated "weights" channel.
// Palette layout: slot 0 the identity (static vertices, already in world space), then one slot per
// moving node instance of a mesh (its world matrix), then each skin's joints.
#pragma once
#include <cstdint>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <string>
#include <vector>

#include "deform.h"
#include "scene_lights_cameras.h"

namespace svgen {

struct AnimationChannel {
    enum class Path { Translation, Rotation, Scale, Weights };
    enum class Interpolation { Linear, Step, CubicSpline };
    int node = -1;
    Path path = Path::Translation;
    Interpolation interpolation = Interpolation::Linear;
    std::vector<float> times;   // non-decreasing, finite
    std::vector<float> values;  // per keyframe `width` floats (three such groups for CUBICSPLINE)
    uint32_t width = 3;         // 3, 4 (rotation x, y, z, w) or the node's morph target count
};

struct AnimationClip {
    std::string name;
    std::vector<AnimationChannel> channels;
    float start = 0.0f, end = 0.0f;  // the earliest and latest keyframe times
};

struct AnimatedNode {
    int parent = -1;
    bool hasMatrix = false;
    glm::dmat4 matrix{1.0};
    glm::dvec3 translation{0.0};
    glm::dquat rotation{1.0, 0.0, 0.0, 0.0};
    glm::dvec3 scale{1.0};
};

struct PaletteSlot {
    enum class Kind { Identity, NodeWorld, Joint };
    Kind kind = Kind::Identity;
    int node = -1;                 // NodeWorld: the mesh node; Joint: the joint node
    glm::dmat4 inverseBind{1.0};   // Joint
};

struct MorphInstance {
    int node = -1;
    uint32_t weightBase = 0;
    std::vector<float> defaults;  // one per target
};

struct SceneAnimation {
    std::vector<AnimatedNode> nodes;
    std::vector<PaletteSlot> palette;
    std::vector<MorphInstance> morphs;
    std::vector<AnimationClip> clips;
    DeformMesh deform;  // one vertex per vertex of the Scene's soup
    uint32_t skins = 0;
    // The file's lights and cameras at rest (Scene::lights / cameras); poseScene moves each with
    // its node.
    std::vector<SceneLight> lights;
    std::vector<SceneCamera> cameras;
    std::vector<glm::dmat4> restWorlds;  // nodeWorlds at rest, where those placements were made
};

// The clip named by text: an index ("0", "1", ...) or a clip name. Throws InvalidInput listing the
// clips when there is none such.
int findClip(const SceneAnimation& animation, const std::string& text);

// Node world matrices (every node; a node outside the scene's trees still gets its own chain's)
// at the clip's time (clip -1: the rest pose). A non-finite time throws InvalidInput, here and in
// evaluatePose and sampleChannel.
std::vector<glm::dmat4> nodeWorlds(const SceneAnimation& animation, int clip, double time);
Pose evaluatePose(const SceneAnimation& animation, int clip, double time);

// One channel's value at time (width floats), per the interpolation rules above.
std::vector<float> sampleChannel(const AnimationChannel& channel, double time);

}  // namespace svgen
