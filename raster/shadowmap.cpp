#include "shadowmap.h"

#include "renderer.h"

namespace svgen {

struct ShadowMapPass {};

ShadowMapPass* createShadowMapPass(const vk::Device&, const RasterFormats&) { return new ShadowMapPass; }
void destroyShadowMapPass(const vk::Device&, ShadowMapPass* pass) { delete pass; }
void recordShadowMap(VkCommandBuffer, const vk::Device&, ShadowMapPass&, const SceneGPU&, const Light&,
                     const ShadowMapSettings&) {
    throw vk::VulkanError("shadow mapping is not built yet");
}
void recordShadowMapLighting(VkCommandBuffer, const vk::Device&, ShadowMapPass&, const SceneGPU&, const gpu::RasterParams&,
                             const ShadowMapSettings&) {
    throw vk::VulkanError("shadow mapping is not built yet");
}

}  // namespace svgen
