// libFuzzer target: the KHR_draco_mesh_compression stream decoder (samples/gltf_draco.h) with
// the primitive's declared counts drawn from the input. Layout: bytes 0-3 declared points, 4-7
// declared indices (little endian, each mod 2^20), byte 8 POSITION's unique id; the rest is
// the Draco stream. A decode must match the declared counts exactly with every index in range,
// or be refused with a one-line LoadError. Debian's Draco is not instrumented: the fuzzer sees
// svgen's checks around it, and Draco's own crashes only as crashes.
#include <cstdlib>
#include <cstring>

#include "samples/gltf_draco.h"
#include "samples/load_guard.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace svgen::gltf;
    if (size < 9) return 0;
    uint32_t points = 0, indices = 0;
    std::memcpy(&points, data, 4);
    std::memcpy(&indices, data + 4, 4);
    DracoDeclared declared;
    declared.points = points % (1u << 20);
    declared.indices = indices % (1u << 20);
    declared.attributes["POSITION"] = {data[8], 3};
    try {
        const DracoMesh mesh = decodeDracoStream(data + 9, size - 9, declared, "fuzz");
        if (mesh.points != declared.points || mesh.indices.size() != declared.indices) std::abort();
        if (mesh.attributes.at("POSITION").size() != 3 * mesh.points) std::abort();
        for (uint32_t i : mesh.indices)
            if (i >= mesh.points) std::abort();
    } catch (const svgen::LoadError& e) {
        if (std::strchr(e.what(), '\n') || !*e.what()) std::abort();
    }
    return 0;
}
