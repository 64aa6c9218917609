// Fill cuts: the stencil pass may skip volume fragments that can never change a count a visible
// pixel reads, and stay exact. Three cuts, each switchable (FillCutSettings::scissorVolumes,
// clipVolumeDepth, clipVolumeBox), all only for GPU volumes (auto, zfail, zpass).
//
// Why they are exact. A visible pixel reads the stencil count of its visible point p, and p lies
// in the receivers' bounds S (the scene bounds): nothing else is ever drawn in the light pass.
//
// Per-light scissor (one rectangle per stream). A part's contribution to the count at p is the
// winding number of its volume around p (z-fail: crossings behind p; z-pass: crossings in front
// of p, which equal the winding number because the near-rectangle test only gives z-pass to parts
// whose volume misses the near plane). That is zero outside E(P), the set of rays leaving the
// part's box away from the light: a convex set containing every triangle's prism. So a pixel
// whose count is not zero sees a point of E(P) ∩ S ∩ frustum for some drawn part P. Outside the
// union of those projections every fragment belongs to a count that sums to zero, so dropping all
// of them at a pixel leaves the right count (zero); inside, nothing is dropped. E(P) ∩ S ∩ frustum
// is a convex polytope given by half-spaces — S's faces, the frustum's, the box faces the light
// sees (rays away from the light go inward there) and the planes through a box edge and the light
// (containing the light direction) that have the whole box on one side — so its projection is
// bounded by the projections of its vertices (every triple of planes, kept when inside all the
// others). Every tolerance widens: S and the frustum are padded, vertices slightly outside are
// kept, and the rectangle grows by two pixels.
//
// Depth clip (gl_ClipDistance in shaders/volume.vert). Visible surfaces lie in S, so their view
// depth is within [Dmin, Dmax] over S's corners. A z-pass fragment changes the stencil only when
// it is nearer than the visible surface, so nothing past Dmax ever does: the z-pass stream is
// clipped at a plane just beyond Dmax. A z-fail fragment changes it only when it is behind the
// visible surface (or behind nothing: the background's depth is infinitely far), so nothing nearer
// than Dmin ever does: the z-fail stream is clipped just before Dmin (only when Dmin lies beyond
// the near plane). The fragments left are rasterised from the same planes.
//
// Box clip (gl_ClipDistance too). The same argument with the faces of S (padded): a z-pass
// fragment matters only on the segment from the ray's near-plane point to the visible point p.
// Where the near-plane rectangle lies inside a face's half-space, so does that whole segment
// (p is in S; half-spaces are convex): z-pass volumes keep only the inner side of every such
// face. A z-fail fragment matters only behind p; where the near-plane rectangle lies outside a
// face's half-space, the ray crosses that face once, before p, so everything on the outer side is
// in front of p: z-fail volumes keep only the inner side of every such face. With the eye above a
// ground plane this removes every z-pass fragment under the ground.
//
// Far truncation (shaders/volume.vert, a fourth switch, FillCutSettings::truncateVolumes, with the box
// clip). Of the faces the z-pass stream clips at, the one most rays from the light leave through
// (the bottom, for a light above a ground) is also given to the generator (RecordParams::
// farNormals): a z-pass far vertex whose ray leaves through it is stopped on it, finite, instead
// of at w = 0 (per vertex, so quads sharing a ray share the vertex; a quad with one vertex stopped
// keeps its outline with three triangles). Only what lies beyond the face changes, where the clip
// drops it anyway: the same fragments up to the face, with less for the clipper to do. The
// interpolated depths differ in the last bits, which can move a pixel where a side grazes a
// receiver (README, far truncation).
//
// The public API applies the same cuts (RecordParams::cuts, on by default): record computes every
// slot's VolumeCuts with the receivers' box the union of its instances' (or RecordParams::
// receivers), and recordStencilVolumes draws each stream in its scissor with its planes, moved to
// the instance's object space, as clip distances (shaders/instance_volume_cut.vert).
#pragma once
#include <vulkan/vulkan.h>

#include <vector>

#include "../compute/camera.h"
#include "../compute/mesh.h"

namespace svgen {

struct StreamCut {
    bool draw = true;          // false: no fragment of this stream can change a visible count
    VkRect2D scissor{};        // the whole image without the scissor cut
    uint32_t clipFlags = 0;    // gpu::SVGEN_RASTER_CLIP_NEAR / _FAR and clip-box face bits, or 0
    float clipDepth = 0.0f;    // view depth (distance along the view direction) of the clip plane
    Bounds clipBox;            // world space; the faces named by the clip-box bits are kept inside
    uint32_t truncFace = 0;    // 0, or 1 + (2 * axis + (0: min, 1: max)): the far truncation's face (z-pass)
    glm::vec3 truncNormal{0.0f};  // its outward normal (zero: none)
};

struct VolumeCuts {
    StreamCut zfail, zpass;
};

struct FillCutOptions {
    bool scissor = true;
    bool depthClip = true;
    bool boxClip = true;
    bool truncate = true;  // with boxClip
};

// partModes: one SVGEN_PART_* word per part (as partModesFor gives them): SKIP parts draw nothing,
// ZFAIL parts go to the z-fail stream, the others to the z-pass stream.
VolumeCuts volumeCuts(const std::vector<Bounds>& partBounds, const std::vector<uint32_t>& partModes, const Bounds& receivers,
                      glm::vec4 light, const Camera& camera, int width, int height, FillCutOptions options);

struct PixelRect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // [x0, x1) x [y0, y1), row 0 at the top
    bool empty() const { return x1 <= x0 || y1 <= y0; }
};

// The pixels where a part's shadow can fall on the receivers (E(P) ∩ S ∩ frustum, projected and
// padded); empty when none can.
PixelRect shadowScreenRect(const Bounds& part, const Bounds& receivers, glm::vec4 light, const Camera& camera, int width,
                           int height);

// Half-spaces (n, d), inside where dot(n, x) + d >= 0, n unit, whose intersection holds E(P): every
// ray leaving the part's box away from the light (none for an empty box or a light with w < 0).
// tol widens each one.
std::vector<glm::dvec4> shadowHullPlanes(const Bounds& part, glm::vec4 light, double tol);

// View depth range of a box: min and max over its corners of dot(corner - eye, forward).
void viewDepthRange(const Bounds& box, const Camera& camera, float& minDepth, float& maxDepth);

}  // namespace svgen
