// Which occluders need z-fail (Kilgard's near-rectangle test; DOOM 3's "inside shadow" test).
//
// z-pass counts volume faces between the near plane and the surface, which is right exactly when
// the point where the eye ray leaves the near plane is in no shadow volume. An occluder's volume
// reaches the near-plane rectangle iff some segment from a rectangle point to the light meets the
// occluder, i.e. iff the occluder meets the convex hull of the light and the rectangle (for a
// directional light: the rectangle swept toward the light). Testing the occluder's bounding box
// against that hull's planes is conservative: "may cross" falls back to z-fail, never the reverse.
#pragma once
#include "camera.h"
#include "mesh.h"

namespace svgen {

// aspect = width / height of the view. The rectangle is enlarged slightly to stay conservative.
bool volumeMayCrossNearPlane(const Bounds& occluder, glm::vec4 light, const Camera& camera, float aspect);

// Shadow-volume culling: false when nothing of the occluder's shadow volume can be inside the view
// frustum (near plane and four sides; the far plane is at infinity). The volume lies in the hull
// of the box and its corners extruded away from the light, so a frustum plane with every corner
// outside and every extrusion direction pointing further out separates them. Conservative.
bool volumeMayIntersectView(const Bounds& occluder, glm::vec4 light, const Camera& camera, float aspect);

// A point light inside (or on) the bounds: the closed-form rule (only light-facing triangles cast)
// fails for a light inside a closed part, so such parts cast with every triangle.
bool lightInsideBounds(const Bounds& bounds, glm::vec4 light);

}  // namespace svgen
