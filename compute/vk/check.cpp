#include "check.h"

#include <sstream>

namespace svgen::vk {

const char* resultName(VkResult r) {
    switch (r) {
#define SVGEN_RESULT(x) case x: return #x;
        SVGEN_RESULT(VK_NOT_READY) SVGEN_RESULT(VK_TIMEOUT) SVGEN_RESULT(VK_INCOMPLETE)
        SVGEN_RESULT(VK_ERROR_OUT_OF_HOST_MEMORY) SVGEN_RESULT(VK_ERROR_OUT_OF_DEVICE_MEMORY)
        SVGEN_RESULT(VK_ERROR_INITIALIZATION_FAILED) SVGEN_RESULT(VK_ERROR_DEVICE_LOST)
        SVGEN_RESULT(VK_ERROR_MEMORY_MAP_FAILED) SVGEN_RESULT(VK_ERROR_LAYER_NOT_PRESENT)
        SVGEN_RESULT(VK_ERROR_EXTENSION_NOT_PRESENT) SVGEN_RESULT(VK_ERROR_FEATURE_NOT_PRESENT)
        SVGEN_RESULT(VK_ERROR_INCOMPATIBLE_DRIVER) SVGEN_RESULT(VK_ERROR_TOO_MANY_OBJECTS)
        SVGEN_RESULT(VK_ERROR_FORMAT_NOT_SUPPORTED) SVGEN_RESULT(VK_ERROR_UNKNOWN)
#undef SVGEN_RESULT
        default: return "VkResult";
    }
}

void fail(VkResult r, const char* call, const char* file, int line) {
    std::ostringstream s;
    s << call << " failed with " << resultName(r) << " (" << int(r) << ") at " << file << ":" << line;
    throw VulkanError(s.str());
}

}  // namespace svgen::vk
