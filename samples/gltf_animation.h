// glTF skins, morph targets and animations into a SceneAnimation (samples/animation.h), used by
// the loader (scene.cpp) while it builds the triangle soup: every vertex it appends gets its
// deforming vertex here. Every accessor is read through the validated readers (gltf_read.h).
#pragma once
#include <set>
#include <string>
#include <vector>

#include "animation.h"
#include "gltf_read.h"

namespace svgen::gltf {

// True when the model has skins, morph targets or animations: the loader then builds a
// SceneAnimation beside the soup.
bool isAnimated(const tinygltf::Model& model);

class AnimationBuild {
public:
    // Parses the node hierarchy (which must be a forest, as glTF requires), the clips and the
    // nodes their TRS channels move. Notes what is skipped.
    AnimationBuild(const tinygltf::Model& model, std::vector<std::string>& notes);

    // Whether the node's world matrix changes with some clip (it or an ancestor is animated).
    bool moving(int node) const;

    // The deforming vertices of one primitive of the mesh instance at node, whose local positions
    // are `local`; appends their bind positions to `soup` (world space for static vertices, the
    // mesh's own space for moving and skinned ones; the loader poses the soup once it is built).
    void appendPrimitive(int node, int meshIndex, size_t primitive, const glm::dmat4& world, bool moving,
                         const std::vector<glm::vec3>& local, std::vector<glm::vec3>& soup);

    SceneAnimation finish();

private:
    uint32_t nodeSlot(int node);
    uint32_t skinBase(int skin);
    uint32_t morphBase(int node, int meshIndex);

    const tinygltf::Model& model_;
    std::vector<std::string>& notes_;
    SceneAnimation out_;
    std::vector<char> targeted_;
    std::vector<int> nodeSlots_, skinBases_, morphBases_;
};

}  // namespace svgen::gltf
