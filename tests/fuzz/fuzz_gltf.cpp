// libFuzzer target: loadGltf on arbitrary bytes. An input starting with 'g' (the GLB magic
// "glTF") is loaded as .glb, anything else as .gltf (JSON). A successful load must then weld
// and build its edge buffer, as the renderer does.
#include <cstddef>
#include <cstdint>

#include "compute/adjacency.h"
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
    if (ok) buildEdgeBuffer(weldPositions(scene.mesh));
    return 0;
}
