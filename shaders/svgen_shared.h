// Buffer layouts and limits shared by the C++ host code and the GLSL kernels: what every stage
// shares (the index encoding, DrawIndexed) and the generator's own layouts. The stencil stage's are
// in stencil_layout.h, the CLI's passes' in cli/cli_shared.h. The C++ side static_asserts every
// size and offset (compute/gpu_layout.h, raster/stencil_gpu_layout.h,
// samples/render/cli_gpu_layout.h), so the two cannot drift.
//
// Index encoding of generated volume geometry (Doom 3's doubled-vertex idea without doubling the
// vertex buffer): an index i < SVGEN_FAR_BIT names mesh vertex i at w = 1; i | SVGEN_FAR_BIT names
// the same vertex extruded away from the light to infinity (w = 0). The vertex shader pulls
// positions from a storage buffer and applies the extrusion, so near caps and the depth pre-pass
// run the same transform code on the same floats. i | SVGEN_FAR_BIT | SVGEN_TRUNC_BIT (only where
// RecordParams::farNormals asks for it): the same, whose ray leaves through the plane given there,
// so a vertex shader may stop it on that plane (or clear the bit: the same far vertex at w = 0).
// Every quad keeps its shape either way: one with a single such vertex comes as three triangles
// through both of its forms.
#ifndef SVGEN_SHARED_H
#define SVGEN_SHARED_H
#include "layout_prelude.h"

