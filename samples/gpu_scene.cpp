#include "gpu_scene.h"

namespace svgen::cli {

GpuScene::GpuScene(Renderer& r, const Scene& scene) : renderer_(r) {
    if (scene.animation) {
        motion_.emplace(r, scene);
        try {
            gpu_ = uploadScene(r, motion_->mesh().welded, motion_->mesh().edges, &motion_->weldClasses());
        } catch (...) {
            motion_->destroy(r);
            throw;
        }
    } else {
        static_ = prepareMesh(scene.mesh);
        gpu_ = uploadScene(r, static_.welded, static_.edges);
    }
}

GpuScene::~GpuScene() {
    destroyScene(renderer_, gpu_);
    if (motion_) motion_->destroy(renderer_);
}

const PreparedMesh& GpuScene::mesh() const { return motion_ ? motion_->mesh() : static_; }

FrameResult GpuScene::render(const FrameSettings& settings, const SceneTime& time) {
    const ScenePose* pose = motion_ ? &motion_->pose(time, settings.method == ShadowMethod::CpuZFail) : nullptr;
    return renderFrame(renderer_, gpu_, settings, pose);
}

}  // namespace svgen::cli
