#include "dispatch.h"

#include <mutex>

#include "check.h"

namespace svgen::vk {
namespace fn {
#define SVGEN_VK_DEFINE(name) PFN_##name name = nullptr;
PFN_vkGetInstanceProcAddr vkGetInstanceProcAddr = nullptr;
SVGEN_VK_GLOBAL_FUNCTIONS(SVGEN_VK_DEFINE)
SVGEN_VK_INSTANCE_FUNCTIONS(SVGEN_VK_DEFINE)
#undef SVGEN_VK_DEFINE
}  // namespace fn

namespace {
std::mutex gMutex;
VkInstance gInstance = VK_NULL_HANDLE;
uint32_t gUsers = 0;
}  // namespace

void loadGlobalFunctions(PFN_vkGetInstanceProcAddr gipa) {
    if (!gipa) throw VulkanError("no vkGetInstanceProcAddr given to load Vulkan from");
    std::lock_guard<std::mutex> lock(gMutex);
    if (gUsers == 0) fn::vkGetInstanceProcAddr = gipa;
#define SVGEN_VK_LOAD(name) fn::name = reinterpret_cast<PFN_##name>(gipa(VK_NULL_HANDLE, #name));
    SVGEN_VK_GLOBAL_FUNCTIONS(SVGEN_VK_LOAD)
#undef SVGEN_VK_LOAD
    if (!fn::vkCreateInstance) throw VulkanError("vkGetInstanceProcAddr gave no vkCreateInstance");
}

void acquireInstanceFunctions(PFN_vkGetInstanceProcAddr gipa, VkInstance instance) {
    if (!gipa || !instance) throw VulkanError("svgen needs an instance and its vkGetInstanceProcAddr");
    std::lock_guard<std::mutex> lock(gMutex);
    if (gUsers > 0 && instance != gInstance)
        throw VulkanError("svgen serves one VkInstance at a time: another instance is still in use (destroy its svgen contexts first)");
    if (gUsers++ > 0) return;
    gInstance = instance;
    fn::vkGetInstanceProcAddr = gipa;
#define SVGEN_VK_LOAD(name) fn::name = reinterpret_cast<PFN_##name>(gipa(instance, #name));
    SVGEN_VK_INSTANCE_FUNCTIONS(SVGEN_VK_LOAD)
#undef SVGEN_VK_LOAD
}

void releaseInstanceFunctions(VkInstance instance) {
    std::lock_guard<std::mutex> lock(gMutex);
    if (gUsers == 0 || instance != gInstance) return;
    if (--gUsers == 0) gInstance = VK_NULL_HANDLE;
}

}  // namespace svgen::vk
