// The frame an embedding renderer records with svgen's public API (compute/svgen.h): the scene's
// positions in its own VkBuffer, record() for every light at once, then per light, in its own
// dynamic-rendering pass: the depth pre-pass, the stencil count of that light's volumes and the
// shadow mask, read back into host memory.
#pragma once
#include <cstdint>
#include <vector>

#include <svgen/compute/mesh.h>
#include <svgen/compute/svgen.h>

#include "caller_device.h"

namespace embed {

// One mask per light, width x height bytes, row 0 at the top, in the mask contract of
// raster/image.h (0 shadow or facing away, 255 lit, 128 no geometry). Streams that overflow are
// grown and the frame redrawn. Throws svgen::Error or DeviceError.
std::vector<std::vector<uint8_t>> drawShadowMasks(const CallerDevice& dev, const svgen::TriangleMesh& scene, const svgen::View& view,
                                                  const std::vector<svgen::Light>& lights, const svgen::PartPolicy& policy);

}  // namespace embed