#ifdef __cplusplus
namespace svgen::gpu {
#endif

SVGEN_CONST uint SVGEN_GROUP_SIZE = 64u;
SVGEN_CONST uint SVGEN_FAR_BIT = 0x80000000u;
SVGEN_CONST uint SVGEN_TRUNC_BIT = 0x40000000u;  // vertex ids stay below it
// Edge-triangle reference: (triangle << 1) | SVGEN_EDGE_REVERSED when the triangle traverses the
// edge from v1 to v0 (against the edge's canonical direction).
SVGEN_CONST uint SVGEN_EDGE_REVERSED = 1u;
// Per-triangle flags (adjacency output).
SVGEN_CONST uint SVGEN_TRI_CLOSED = 1u;  // part of a closed, consistently oriented 2-manifold part
// Facing codes written by the facing kernel.
SVGEN_CONST uint SVGEN_FACING_BACK = 0u;
SVGEN_CONST uint SVGEN_FACING_FRONT = 1u;
SVGEN_CONST uint SVGEN_FACING_NONE = 2u;  // zero area or light in the triangle's plane: casts nothing
// Host-side generator flags, turned into one mode word per part (uniformPartModes).
SVGEN_CONST uint SVGEN_GEN_CAPS = 1u;        // emit near/far caps (z-fail); z-pass needs none
SVGEN_CONST uint SVGEN_GEN_OPEN_FORM = 2u;   // ignore SVGEN_TRI_CLOSED: every triangle casts
// Per-part, per-light mode words the kernels read (partMode buffer).
SVGEN_CONST uint SVGEN_PART_ZFAIL = 1u;  // caps, and sides into the z-fail stream; else z-pass stream
SVGEN_CONST uint SVGEN_PART_OPEN = 2u;   // every triangle casts even if the part is closed (light inside it)
SVGEN_CONST uint SVGEN_PART_SKIP = 4u;   // its volume misses the view frustum: emits nothing
SVGEN_CONST uint SVGEN_MAX_LIGHTS = 16u;
// How a side of multiplicity 2 counts twice (GenParams::sideDoubling; svgen::SideDoubling).
SVGEN_CONST uint SVGEN_SIDES_TWICE = 0u;     // written twice into the single draws
SVGEN_CONST uint SVGEN_SIDES_AUTO = 1u;      // written once; per light a stencil doubling or a second instance, the cheaper
SVGEN_CONST uint SVGEN_SIDES_DOUBLING = 2u;  // written once; always the stencil doubling
// Descriptor bindings, named once for GLSL (layout(binding = ...)) and C++ (the set layouts).
// Generation kernels (shaders/generator_common.glsl, compute/generator.cpp):
SVGEN_CONST uint SVGEN_GEN_LIGHTS = 0u;           // uniform GenLight[SVGEN_MAX_LIGHTS]
SVGEN_CONST uint SVGEN_GEN_POSITIONS = 1u;        // uniform texel buffer, RGBA32F
SVGEN_CONST uint SVGEN_GEN_TRIANGLES = 2u;        // uniform texel buffer, RGBA32UI (a, b, c, part)
SVGEN_CONST uint SVGEN_GEN_UNUSED = 3u;           // free
SVGEN_CONST uint SVGEN_GEN_PART_LIGHTS = 4u;      // uniform texel buffer, RG32UI: PartLight (capBase, flags)
SVGEN_CONST uint SVGEN_GEN_ADJACENCY = 5u;        // uniform texel buffer, RGBA32UI
SVGEN_CONST uint SVGEN_GEN_FAN_EDGES = 6u;        // storage GpuEdge[]
SVGEN_CONST uint SVGEN_GEN_FAN_REFS = 7u;         // storage uint[]
SVGEN_CONST uint SVGEN_GEN_CODES = 8u;            // storage uint[] (written by the triangle kernel)
SVGEN_CONST uint SVGEN_GEN_COUNTERS = 9u;         // storage GenCounters[]
SVGEN_CONST uint SVGEN_GEN_OUT_INDICES = 10u;     // storage, an array of SVGEN_MAX_LIGHTS index streams
SVGEN_CONST uint SVGEN_GEN_SILHOUETTES = 11u;     // storage uvec4[] (the silhouette list)
SVGEN_CONST uint SVGEN_GEN_CODE_TEXELS = 12u;     // uniform texel buffer, R32UI view of the codes
SVGEN_CONST uint SVGEN_GEN_SILHOUETTE_TEXELS = 13u;  // uniform texel buffer, RGBA32UI view of the list
SVGEN_CONST uint SVGEN_GEN_BINDINGS = 14u;
struct GpuEdge {
    uint v0;         // canonical: v0 < v1
    uint v1;
    uint triOffset;  // first entry in the edge-triangle list
    uint triCount;   // 1: boundary, 2: manifold, >= 3: non-manifold
};

struct DrawIndexed {  // VkDrawIndexedIndirectCommand
    uint indexCount;
    uint instanceCount;
    uint firstIndex;
    int vertexOffset;
    uint firstInstance;
};

// Written by the kernels, one per light: the indexed draws the stencil pass consumes — z-fail
// volumes (with caps) at [0, zfailCapacity) and z-pass volumes at [zfailCapacity, zfailCapacity +
// zpassCapacity) of the light's index buffer. The z-fail stream starts with its fixed cap slots and
// appends single sides after them. Unless GenParams::sideDoubling is SVGEN_SIDES_TWICE, a z-pass
// side of multiplicity 2 (an open part's edge between a light-facing and a back-facing triangle)
// whose facing from the eye is clear is written once, from a stream's end downwards: those that
// count up (front-facing) at the z-pass stream's end, those that count down (back-facing) at the
// z-fail stream's end (raster/stencil_doubling.h says how they count twice). Every other side is
// written as often as it counts. required* count every index the kernels wanted. When a stream
// needs more than its capacity, nothing was written out of bounds but it has holes, so every
// draw is emptied and overflow is 1: the host regenerates the frame with bigger streams.
struct DrawIndirect {  // VkDrawIndirectCommand
    uint vertexCount;
    uint instanceCount;
    uint firstVertex;
    uint firstInstance;
};

// Stencil doubling bounds: NDC in [-1, 1] quantised to 16 bits, SVGEN_NDC_STEPS steps.
SVGEN_CONST uint SVGEN_NDC_STEPS = 65535u;

struct GenCounters {
    DrawIndexed zfail;        // caps and single sides
    DrawIndexed zpass;        // single sides
    // The sides written once for two: counting up (at the z-pass stream's end) and down (at the
    // z-fail stream's end). Drawn either by the parity draws, once each (instanceCount 1), with
    // the z-pass ops through write mask 0xfe between the bit passes, or by the twice draws, the
    // same ranges with instanceCount 2 and the z-pass pipeline; finalize gives the other pair 0
    // instances.
    DrawIndexed upParity;
    DrawIndexed downParity;
    DrawIndexed upTwice;
    DrawIndexed downTwice;
    uint requiredZFail;    // single indices (after finalize: all the z-fail stream needs, caps and doubles included)
    uint requiredZPass;    // single indices (after finalize: all the z-pass stream needs)
    uint doubleUp;         // indices of sides written once for two, counting up (z-pass stream's end)
    uint doubleDown;       // and counting down (z-fail stream's end)
    uint silhouetteEdges;  // edges with m != 0
    uint sideTriangles;    // of the volume, multiplicity counted: a side drawn once for two counts twice
    uint capTriangles;     // cap slots / 3: placeholders (a, a, a) included
    uint overflow;
    // The stencil doubling's rectangle draw: 6 vertices (two triangles over doublingRect) when the
    // light has sides drawn once for two and draws them by parity, else 0 (raster/stencil_doubling.h).
    DrawIndirect doubling;
    uint pad4;
    uint pad5;
    // Screen bounds of those sides while they are appended: (SVGEN_NDC_STEPS - min x, same for y,
    // max x, max y) in quantised NDC, kept by atomicMax from the zeroed counters.
    uvec4 doublingBounds;
    vec4 doublingRect;  // NDC (x0, y0, x1, y1) the doubling covers, a superset of those sides' pixels
    uint silhouettesRequired;  // entries the silhouette list needed (all slots of the dispatch alike)
    uint pad3;
    uint pad1;
    uint pad2;
};

// Generation layout (compute/generation_layout.h). Triangles are reordered so that every part is
// one contiguous range ("generator order"); all triangle ids below are in that order.
// Pair edge (one or two triangles, 8 bytes, Doom 3 BFG's compact record): x = (t0 << 2) | k0, the
// edge k0 of t0, running from its vertex k0 to vertex (k0 + 1) % 3; y = (t1 << 1) | 1 when t1 runs
// it the same way as t0, (t1 << 1) when the other way, or SVGEN_NO_TRIANGLE for a boundary edge.
// Edges with three or more triangles are fan edges: GpuEdge + refs (t << 1) | SVGEN_EDGE_REVERSED.
SVGEN_CONST uint SVGEN_NO_TRIANGLE = 0xffffffffu;
// Triangle adjacency (uvec4, generator order): component k (0..2) is the third vertex of the
// neighbour across t's edge k (t's vertex k to vertex (k + 1) % 3), or 0 where there is none; w
// holds SVGEN_ADJ_EDGE_BITS per edge k at bit SVGEN_ADJ_EDGE_BITS * k: OWNED when t reports the
// edge (the first triangle of a pair edge, or a boundary edge; never a fan edge), PAIR when it has
// a neighbour, SAME when the neighbour runs the edge the same way as t, and K1, the neighbour's own
// number for the edge, so the neighbour's vertex order is rebuilt exactly.
SVGEN_CONST uint SVGEN_ADJ_OWNED = 1u;
SVGEN_CONST uint SVGEN_ADJ_PAIR = 2u;
SVGEN_CONST uint SVGEN_ADJ_SAME = 4u;
SVGEN_CONST uint SVGEN_ADJ_K1_SHIFT = 3u;  // 2 bits
SVGEN_CONST uint SVGEN_ADJ_EDGE_BITS = 8u;
// Triangle code word, written by the triangle kernel: 2 bits per light l at bit 2l, the triangle's
// casting weight c(t) for that light (0, +1 or -1).
SVGEN_CONST uint SVGEN_WEIGHT_ZERO = 0u;
SVGEN_CONST uint SVGEN_WEIGHT_PLUS = 1u;
SVGEN_CONST uint SVGEN_WEIGHT_MINUS = 2u;
// What one light does with one part (PartLight.flags, or GenLight.flags when every part agrees).
SVGEN_CONST uint SVGEN_LIGHT_ZFAIL = 1u;        // caps in fixed slots; sides into the z-fail stream
SVGEN_CONST uint SVGEN_LIGHT_CLOSED_FORM = 2u;  // closed part, light outside: only light-facing triangles cast
SVGEN_CONST uint SVGEN_LIGHT_SKIP = 4u;         // culled: casts nothing
// A cap slot that casts nothing (zero area, or the light in the triangle's plane) holds the
// placeholder (a, a, a): no area, no fragments.
// Silhouette list (temp, uvec4 entries): words [0, 4) = count, then the indirect dispatch (x, y, z)
// of the side kernel; from word SVGEN_SILHOUETTE_LIST on, one entry per edge with m != 0 for some
// light: (a, b, c0, c1) for a pair or boundary edge (shaders/generate_triangles.comp; c0 is the
// triangle id when the parts are mixed), (fan edge, SVGEN_NO_TRIANGLE, 0, 0) for a fan edge.
SVGEN_CONST uint SVGEN_SILHOUETTE_LIST = 4u;

// Per (part, light), generator order: the caps of triangle t sit at capBase + t * stride, stride
// 3 (closed form) or 6 (open form) for z-fail parts; z-pass and skipped parts have none.
struct PartLight {
    int capBase;
    uint flags;
};

// One light of a dispatch (uniform buffer, std140: 112 bytes).
struct GenLight {
    vec4 position;  // homogeneous
    int capBase;    // when GenParams.mixedParts == 0: every part's PartLight is (capBase, flags)
    uint flags;
    uint capSlots;  // indices of the fixed cap region at the start of the light's z-fail stream
    uint viewKnown; // 1: clipFromObject, eye and GenParams::ndcMargin* hold; 0: no side is written once for two
    mat4 clipFromObject;  // the slot's view-projection times model (object space to clip space)
    uint group;     // slots counted into one stencil (the caller's light) share it: they double together
    uint pad0;
    uint pad1;
    uint pad2;
    vec4 eye;       // the camera position in object space (w = 1), for the facing of the sides written once
    vec4 farNormal; // w = 1: object-space normal of the plane z-pass far vertices may stop on (SVGEN_TRUNC_BIT)
};

// Push constants of the generation kernels.
struct GenParams {
    uint triangleCount;
    uint pairEdgeCount;
    uint fanEdgeCount;
    uint zfailCapacity;   // per light: indices of the z-fail stream (caps, then sides), from 0
    uint zpassCapacity;   // per light: indices of the z-pass stream, which starts at zfailCapacity
    uint positionStride;  // floats between consecutive vertices in the position buffer
    uint lightCount;
    uint mixedParts;      // 1: per-triangle part lookups in the PartLight table [part * lightCount + l]
    uint sideDoubling;    // SVGEN_SIDES_*: how a side of multiplicity 2 counts twice
    float ndcMarginX;     // the stencil doubling's safety margin around its bounds: 2 pixels, in NDC
    float ndcMarginY;
    uint viewportPixels;  // width | height << 16 where views are known, else 0
    uint silhouetteCapacity;  // entries the silhouette list holds after its header
};

// Push constants of shaders/gather_positions.comp (public API, per-frame positions).
struct GatherParams {
    uint wordOffset;   // of vertex 0 in the bound range, in 4-byte words
    uint strideWords;
    uint vertexCount;  // welded vertices
    uint pad0;
};

#ifdef __cplusplus
}  // namespace svgen::gpu
#endif
#endif
