// The embedding renderer's own Vulkan objects, made without svgen: an instance (with the validation
// layer when asked), a Vulkan 1.3 device that enables what svgen::requireFeatures and
// svgen::requiredDeviceExtensions name, one graphics + compute queue, a command pool, and plain
// host-visible buffers and images. The loader picks the drivers (VK_DRIVER_FILES is honoured).
#pragma once
#include <vulkan/vulkan.h>

#include <stdexcept>
#include <string>
#include <vector>

#include <svgen/compute/svgen.h>

namespace embed {

// A Vulkan call failed or no device fits: exit status 3 (NoSuitableDevice: 2, a bad --device).
struct DeviceError : std::runtime_error {
    using std::runtime_error::runtime_error;
};
struct NoSuitableDevice : DeviceError {
    using DeviceError::DeviceError;
};

class CallerDevice {
public:
    // deviceName: a substring of the device's name, or empty for the first discrete GPU, else
    // integrated, else any (lavapipe) with Vulkan 1.3 and a graphics + compute queue family.
    CallerDevice(const std::string& deviceName, bool validate);
    ~CallerDevice();
    CallerDevice(const CallerDevice&) = delete;
    CallerDevice& operator=(const CallerDevice&) = delete;

    svgen::DeviceInfo info() const;  // what svgen::createContext needs, as the device was created
    VkCommandBuffer begin() const;   // a one-time primary command buffer, recording
    void submitAndWait(VkCommandBuffer cmd) const;  // ends, submits, waits and frees it
    void discard(VkCommandBuffer cmd) const;        // frees it unsubmitted (after an error while recording)
    void submit(VkCommandBuffer cmd, VkFence fence) const;  // ends and submits it; free it (discard) once fence is signalled
    VkQueue queue() const { return queue_; }
    uint32_t memoryType(uint32_t bits, VkMemoryPropertyFlags flags) const;

    VkDevice device() const { return device_; }
    VkPhysicalDevice physical() const { return physical_; }
    const std::string& name() const { return name_; }
    uint32_t validationMessages() const { return validationMessages_; }

private:
    static VKAPI_ATTR VkBool32 VKAPI_CALL onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT type,
                                                    const VkDebugUtilsMessengerCallbackDataEXT* data, void* user);
    void pickPhysicalDevice(const std::string& deviceName);
    void destroy();

    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    VkPhysicalDevice physical_ = VK_NULL_HANDLE;
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    uint32_t family_ = 0;
    VkCommandPool pool_ = VK_NULL_HANDLE;
    VkPhysicalDeviceVulkan13Features features13_{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceFeatures2 features2_{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &features13_};
    std::vector<const char*> extensions_;
    std::string name_;
    uint32_t validationMessages_ = 0;
};

// Throws DeviceError naming what failed.
void check(VkResult result, const char* what);

struct HostBuffer {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    void* mapped = nullptr;  // host-coherent
};
HostBuffer createHostBuffer(const CallerDevice& dev, VkDeviceSize size, VkBufferUsageFlags usage);
void destroy(const CallerDevice& dev, HostBuffer& buffer);

struct Image {
    VkImage image = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
};
Image createImage(const CallerDevice& dev, VkFormat format, VkImageUsageFlags usage, VkImageAspectFlags aspect, uint32_t width,
                  uint32_t height);
void destroy(const CallerDevice& dev, Image& image);

// A dynamic-rendering attachment of view in layout, with its load and store ops (clear value 0).
VkRenderingAttachmentInfo attachmentInfo(VkImageView view, VkImageLayout layout, VkAttachmentLoadOp load, VkAttachmentStoreOp store);
// A rendering of w x h pixels with one colour attachment and the depth/stencil image, its
// viewport and scissor the whole area.
void beginRendering(VkCommandBuffer cmd, uint32_t w, uint32_t h, const VkRenderingAttachmentInfo& color,
                    const VkRenderingAttachmentInfo& depth, const VkRenderingAttachmentInfo& stencil);

// One image layout transition, and one global memory dependency (synchronization2).
void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout from, VkImageLayout to,
                  VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess);
void memoryBarrier(VkCommandBuffer cmd, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                   VkAccessFlags2 dstAccess);

}  // namespace embed
