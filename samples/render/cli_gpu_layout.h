// C++ view of shaders/cli/cli_shared.h (the CLI's raster passes' layouts) with compile-time checks
// against the std430 / push-constant layouts the GLSL side declares.
#pragma once
#include <cstddef>

#include "../../compute/svgen.h"
#include "../../shaders/cli/cli_shared.h"

namespace svgen::gpu {
static_assert(sizeof(RasterParams) == 128, "push constants must stay within the guaranteed 128 bytes");
static_assert(offsetof(RasterParams, light) == 64);
static_assert(offsetof(RasterParams, eye) == 96);
static_assert(offsetof(RasterParams, positionStride) == 112);
static_assert(SVGEN_RASTER_LIGHT + 1 == SVGEN_RASTER_BUFFERS);
static_assert(sizeof(LightShading) == 32, "two vec4 in std430");
static_assert(SVGEN_CLI_FAR_BIT == kFarBit && SVGEN_CLI_TRUNC_BIT == kTruncBit, "svgen.h's index bits");
static_assert(SVGEN_CLI_CLIP_FAR == kClipFar && SVGEN_CLI_CLIP_NEAR == kClipNear && 1u << SVGEN_CLI_CLIP_BOX_SHIFT == kClipBoxMin &&
                  2u << SVGEN_CLI_CLIP_BOX_SHIFT == kClipBoxMax,
              "svgen.h's StreamClip flags");
static_assert((SVGEN_CLI_CLIP_BOX_MASK & (SVGEN_CLI_TRUNC_MASK | SVGEN_CLI_PIN_FAR | SVGEN_CLI_CLIP_FAR | SVGEN_CLI_CLIP_NEAR)) == 0,
              "the raster flags do not overlap");
}  // namespace svgen::gpu
