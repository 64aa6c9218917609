// Builds against the installed headers and library: a hand-drawn tetrahedron welded and turned
// into an edge buffer, and the generator's headers compiled standalone. Exit 0 when the adjacency
// is what a closed tetrahedron has.
#include <svgen/compute/adjacency.h>
#include <svgen/compute/generator.h>
#include <svgen/raster/renderer.h>

#include <cstdio>

int main() {
    svgen::TriangleMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    m.indices = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
    const svgen::TriangleMesh welded = svgen::weldPositions(m);
    const svgen::EdgeBuffer e = svgen::buildEdgeBuffer(welded);
    const bool ok = e.edges.size() == 6 && e.closedParts == 1 && e.openParts == 0 && e.boundaryEdges == 0;
    std::printf("%zu edges, %u closed part(s): %s\n", e.edges.size(), e.closedParts, ok ? "ok" : "WRONG");
    return ok ? 0 : 1;
}
