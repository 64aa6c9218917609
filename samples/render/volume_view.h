// The shadow volumes as a picture (FrameShow::Volumes), after the figures of Kilgard's course
// notes: once the frame is shaded, every light's volume draws of that frame (the z-fail stream with
// its caps and the z-pass stream of svgen::record, or cpu-zfail's uploaded volume) are drawn again
// over it, translucent in the light's colour, both faces, depth-tested against the scene without
// depth writes. The test is reversed depth's strict "nearer" (GREATER): a cap lying on its own
// surface has the pre-pass's depth bit for bit and does not show, so z-fail and z-pass give the same
// picture and lit surfaces are not tinted by their own caps. The volumes reach w = 0 (the Pinf
// projection keeps that inside the far end), but are clipped to the scene's box grown by 1% of its
// diagonal, so they end where the scene does, as in the figures. Every face blends over the last:
// the tint deepens with the faces a ray crosses. The overlay colours come from a small storage
// buffer in the colours binding (the push constants' colour field holds the clip box).
// vertex-normal extrudes in its own vertex shader and shadowmap has no volumes: both are refused.
#pragma once
#include <functional>
#include <vector>

#include "../../compute/svgen.h"
#include "frame_targets.h"

namespace svgen {

struct VolumeView {
    VkPipeline pipeline = VK_NULL_HANDLE;  // shaders/volume.vert + volume_view.frag, alpha blending
    vk::Buffer colors;                     // one overlay colour per light, colorStride bytes apart
    VkDeviceSize colorStride = 0;
    VkPipelineLayout layout = VK_NULL_HANDLE;  // the raster pipelines' (not owned)
};

VolumeView* createVolumeView(const vk::Device& dev, const RasterPipelines& pipelines);
void destroyVolumeView(const vk::Device& dev, VolumeView* view);

// The overlay colour of a light: its colour scaled to a brightest component of 1 (a light split by
// --area-light stays visible), alpha kVolumeViewAlpha.
constexpr float kVolumeViewAlpha = 0.2f;
glm::vec4 volumeViewColor(glm::vec3 lightColor);

// Records the overlay into t.color (loaded and stored), tested against t.depth. draws: the frame's
// GPU volumes, one per light; empty for cpu-zfail, whose ranges in t.cpuIndices are drawn.
// paramsFor(l): light l's raster parameters as its stencil pass used them, without fill cuts.
void recordVolumeView(VkCommandBuffer cmd, const vk::Device& dev, const VolumeView& view, const Targets& t, VkExtent2D extent,
                      const SceneGPU& scene, const std::vector<VolumeDraw>& draws, const std::vector<Light>& lights,
                      const std::function<gpu::RasterParams(size_t)>& paramsFor);

}  // namespace svgen
