// One allocation per buffer or image: svgen allocates a handful per mesh, so no sub-allocator.
#include "buffer.h"

#include <algorithm>
#include <cstring>
#include "calls.h"

namespace svgen::vk {

uint32_t findMemoryType(const Device& dev, uint32_t typeBits, VkMemoryPropertyFlags required,
                        VkMemoryPropertyFlags preferred) {
    uint32_t fallback = UINT32_MAX;
    for (uint32_t i = 0; i < dev.memory.memoryTypeCount; ++i) {
        if (!(typeBits & (1u << i))) continue;
        const VkMemoryPropertyFlags f = dev.memory.memoryTypes[i].propertyFlags;
        if ((f & required) != required) continue;
        if ((f & preferred) == preferred) return i;
        if (fallback == UINT32_MAX) fallback = i;
    }
    if (fallback == UINT32_MAX) throw VulkanError("no Vulkan memory type with the required properties");
    return fallback;
}

namespace {
Buffer createBufferUnguarded(const Device& dev, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use, Buffer& b);
Image createImageUnguarded(const Device& dev, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage,
                           VkImageAspectFlags aspect, Image& img);
}  // namespace

Buffer createBuffer(const Device& dev, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use) {
    Buffer b;
    try {
        return createBufferUnguarded(dev, size, usage, use, b);
    } catch (...) {
        destroyBuffer(dev, b);
        throw;
    }
}

Image createImage(const Device& dev, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage,
                  VkImageAspectFlags aspect) {
    Image img;
    try {
        return createImageUnguarded(dev, extent, format, usage, aspect, img);
    } catch (...) {
        destroyImage(dev, img);
        throw;
    }
}

namespace {
Buffer createBufferUnguarded(const Device& dev, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use, Buffer& b) {
    b.size = size;
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size;
    info.usage = usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    VK_CHECK(vkCreateBuffer(dev.device, &info, nullptr, &b.buffer));
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(dev.device, b.buffer, &req);
    VkMemoryPropertyFlags required = 0, preferred = 0;
    switch (use) {
        case MemoryUse::DeviceLocal: preferred = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT; break;
        case MemoryUse::HostVisible:
            required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
            preferred = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
            break;
        case MemoryUse::Readback:
            required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
            preferred = VK_MEMORY_PROPERTY_HOST_CACHED_BIT;
            break;
    }
    VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    alloc.allocationSize = req.size;
    alloc.memoryTypeIndex = findMemoryType(dev, req.memoryTypeBits, required, preferred);
    VK_CHECK(vkAllocateMemory(dev.device, &alloc, nullptr, &b.memory));
    VK_CHECK(vkBindBufferMemory(dev.device, b.buffer, b.memory, 0));
    const VkMemoryPropertyFlags flags = dev.memory.memoryTypes[alloc.memoryTypeIndex].propertyFlags;
    if (flags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) VK_CHECK(vkMapMemory(dev.device, b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped));
    return b;
}
}  // namespace

void destroyBuffer(const Device& dev, Buffer& b) {
    if (b.buffer) vkDestroyBuffer(dev.device, b.buffer, nullptr);
    if (b.memory) vkFreeMemory(dev.device, b.memory, nullptr);
    b = Buffer{};
}

void uploadBuffer(Context& ctx, Buffer& dst, const void* data, VkDeviceSize size) {
    if (size == 0) return;
    if (dst.mapped) {
        std::memcpy(dst.mapped, data, size);
        return;
    }
    Buffer staging = createBuffer(ctx.dev, size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUse::HostVisible);
    try {
        std::memcpy(staging.mapped, data, size);
        VkCommandBuffer cmd = beginOneShot(ctx);
        VkBufferCopy region{0, 0, size};
        vkCmdCopyBuffer(cmd, staging.buffer, dst.buffer, 1, &region);
        submitAndWait(ctx, cmd);
    } catch (...) {
        destroyBuffer(ctx.dev, staging);
        throw;
    }
    destroyBuffer(ctx.dev, staging);
}

Uploader immediateUploader(Context& ctx) {
    Uploader up;
    up.dev = &ctx.dev;
    up.ctx = &ctx;
    return up;
}

Uploader recordedUploader(const Device& dev, VkCommandBuffer cmd) {
    Uploader up;
    up.dev = &dev;
    up.cmd = cmd;
    return up;
}

void upload(Uploader& up, Buffer& dst, const void* data, VkDeviceSize size) {
    if (size == 0) return;
    if (dst.mapped) {
        std::memcpy(dst.mapped, data, size);
        return;
    }
    if (up.ctx) {
        uploadBuffer(*up.ctx, dst, data, size);
        return;
    }
    Buffer staging = createBuffer(*up.dev, size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUse::HostVisible);
    std::memcpy(staging.mapped, data, size);
    up.staging.push_back(staging);
    const VkBufferCopy region{0, 0, size};
    vkCmdCopyBuffer(up.cmd, staging.buffer, dst.buffer, 1, &region);
}

void releaseStaging(Uploader& up) {
    for (Buffer& b : up.staging) destroyBuffer(*up.dev, b);
    up.staging.clear();
}

Buffer createStorageBuffer(Uploader& up, const void* data, size_t bytes, VkBufferUsageFlags extra) {
    const VkDeviceSize size = std::max<VkDeviceSize>(bytes, 16);
    Buffer b = createBuffer(*up.dev, size, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | extra, MemoryUse::DeviceLocal);
    try {
        upload(up, b, data, bytes);
    } catch (...) {
        destroyBuffer(*up.dev, b);
        throw;
    }
    return b;
}

Buffer createStorageBuffer(Context& ctx, const void* data, size_t bytes, VkBufferUsageFlags extra) {
    Uploader up = immediateUploader(ctx);
    return createStorageBuffer(up, data, bytes, extra);
}

namespace {
Image createImageUnguarded(const Device& dev, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage,
                           VkImageAspectFlags aspect, Image& img) {
    img.format = format;
    img.extent = extent;
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = format;
    info.extent = {extent.width, extent.height, 1};
    info.mipLevels = 1;
    info.arrayLayers = 1;
    info.samples = VK_SAMPLE_COUNT_1_BIT;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = usage;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VK_CHECK(vkCreateImage(dev.device, &info, nullptr, &img.image));
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(dev.device, img.image, &req);
    VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    alloc.allocationSize = req.size;
    alloc.memoryTypeIndex = findMemoryType(dev, req.memoryTypeBits, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    VK_CHECK(vkAllocateMemory(dev.device, &alloc, nullptr, &img.memory));
    VK_CHECK(vkBindImageMemory(dev.device, img.image, img.memory, 0));
    VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view.image = img.image;
    view.viewType = VK_IMAGE_VIEW_TYPE_2D;
    view.format = format;
    view.subresourceRange = {aspect, 0, 1, 0, 1};
    VK_CHECK(vkCreateImageView(dev.device, &view, nullptr, &img.view));
    return img;
}
}  // namespace

void destroyImage(const Device& dev, Image& img) {
    if (img.view) vkDestroyImageView(dev.device, img.view, nullptr);
    if (img.image) vkDestroyImage(dev.device, img.image, nullptr);
    if (img.memory) vkFreeMemory(dev.device, img.memory, nullptr);
    img = Image{};
}

}  // namespace svgen::vk
