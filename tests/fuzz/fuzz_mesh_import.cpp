// libFuzzer target: loadMeshFile on arbitrary bytes. The extension comes from the content, so the
// seeds are plain mesh files: "ply" -> .ply, "solid" -> .stl, a first line holding "OFF" -> .off,
// an OBJ keyword letter -> .obj; any other first byte b picks .obj/.off/.stl/.ply by b & 3 (a
// binary STL's 80-byte header starting with 'B' is loaded as .stl). A successful load must then
// weld and build its edge buffer, as the renderer does.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string_view>

#include "compute/adjacency.h"
#include "fuzz_input_file.h"
#include "samples/mesh_import.h"

namespace {

const char* extensionFor(std::string_view text) {
    static const char* const kByLowBits[4] = {".obj", ".off", ".stl", ".ply"};
    if (text.empty()) return ".obj";
    if (text.rfind("ply", 0) == 0) return ".ply";
    if (text.rfind("solid", 0) == 0) return ".stl";
    if (text.substr(0, text.find('\n')).find("OFF") != std::string_view::npos) return ".off";
    if (text[0] != '\0' && std::strchr("vfogslpum#", text[0]) != nullptr) return ".obj";
    return kByLowBits[uint8_t(text[0]) & 3u];
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace svgen;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const fuzz::FuzzInputFile file(data, size, extensionFor(text));
    Scene scene;
    std::string error;
    const bool ok = loadMeshFile(file.path(), scene, error, fuzz::fuzzBudget());
    fuzz::checkLoadResult(ok, scene, error);
    if (ok) buildEdgeBuffer(weldPositions(scene.mesh));
    return 0;
}
