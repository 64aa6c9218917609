// Procedural test geometry: closed solids, deliberately open and non-manifold meshes, and named
// sample scenes. Every triangle is counter-clockwise seen from outside (outward normals).
// A colour argument fills triangleColors; without one the colours are left empty.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "../compute/mesh.h"

namespace svgen::procedural {

using Color = std::optional<glm::vec3>;

// Axis-aligned box: 8 shared vertices, 12 triangles, closed 2-manifold.
TriangleMesh box(glm::vec3 min, glm::vec3 max, Color color = {});
// The same box with 24 vertices (4 per face, as glTF exporters write with per-face normals):
// geometrically closed but only after welding coincident positions.
TriangleMesh seamedBox(glm::vec3 min, glm::vec3 max, Color color = {});
// Box without its top (+Y) face: 10 triangles, 4 boundary edges around the opening.
TriangleMesh openBox(glm::vec3 min, glm::vec3 max, Color color = {});

// Horizontal quad facing +Y centred on (centerXZ.x, y, centerXZ.y): 2 triangles.
TriangleMesh quad(glm::vec2 centerXZ, float halfX, float halfZ, float y, Color color = {});
// The same quad subdivided into n x n cells (2 n^2 triangles, shared vertices).
TriangleMesh grid(glm::vec2 centerXZ, float halfX, float halfZ, float y, int n, Color color = {});

// Closed UV sphere: stacks >= 2, slices >= 3 (clamped), single welded vertex at each pole.
// 2 * slices * (stacks - 1) triangles.
TriangleMesh uvSphere(glm::vec3 center, float radius, int stacks, int slices, Color color = {});
// Closed torus around the Y axis: 2 * majorSegments * minorSegments triangles (segments >= 3).
TriangleMesh torus(glm::vec3 center, float majorRadius, float minorRadius, int majorSegments, int minorSegments,
                   Color color = {});

// Three triangles sharing the edge (0,0,0)-(0,1,0), 120 degrees apart like a paddle wheel:
// one edge used by three triangles, six boundary edges.
TriangleMesh nonManifoldFin(Color color = {});

// A lattice fence along +X starting at origin (its lowest, -X, -Z corner): `posts` vertical bars
// and `rails` horizontal bars, all boxes of the given thickness (overlapping where they cross).
TriangleMesh fence(glm::vec3 origin, float length, float height, int posts, int rails, float thickness,
                   Color color = {});

// builtin:city-N, the speed scene: N closed boxes (12 triangles each) of varied footprint, height
// and yaw, one per cell of a square grid of unit cells, on a ground quad. The same N gives the
// same city everywhere (no random state).
constexpr int kMaxCityBoxes = 100000;
TriangleMesh city(int boxes);

// city's parameters, its one source: box b is box({-sx/2, 0, -sz/2}, {sx/2, height, sz/2}) with
// size = (sx, height, sz), turned by yaw radians about +Y (x' = cos x + sin z, z' = -sin x + cos z)
// and moved to (centre.x, 0, centre.y); the ground is quad({0, 0}, groundHalf, groundHalf, 0).
struct CityBox {
    glm::vec2 centre;
    float yaw = 0.0f;
    glm::vec3 size;
    glm::vec3 colour;
};
struct CityLayout {
    float groundHalf = 0.0f;
    glm::vec3 groundColour;
    std::vector<CityBox> boxes;
};
CityLayout cityLayout(int boxes);

// N for "city-N", std::nullopt for a name without the "city-" prefix, std::invalid_argument for a
// city-N with N outside 1..kMaxCityBoxes.
std::optional<int> cityBoxCount(const std::string& name);

// A built-in scene by name, a single mesh with per-triangle colours: one of sampleSceneNames, or
// "city-N" for any N in 1..kMaxCityBoxes; std::invalid_argument for any other name.
TriangleMesh sampleScene(const std::string& name);
std::vector<std::string> sampleSceneNames();

}  // namespace svgen::procedural
