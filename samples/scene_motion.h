// An animated scene on the GPU for the CLI's commands: the soup welded by position and deformation
// (vertices that coincide at rest but move apart stay apart), registered with svgen in its bind
// pose, the deform pass (compute/deform_pass.h) over the welded vertices, and per frame the pose,
// its part bounds and, for cpu-zfail, the posed mesh on the CPU.
#pragma once
#include "render/renderer.h"
#include "gpu_session.h"
#include "scene.h"

namespace svgen::cli {

class SceneMotion {
public:
    // scene.animation must be set. The returned object owns the deform pass; call destroy before the
    // renderer goes.
    SceneMotion(Renderer& r, const Scene& scene);
    void destroy(Renderer& r);

    const PreparedMesh& mesh() const { return mesh_; }  // welded bind pose and its edges
    const std::vector<uint32_t>& weldClasses() const { return classes_; }
    const DeformMesh& deform() const { return deform_; }

    // Writes the pose at time into the deform pass (no frame that reads it may be pending) and
    // returns the frame's ScenePose. cpuCopy: also pose the welded mesh on the CPU (cpu-zfail).
    const ScenePose& pose(const SceneTime& time, bool cpuCopy);
    // Part bounds of the pose at time, without touching the GPU (framing over a sequence).
    Bounds bounds(const SceneTime& time) const;

private:
    std::shared_ptr<const SceneAnimation> animation_;
    PreparedMesh mesh_;
    std::vector<uint32_t> classes_;
    DeformMesh deform_;
    PoseBounds table_;
    DeformPass pass_;
    ScenePose frame_;
    TriangleMesh posed_;
};

}  // namespace svgen::cli
