#include "scene_motion.h"

namespace svgen::cli {

SceneMotion::SceneMotion(Renderer& r, const Scene& scene) : animation_(scene.animation) {
    if (!animation_) throw InvalidInput("SceneMotion: the scene has no animation");
    const DeformMesh& soup = animation_->deform;
    if (soup.vertices.size() != scene.mesh.positions.size()) throw InvalidInput("animated scene: one deforming vertex per vertex is needed");
    TriangleMesh bind = scene.mesh;
    for (size_t v = 0; v < bind.positions.size(); ++v)
        bind.positions[v] = glm::vec3(soup.vertices[v].bind.x, soup.vertices[v].bind.y, soup.vertices[v].bind.z);
    const std::vector<uint32_t> soupClasses = deformWeldClasses(soup);
    std::vector<uint32_t> remap;
    mesh_.welded = weldPositions(bind, &soupClasses, &remap);
    mesh_.edges = buildEdgeBuffer(mesh_.welded);
    deform_.paletteSize = soup.paletteSize;
    deform_.morphWeights = soup.morphWeights;
    deform_.deltas = soup.deltas;
    deform_.vertices.resize(mesh_.welded.positions.size());
    classes_.resize(mesh_.welded.positions.size());
    for (size_t v = soup.vertices.size(); v-- > 0;) {  // the first vertex of each weld wins, as in weldPositions
        deform_.vertices[remap[v]] = soup.vertices[v];
        classes_[remap[v]] = soupClasses[v];
    }
    table_ = poseBoundsTable(deform_, mesh_.welded.indices, mesh_.edges.triPart, uint32_t(mesh_.edges.partBounds.size()));
    pass_ = createDeformPass(*r.ctx, deform_);
    frame_.deform = &pass_;
}

void SceneMotion::destroy(Renderer& r) { destroyDeformPass(r.ctx->dev, pass_); }

const ScenePose& SceneMotion::pose(const SceneTime& time, bool cpuCopy) {
    const Pose pose = evaluatePose(*animation_, time.clip, time.seconds);
    writePose(pass_, deform_, pose);
    frame_.partBounds = poseBounds(table_, pose);
    frame_.bounds = unionOf(frame_.partBounds);
    frame_.welded = nullptr;
    if (cpuCopy) {
        posed_ = mesh_.welded;
        posed_.positions = deformOnCpu(deform_, pose);
        frame_.welded = &posed_;
    }
    return frame_;
}

Bounds SceneMotion::bounds(const SceneTime& time) const {
    return unionOf(poseBounds(table_, evaluatePose(*animation_, time.clip, time.seconds)));
}

}  // namespace svgen::cli
