// bench-generation: how fast a compute kernel on the device streams memory it reads once, the
// floor the generation kernels face on that device (on lavapipe, the CPU running shader code;
// the CPU's own floor is bench-generation's streaming loop).
#pragma once
#include <cstdint>

#include "../compute/vk/context.h"

namespace svgen::cli {

struct DeviceBandwidth {
    double gbps = 0.0;  // best of five runs; 0 when the device has no timestamps
    uint64_t bytes = 0; // read per run
};

// Reads `bytes` (rounded down to whole 16-byte texels, capped by maxTexelBufferElements) through
// a uniform texel buffer, timed by GPU timestamps.
DeviceBandwidth measureDeviceBandwidth(vk::Context& ctx, uint64_t bytes);

}  // namespace svgen::cli
