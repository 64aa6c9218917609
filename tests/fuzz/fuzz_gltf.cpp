// libFuzzer target: loadGltf on arbitrary bytes. An input starting with 'g' (the GLB magic
// "glTF") is loaded as .glb, anything else as .gltf (JSON). A successful load must then weld
// and build its edge buffer, as the renderer does; an animated one is also posed at a few times
// of each clip (and at rest), with its pose bounds, as render and animate do, and at a time drawn
// from the input's last 8 bytes (any double: NaN and infinities too, which must be refused with
// InvalidInput, never read past a keyframe array).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "compute/adjacency.h"
#include "samples/deform.h"
#include "compute/error.h"
#include "fuzz_input_file.h"
#include "samples/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace svgen;
    const bool glb = size > 0 && data[0] == 'g';
    const fuzz::FuzzInputFile file(data, size, glb ? ".glb" : ".gltf");
    Scene scene;
    std::string error;
    const bool ok = loadGltf(file.path(), scene, error, fuzz::fuzzBudget());
    fuzz::checkLoadResult(ok, scene, error);
    if (!ok) return 0;
    const EdgeBuffer edges = buildEdgeBuffer(weldPositions(scene.mesh));
    if (!scene.animation) return 0;
    const SceneAnimation& a = *scene.animation;
    const EdgeBuffer soupEdges = buildEdgeBuffer(scene.mesh);
    const PoseBounds table = poseBoundsTable(a.deform, scene.mesh.indices, soupEdges.triPart, uint32_t(soupEdges.partBounds.size()));
    double drawn = 0.0;
    if (size >= sizeof drawn) std::memcpy(&drawn, data + size - sizeof drawn, sizeof drawn);
    for (int clip = -1; clip < int(a.clips.size()) && clip < 4; ++clip)
        for (double t : {-1.0, 0.0, 0.37, 1.0, 1e6, drawn, double(NAN), -double(INFINITY)}) {
            if (!std::isfinite(t)) {
                bool refused = false;
                try {
                    poseScene(scene, {clip, t});
                } catch (const InvalidInput&) {
                    refused = true;
                }
                if (!refused) std::abort();  // a non-finite time must be refused
                continue;
            }
            poseScene(scene, {clip, t});
            poseBounds(table, evaluatePose(a, clip, t));
        }
    (void)edges;
    return 0;
}
