// Stencil-pass fill, measured (FrameDiagnostics::countFill): after a light's stencil pass, its
// volumes are drawn again with the same vertex shader, push constants, viewport, scissor and clip
// planes, but no depth or stencil test and no culling, each fragment adding 1 to an R32F image.
// So every fragment the stencil pass rasterizes is counted once, whether its depth test passes or
// fails (z-fail counts the failing ones): the per-pixel image is the stencil pass's fill and its
// sum the light's fragment count. Counts are exact integers in float up to 2^24 per pixel.
// Pipeline-statistics queries were not used: the stencil pass has no fragment shader, so
// VK_QUERY_PIPELINE_STATISTIC_FRAGMENT_SHADER_INVOCATIONS says nothing about it.
// A diagnostic: frames that count include the extra passes in their timings.
#pragma once
#include <cstdint>
#include <vector>

#include "../../compute/vk/buffer.h"
#include "passes.h"

namespace svgen {

struct FillCounter {
    VkPipeline volumes = VK_NULL_HANDLE;       // shaders/volume.vert (GPU volumes, cpu-zfail)
    VkPipeline vertexNormal = VK_NULL_HANDLE;  // shaders/extrude_normal.vert
    VkPipeline doubling = VK_NULL_HANDLE;      // shaders/doubling_rect.vert: the stencil doubling's passes
    vk::Image image;                           // R32F (the count format), cleared per light
    vk::Buffer readback;                       // one image per light
    VkExtent2D extent{};
    size_t lights = 0;
};

FillCounter* createFillCounter(const vk::Device& dev, const RasterPipelines& pipelines);
void destroyFillCounter(const vk::Device& dev, FillCounter* fill);
// (Re)creates the image and read-back buffer when size or light count change.
void prepareFillTargets(const vk::Device& dev, FillCounter& fill, const RasterFormats& formats, VkExtent2D extent, size_t lights);

// Around the light's volume draws: begin clears the image and starts rendering into it (viewport
// and scissor cover the image); end stops and copies the image into the light's read-back slot.
void beginFillPass(VkCommandBuffer cmd, const FillCounter& fill);
void endFillPass(VkCommandBuffer cmd, const FillCounter& fill, size_t light);

// After the frame completed: fragments per light, and per pixel summed over the lights.
void readFillCounts(const FillCounter& fill, size_t lights, std::vector<int64_t>& perLight, std::vector<float>& perPixel);

}  // namespace svgen
