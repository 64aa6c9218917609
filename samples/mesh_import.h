// Triangle-mesh import from the common interchange formats: Wavefront OBJ, OFF, STL (ASCII and
// binary) and PLY (ASCII, binary little and big endian). Geometry only: materials, normals,
// texture coordinates and vertex colours are ignored; every triangle gets the neutral grey.
#pragma once
#include <string>

#include "scene.h"

namespace svgen {

// True when path ends in .obj, .off, .stl or .ply (case-insensitive).
bool isMeshFileExtension(const std::string& path);

// Loads the file, choosing the format by extension. Polygons are fan-triangulated with their
// winding kept (counter-clockwise is front); STL triangles get three fresh vertices each.
// Everything is validated (indices, counts against the file size, finite positions) and the
// mesh must fit the budget; on failure returns false with a one-line message in error and
// leaves scene untouched.
bool loadMeshFile(const std::string& path, Scene& scene, std::string& error, const SceneBudget& budget = {});

}  // namespace svgen
