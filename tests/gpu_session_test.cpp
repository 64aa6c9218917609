// The CLI's session (samples/gpu_session.h): with validation on, any finding fails the command
// with status 4, objects still alive when the device is destroyed (leaks) included.
#include <gtest/gtest.h>

#include "../compute/vk/buffer.h"
#include "../samples/gpu_session.h"

namespace svgen::test {
namespace {

TEST(GpuSession, CleanTeardownKeepsTheStatus) {
    cli::GpuSession gpu("", true);
    vk::Buffer b = vk::createBuffer(gpu.context().dev, 256, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUse::DeviceLocal);
    vk::destroyBuffer(gpu.context().dev, b);
    EXPECT_EQ(gpu.exitStatus(3), 3);
}

TEST(GpuSession, AnObjectLeftAliveFailsTheCommandAtTeardown) {
    cli::GpuSession gpu("", true);
    const vk::Buffer leaked = vk::createBuffer(gpu.context().dev, 256, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUse::DeviceLocal);
    ASSERT_NE(leaked.buffer, VkBuffer(VK_NULL_HANDLE));
    EXPECT_EQ(gpu.reportValidation(), 0u);  // nothing is wrong while the device lives
    EXPECT_EQ(gpu.exitStatus(0), 4);        // its destruction reports the buffer
}

}  // namespace
}  // namespace svgen::test
