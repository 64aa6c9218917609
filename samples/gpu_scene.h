// A scene on the renderer's device for the CLI's commands: static scenes welded as they are,
// animated ones through SceneMotion (deformed on the GPU every frame).
#pragma once
#include <optional>

#include "gpu_session.h"
#include "scene_motion.h"

namespace svgen::cli {

class GpuScene {
public:
    GpuScene(Renderer& r, const Scene& scene);
    ~GpuScene();
    GpuScene(const GpuScene&) = delete;
    GpuScene& operator=(const GpuScene&) = delete;

    const PreparedMesh& mesh() const;
    SceneMotion* motion() { return motion_ ? &*motion_ : nullptr; }
    FrameResult render(const FrameSettings& settings, const SceneTime& time);

private:
    Renderer& renderer_;
    PreparedMesh static_;
    std::optional<SceneMotion> motion_;
    SceneGPU gpu_;
};

}  // namespace svgen::cli
