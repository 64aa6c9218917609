// Builds against the installed headers and library: a hand-drawn tetrahedron welded and turned
// into an edge buffer, the generator's headers and the public API (svgen.h) compiled and linked
// standalone. Exit 0 when the adjacency is what a closed tetrahedron has and the API names its
// device requirements.
#include <svgen/compute/adjacency.h>
#include <svgen/compute/generator.h>
#include <svgen/compute/svgen.h>
#include <svgen/raster/renderer.h>

#include <cstring>

#include <cstdio>

int main() {
    svgen::TriangleMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    m.indices = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
    const svgen::TriangleMesh welded = svgen::weldPositions(m);
    const svgen::EdgeBuffer e = svgen::buildEdgeBuffer(welded);
    const std::vector<const char*> exts = svgen::requiredDeviceExtensions();
    VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceFeatures2 f2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f13};
    svgen::requireFeatures(f2, f13);
    bool ok = e.edges.size() == 6 && e.closedParts == 1 && e.openParts == 0 && e.boundaryEdges == 0;
    ok = ok && exts.size() == 1 && std::strcmp(exts[0], VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME) == 0 && f13.dynamicRendering;
    try {
        svgen::createContext(svgen::DeviceInfo{});  // no device: a clear error, not a crash
        ok = false;
    } catch (const svgen::Error& err) {
        std::printf("createContext without a device: %s\n", err.what());
    }
    std::printf("%zu edges, %u closed part(s): %s\n", e.edges.size(), e.closedParts, ok ? "ok" : "WRONG");
    return ok ? 0 : 1;
}
