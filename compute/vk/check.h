#pragma once
#include <vulkan/vulkan.h>

#include <string>

#include "../error.h"

namespace svgen::vk {

struct VulkanError : Error {
    using Error::Error;
};

// No device matches what was asked for (a usage problem rather than a device failure).
struct NoSuitableDevice : VulkanError {
    using VulkanError::VulkanError;
};

const char* resultName(VkResult r);
[[noreturn]] void fail(VkResult r, const char* call, const char* file, int line);

}  // namespace svgen::vk

// Reports the failing call, its VkResult, file and line as a svgen::vk::VulkanError.
#define VK_CHECK(call)                                                                 \
    do {                                                                               \
        VkResult vk_check_result_ = (call);                                            \
        if (vk_check_result_ != VK_SUCCESS) ::svgen::vk::fail(vk_check_result_, #call, __FILE__, __LINE__); \
    } while (0)
