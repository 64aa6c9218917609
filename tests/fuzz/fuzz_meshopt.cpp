// libFuzzer target: the EXT_/KHR_meshopt_compression stream decoder (samples/gltf_meshopt.h)
// with the extension's parameters drawn from the input. Layout: byte 0 mode (mod 3), byte 1
// filter (mod 4), byte 2 byteStride, bytes 3-6 count (little endian), byte 7 bit 0 KHR; the
// rest is the compressed stream. Every input must either decode to exactly count * byteStride
// bytes or be refused with a one-line LoadError; anything else (another exception, a crash, a
// sanitizer report) is a finding. Debian's meshoptimizer is not instrumented: what this covers
// is svgen's side, the checks before and around the decoder.
#include <cstdlib>
#include <cstring>

#include "samples/gltf_meshopt.h"
#include "samples/load_guard.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace svgen::gltf;
    if (size < 8) return 0;
    MeshoptStream s;
    s.mode = MeshoptMode(data[0] % 3);
    s.filter = MeshoptFilter(data[1] % 4);
    s.stride = data[2];
    uint32_t count = 0;
    std::memcpy(&count, data + 3, 4);
    s.count = count;
    s.khr = data[7] & 1;
    try {
        const std::vector<unsigned char> out = decodeMeshoptStream(data + 8, size - 8, s, uint64_t(64) << 20, "fuzz");
        if (out.size() != s.count * s.stride) std::abort();
    } catch (const svgen::LoadError& e) {
        if (std::strchr(e.what(), '\n') || !*e.what()) std::abort();
    }
    return 0;
}
