// Links svgen::svgen alone and uses the public API without a device: the extension it names, and a
// clear error (not a crash) for a context without one. Exit 0 when both hold.
#include <svgen/compute/svgen.h>

#include <cstdio>
#include <cstring>

int main() {
    const std::vector<const char*> exts = svgen::requiredDeviceExtensions();
    bool ok = exts.size() == 1 && std::strcmp(exts[0], VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME) == 0;
    try {
        svgen::createContext(svgen::DeviceInfo{});
        ok = false;
    } catch (const svgen::Error& e) {
        std::printf("createContext without a device: %s\n", e.what());
    }
    return ok ? 0 : 1;
}
