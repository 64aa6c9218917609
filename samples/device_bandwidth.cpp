#include "device_bandwidth.h"

#include <algorithm>
#include <vector>

#include "../compute/generator.h"
#include "../compute/vk/buffer.h"
#include "../compute/vk/calls.h"
#include "../compute/vk/check.h"
#include "../compute/vk/pipeline.h"

namespace svgen::cli {

DeviceBandwidth measureDeviceBandwidth(vk::Context& ctx, uint64_t bytes) {
    DeviceBandwidth out;
    const vk::Device& dev = ctx.dev;
    uint32_t families = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(dev.physical, &families, nullptr);
    std::vector<VkQueueFamilyProperties> props(families);
    vkGetPhysicalDeviceQueueFamilyProperties(dev.physical, &families, props.data());
    if (props[dev.queueFamily].timestampValidBits == 0) return out;
    const uint32_t texels = uint32_t(std::min<uint64_t>(bytes / 16, dev.properties.limits.maxTexelBufferElements));
    if (texels == 0) return out;
    out.bytes = uint64_t(texels) * 16;

    vk::Buffer data = vk::createBuffer(dev, out.bytes, VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT, vk::MemoryUse::DeviceLocal);
    vk::Buffer sink = vk::createBuffer(dev, 16, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUse::DeviceLocal);
    VkBufferView view = VK_NULL_HANDLE;
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkPipeline pipeline = VK_NULL_HANDLE;
    VkQueryPool pool = VK_NULL_HANDLE;
    const auto cleanup = [&] {
        if (pool) vkDestroyQueryPool(dev.device, pool, nullptr);
        vk::destroyPipelines(dev, {pipeline}, layout, setLayout);
        if (view) vkDestroyBufferView(dev.device, view, nullptr);
        vk::destroyBuffer(dev, data);
        vk::destroyBuffer(dev, sink);
    };
    try {
        VkBufferViewCreateInfo vi{VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO};
        vi.buffer = data.buffer;
        vi.format = VK_FORMAT_R32G32B32A32_UINT;
        vi.range = out.bytes;
        VK_CHECK(vkCreateBufferView(dev.device, &vi, nullptr, &view));
        const VkDescriptorSetLayoutBinding bindings[2] = {
            {0, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
            {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr}};
        VkDescriptorSetLayoutCreateInfo li{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
        li.flags = VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR;
        li.bindingCount = 2;
        li.pBindings = bindings;
        VK_CHECK(vkCreateDescriptorSetLayout(dev.device, &li, nullptr, &setLayout));
        layout = vk::createPipelineLayout(dev, setLayout, 8, VK_SHADER_STAGE_COMPUTE_BIT);
        pipeline = vk::createComputePipeline(dev, layout, "stream_read.comp");
        VkQueryPoolCreateInfo qi{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
        qi.queryType = VK_QUERY_TYPE_TIMESTAMP;
        qi.queryCount = 2;
        VK_CHECK(vkCreateQueryPool(dev.device, &qi, nullptr, &pool));

        VkCommandBuffer fill = vk::beginOneShot(ctx);
        vkCmdFillBuffer(fill, data.buffer, 0, out.bytes, 0x5bd1e995u);
        vk::submitAndWait(ctx, fill);

        const uint32_t params[2] = {texels, (texels + 7) / 8};  // eight fetches an invocation, a grid-width apart
        const Grid grid = gridFor(params[1]);
        const VkDescriptorBufferInfo sinkInfo{sink.buffer, 0, VK_WHOLE_SIZE};
        VkWriteDescriptorSet writes[2] = {{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET}, {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET}};
        writes[0].dstBinding = 0, writes[0].descriptorCount = 1, writes[0].descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER;
        writes[0].pTexelBufferView = &view;
        writes[1].dstBinding = 1, writes[1].descriptorCount = 1, writes[1].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        writes[1].pBufferInfo = &sinkInfo;
        const double tick = dev.properties.limits.timestampPeriod * 1e-9;
        for (int run = 0; run < 6; ++run) {  // the first warms up
            VkCommandBuffer cmd = vk::beginOneShot(ctx);
            vkCmdResetQueryPool(cmd, pool, 0, 2);
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
            dev.cmdPushDescriptorSet(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 0, 2, writes);
            vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(params), params);
            vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool, 0);
            vkCmdDispatch(cmd, grid.x, grid.y, 1);
            vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool, 1);
            vk::submitAndWait(ctx, cmd);
            uint64_t t[2];
            VK_CHECK(vkGetQueryPoolResults(dev.device, pool, 0, 2, sizeof(t), t, 8, VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
            const double s = double(t[1] - t[0]) * tick;
            if (run > 0 && s > 0.0) out.gbps = std::max(out.gbps, double(out.bytes) / s / 1e9);
        }
    } catch (...) {
        vkDeviceWaitIdle(dev.device);
        cleanup();
        throw;
    }
    cleanup();
    return out;
}

}  // namespace svgen::cli
