#pragma once
#include <vulkan/vulkan.h>

#include <vector>

#include "context.h"

namespace svgen::vk {

struct Buffer {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkDeviceSize size = 0;
    void* mapped = nullptr;  // non-null for host-visible buffers
};

enum class MemoryUse { DeviceLocal, HostVisible, Readback };

Buffer createBuffer(const Device& dev, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use);
void destroyBuffer(const Device& dev, Buffer& buffer);
inline VkDeviceSize alignUp(VkDeviceSize x, VkDeviceSize a) { return (x + a - 1) / a * a; }

uint32_t findMemoryType(const Device& dev, uint32_t typeBits, VkMemoryPropertyFlags required,
                        VkMemoryPropertyFlags preferred);

// Copies bytes into a device-local buffer through a staging buffer (or directly when mapped).
void uploadBuffer(Context& ctx, Buffer& dst, const void* data, VkDeviceSize size);

// Where uploads go. Recorded: copies from staging buffers are recorded into cmd, a command
// buffer the caller submits; the staging buffers stay in the uploader until releaseStaging, which
// the caller calls once that submission has completed. Immediate (ctx set): each upload is
// submitted and waited for. Host-visible destinations are written directly in both modes.
struct Uploader {
    const Device* dev = nullptr;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    Context* ctx = nullptr;
    std::vector<Buffer> staging;
};
Uploader immediateUploader(Context& ctx);
Uploader recordedUploader(const Device& dev, VkCommandBuffer cmd);
void upload(Uploader& up, Buffer& dst, const void* data, VkDeviceSize size);
void releaseStaging(Uploader& up);

// A device-local storage buffer (plus the extra usage) holding a copy of bytes; at least 16 bytes,
// so empty inputs still make a valid buffer (and one whole texel).
Buffer createStorageBuffer(Uploader& up, const void* data, size_t bytes, VkBufferUsageFlags extra = 0);
Buffer createStorageBuffer(Context& ctx, const void* data, size_t bytes, VkBufferUsageFlags extra = 0);

struct Image {
    VkImage image = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    VkFormat format = VK_FORMAT_UNDEFINED;
    VkExtent2D extent{};
};

Image createImage(const Device& dev, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage,
                  VkImageAspectFlags aspect);
void destroyImage(const Device& dev, Image& image);

}  // namespace svgen::vk
