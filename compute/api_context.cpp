// Public API (compute/svgen.h): the context on the caller's device.
#include <cstring>
#include <memory>

#include "api_internal.h"
#include "vk/pipeline.h"
#include "vk/requirements.h"
#include "vk/calls.h"

namespace svgen {
namespace {

// The Vulkan 1.3 feature struct in the caller's chain, if any.
const VkPhysicalDeviceVulkan13Features* findVulkan13(const VkPhysicalDeviceFeatures2* f2) {
    for (auto* p = static_cast<const VkBaseInStructure*>(f2 ? f2->pNext : nullptr); p; p = p->pNext)
        if (p->sType == VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES) return reinterpret_cast<const VkPhysicalDeviceVulkan13Features*>(p);
    return nullptr;
}

void destroyPartial(Context* c) {
    vk::destroyPipelines(c->dev, {c->gather}, c->gatherLayout, c->gatherSetLayout);
    destroyVolumeGenerator(c->dev, c->generator);
    delete c;  // unregisters its entry points
}

}  // namespace

std::vector<const char*> requiredDeviceExtensions() { return vk::requiredDeviceExtensions(); }

void requireFeatures(VkPhysicalDeviceFeatures2& f2, VkPhysicalDeviceVulkan13Features& f13) { vk::requireFeatures(f2, f13); }

Context* createContext(const DeviceInfo& info) {
    require(info.instance && info.physicalDevice && info.device, "svgen::createContext: instance, physical device and device are required");
    require(info.getInstanceProcAddr && info.getDeviceProcAddr, "svgen::createContext: getInstanceProcAddr and getDeviceProcAddr are required");
    require(info.enabledFeatures && info.enabledFeatures->sType == VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2,
            "svgen::createContext: enabledFeatures must be the VkPhysicalDeviceFeatures2 chain the device was created with");
    require(info.enabledExtensionCount == 0 || info.enabledExtensions, "svgen::createContext: enabledExtensions is null");
    std::unique_ptr<Context> owner(new Context);  // until the pipelines' cleanup takes over
    Context* c = owner.get();
    try {
        c->dispatch.loadInstance(info.getInstanceProcAddr, info.instance);
        c->dispatch.registerPhysicalDevices(&info.physicalDevice, 1);
        c->dispatch.loadDevice(info.getDeviceProcAddr, info.device);
    } catch (const std::exception& e) {
        throw Error(std::string("svgen::createContext: ") + e.what());
    }
    VkPhysicalDeviceVulkan13Features none{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    const VkPhysicalDeviceVulkan13Features* f13 = findVulkan13(info.enabledFeatures);
    std::vector<std::string> extensions;
    for (uint32_t i = 0; i < info.enabledExtensionCount; ++i) extensions.emplace_back(info.enabledExtensions[i]);
    const std::vector<std::string> missing =
        vk::missingRequirements(info.physicalDevice, info.queueFamily, info.enabledFeatures->features, f13 ? *f13 : none, extensions);
    if (!missing.empty()) {
        std::string what;
        for (const std::string& m : missing) what += (what.empty() ? "" : ", ") + m;
        throw Error("svgen::createContext: the device lacks " + what +
                    " (enable what svgen::requiredDeviceExtensions and svgen::requireFeatures name)");
    }
    c->instance = info.instance;
    c->dev.physical = info.physicalDevice;
    c->dev.device = info.device;
    c->dev.queueFamily = info.queueFamily;
    vkGetPhysicalDeviceProperties(info.physicalDevice, &c->dev.properties);
    vkGetPhysicalDeviceMemoryProperties(info.physicalDevice, &c->dev.memory);
    // Extension entry points come through the caller's loader.
    c->dev.cmdPushDescriptorSet = c->dispatch.table().vkCmdPushDescriptorSetKHR;
    owner.release();
    try {
        require(c->dev.cmdPushDescriptorSet != nullptr, "svgen::createContext: vkCmdPushDescriptorSetKHR is not available on the device");
        c->generator = createVolumeGenerator(c->dev);
        c->gatherSetLayout = vk::createStorageSetLayout(c->dev, 4, VK_SHADER_STAGE_COMPUTE_BIT);
        c->gatherLayout = vk::createPipelineLayout(c->dev, c->gatherSetLayout, sizeof(gpu::GatherParams), VK_SHADER_STAGE_COMPUTE_BIT);
        c->gather = vk::createComputePipeline(c->dev, c->gatherLayout, "gather_positions.comp");
    } catch (const Error&) {
        destroyPartial(c);
        throw;
    } catch (const std::exception& e) {
        destroyPartial(c);
        throw Error(std::string("svgen::createContext: ") + e.what());
    }
    return c;
}

void destroyContext(Context* c) {
    if (c) destroyPartial(c);
}

}  // namespace svgen
