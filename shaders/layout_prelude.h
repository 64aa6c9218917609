// What a layout header shared by C++ and GLSL needs on the C++ side: the GLSL scalar and vector
// types it names, and SVGEN_CONST for its constants. svgen's layouts (svgen_shared.h,
// stencil_layout.h) and the CLI's (cli/cli_shared.h, cli/deform_layout.h) start from it.
#ifndef SVGEN_LAYOUT_PRELUDE_H
#define SVGEN_LAYOUT_PRELUDE_H

#ifdef __cplusplus
#include <cstdint>
namespace svgen::gpu {
typedef uint32_t uint;
struct vec4 { float x, y, z, w; };
struct uvec4 { uint32_t x, y, z, w; };
struct mat4 { float m[16]; };
}  // namespace svgen::gpu
#define SVGEN_CONST static constexpr
#else
#define SVGEN_CONST const
#endif

#endif
