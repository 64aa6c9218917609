// Shadow mapping, the method most users pick instead of volumes, for comparison: point lights
// render a depth cube map (six 90-degree views), directional lights an orthographic map fitted to
// the scene bounds. The light pass samples the map instead of testing the stencil.
#pragma once
#include <vulkan/vulkan.h>

#include "cli_gpu_layout.h"
#include "../../compute/mesh.h"
#include "passes.h"

namespace svgen {

struct SceneGPU;

// Biases are applied in the lookup (shaders/shadowmap_light.frag), along the ray toward the light,
// in units of one map texel's world size at the receiver (directional: map extent / size; point:
// 2 * major-axis distance / size, the face texel there):
//   offset = texel * (depthBias + slopeBias * min(tan(theta), 10)),  theta = angle(normal, light).
// depthBias covers depth quantisation and interpolation differences; slopeBias covers the depth
// change across the up to ~0.7 texel (nearest) or ~1.4 texel (3x3 PCF) between a receiver and the
// texel centres it is compared with. Larger values: less acne, more peter panning (light leaking
// under contact points); both scale with the texel, so they shrink as size grows.
struct ShadowMapSettings {
    uint32_t size = 2048;      // texels per side (per cube face for point lights); 1 .. device limit
    float depthBias = 1.5f;    // constant bias, texels (see above)
    float slopeBias = 2.0f;    // slope-scaled bias, texels per unit tan(theta)
    bool pcf = false;          // 3x3 percentage-closer filtering (mask stays binary: lit iff > 50%)
};

struct ShadowMapPass;  // pipelines, depth images, sampler: defined in shadowmap.cpp

// formats: the frame's attachment formats (the light pipeline renders into the same rendering).
ShadowMapPass* createShadowMapPass(const vk::Device& dev, const RasterFormats& formats);
void destroyShadowMapPass(const vk::Device& dev, ShadowMapPass* pass);

// Outside any rendering: renders the light's depth map(s) of the scene. Leaves the map ready
// for fragment-shader sampling. May (re)create the images when settings.size changes.
void recordShadowMap(VkCommandBuffer cmd, const vk::Device& dev, ShadowMapPass& pass, const SceneGPU& scene,
                     const Light& light, const ShadowMapSettings& settings);

// Inside the light's rendering (colour + mask + depth/stencil attachments; the depth pre-pass and
// maskbase already ran): additive Lambert + mask 255 where the map says lit (depth EQUAL, like
// shaders/light.frag, whose shading it shares through shaders/shading.glsl). params holds the
// frame's view-projection, the light and eye; lightShading the light's gpu::LightShading record.
void recordShadowMapLighting(VkCommandBuffer cmd, const vk::Device& dev, ShadowMapPass& pass, const SceneGPU& scene,
                             const gpu::RasterParams& params, const VkDescriptorBufferInfo& lightShading,
                             const ShadowMapSettings& settings);

}  // namespace svgen
