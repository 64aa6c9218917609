// Builds against the installed package with the public header alone (compute/svgen.h compiles on
// its own, svgen::svgen links), and checks what needs no device: the device requirements, and a
// clear error from createContext without one. The header's svgen includes are counted by
// run.cmake (at most 3).
#include <svgen/compute/svgen.h>

#include <cstdio>
#include <cstring>

int main() {
    const std::vector<const char*> exts = svgen::requiredDeviceExtensions();
    VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceFeatures2 f2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f13};
    svgen::requireFeatures(f2, f13);
    bool ok = exts.size() == 1 && std::strcmp(exts[0], VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME) == 0 && f13.dynamicRendering;
    const svgen::PartPolicy policy;  // the public policy types come with the header
    ok = ok && policy.rule == svgen::VolumeRule::Auto;
    try {
        svgen::createContext(svgen::DeviceInfo{});  // no device: a clear error, not a crash
        ok = false;
    } catch (const svgen::Error& err) {
        std::printf("createContext without a device: %s\n", err.what());
    }
    std::printf("public header: %s\n", ok ? "ok" : "WRONG");
    return ok ? 0 : 1;
}
