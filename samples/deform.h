// Deforming meshes: morph targets, then linear-blend skinning over a per-frame matrix palette —
// glTF 2.0's vertex model, with rigid node animation as one joint of weight 1 (the node's world
// matrix in the palette), so one kernel (shaders/deform.comp) serves skins, morphs and moving nodes.
//
// Contract:
//  - DeformMesh holds one gpu::DeformVertex per vertex (layout in shaders/cli/deform_layout.h) and the
//    morph deltas they name; every joint < paletteSize, every morph weight index < morphWeights,
//    deltas in range, weights finite and summing to 1 (checkDeformMesh says which vertex is not).
//  - A Pose gives paletteSize matrices and morphWeights floats for one frame.
//  - deformOnCpu is the reference the GPU kernel is tested against: the same float operations in
//    the same order (the kernel's results match to rounding, not bit for bit).
//  - PoseBounds bounds every part of a posed mesh without touching its vertices: per (part, joint,
//    morph set) it keeps the box of the bind positions and one box per morph target's deltas. A
//    posed vertex is a convex combination of its joints' transforms of its morphed position, so it
//    lies in the union of the transformed (bind box + weighted delta boxes): conservative, exact
//    for rigid parts up to the box's own transform.
#pragma once
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include <cstddef>

#include "../compute/mesh.h"
#include "../shaders/cli/deform_layout.h"

namespace svgen {
namespace gpu {
static_assert(sizeof(DeformVertex) == 80 && offsetof(DeformVertex, jointPairs0) == 16 && offsetof(DeformVertex, weights0) == 32 &&
              offsetof(DeformVertex, morphFirst) == 64, "std430 layout of shaders/deform.comp's DeformVertex");
static_assert(sizeof(DeformParams) == 16);
}  // namespace gpu

constexpr uint32_t kMaxInfluences = 8;
constexpr uint32_t kMaxPalette = 65536;  // joints are 16-bit

struct DeformMesh {
    std::vector<gpu::DeformVertex> vertices;
    std::vector<glm::vec3> deltas;
    uint32_t paletteSize = 1;
    uint32_t morphWeights = 0;
};

struct Pose {
    std::vector<glm::mat4> palette;
    std::vector<float> morphWeights;
};

// One vertex: bind, joints (at most kMaxInfluences, each < kMaxPalette) with weights, and its morph
// deltas with the index of its first morph weight.
struct DeformInfluence {
    uint32_t joint = 0;
    float weight = 0.0f;
};
gpu::DeformVertex deformVertex(const glm::vec3& bind, const std::vector<DeformInfluence>& influences, uint32_t morphFirst,
                               uint32_t morphCount, uint32_t weightBase);
uint32_t jointOf(const gpu::DeformVertex& v, uint32_t influence);
float weightOf(const gpu::DeformVertex& v, uint32_t influence);

// Throws InvalidInput naming the first vertex that breaks the contract.
void checkDeformMesh(const DeformMesh& mesh);
// Throws InvalidInput when the pose does not fit the mesh (sizes, non-finite values).
void checkPose(const DeformMesh& mesh, const Pose& pose);

glm::vec3 deformOnCpu(const DeformMesh& mesh, const Pose& pose, uint32_t vertex);
std::vector<glm::vec3> deformOnCpu(const DeformMesh& mesh, const Pose& pose);

// A key per vertex that is equal exactly when two vertices deform alike (joints, weights, morph
// deltas and weights): the weld classes of MeshDesc / weldPositions.
std::vector<uint32_t> deformWeldClasses(const DeformMesh& mesh);

struct PoseBounds {
    struct Group {
        uint32_t part = 0, joint = 0, weightBase = 0;
        Bounds bind;
        std::vector<Bounds> deltas;  // one per morph target of the group
    };
    std::vector<Group> groups;
    uint32_t parts = 0;
};
// triangles: indices into mesh.vertices; triPart: one part per triangle (< parts).
PoseBounds poseBoundsTable(const DeformMesh& mesh, const std::vector<uint32_t>& triangles, const std::vector<uint32_t>& triPart,
                           uint32_t parts);
// Per part, a box holding every posed vertex of the part's triangles (empty parts get the empty box).
std::vector<Bounds> poseBounds(const PoseBounds& table, const Pose& pose);
Bounds unionOf(const std::vector<Bounds>& boxes);

}  // namespace svgen
