// The frame an embedding renderer records with svgen's public API (compute/svgen.h): the scene's
// positions in its own VkBuffer, record() for every light at once, then per light, in its own
// dynamic-rendering pass: the depth pre-pass, the stencil count of that light's volumes and the
// shadow mask, read back into host memory.
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include <svgen/compute/mesh.h>
#include <svgen/compute/svgen.h>

#include "caller_device.h"

namespace embed {

// Everything the frame needs, made once: svgen's context, mesh (uploaded), volumes and stencil
// pass, and the caller's position buffer, depth/stencil and mask images, read-back buffer and
// timestamp queries. draw() then draws the same frame as often as wanted. Throws svgen::Error or
// DeviceError.
class ShadowMasks {
public:
    ShadowMasks(const CallerDevice& dev, const svgen::TriangleMesh& scene, const svgen::View& view, const std::vector<svgen::Light>& lights,
                const svgen::PartPolicy& policy, const svgen::RecordParams::Cuts& cuts = {});
    ~ShadowMasks();  // waits for the device
    ShadowMasks(const ShadowMasks&) = delete;
    ShadowMasks& operator=(const ShadowMasks&) = delete;

    // Draws the frame: record, submit, wait for its fence. Streams that overflow are grown and the
    // frame redrawn (a few tries, then DeviceError). Returns the frame's GPU time in milliseconds,
    // measured as `svgen render` measures frameMs (raster/renderer.cpp): two timestamps at
    // VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT in the frame's command buffer, one before its first
    // work (the depth pre-pass, then svgen's record()) and one after the last light's rendering
    // pass ends, before that light's mask copy; an overflowed try is not counted, the redrawn frame
    // is. Negative when the queue family has no timestamps (svgen render then reports null).
    double draw();

    // The masks of the last frame drawn, one per light, width x height bytes, row 0 at the top,
    // in the mask contract of raster/image.h (0 shadow or facing away, 255 lit, 128 no geometry).
    std::vector<std::vector<uint8_t>> masks() const;

    // The mesh svgen drew: its triangles after welding (svgen render's stats "triangles").
    uint32_t triangles() const;

    // svgen::collect's status of the last frame drawn (per slot: silhouettes, tile culling's split
    // and dropped triangles); its slots are valid until the next frame is drawn.
    const svgen::FrameStatus& status() const;

    struct State;

private:
    std::unique_ptr<State> s_;
};

}  // namespace embed
