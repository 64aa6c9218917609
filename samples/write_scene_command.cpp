#include "write_scene_command.h"

#include <cmath>
#include <iostream>
#include <optional>

#include "cli_options.h"
#include "gltf_writer.h"
#include "output_files.h"
#include "procedural.h"

namespace svgen::cli {
namespace {

// builtin:city-N as gltf-transform's `instance` wants it: the ground and one unit box
// [-0.5, 0.5] x [0, 1] x [-0.5, 0.5] as two meshes, and a node per box placing the shared box
// with procedural::cityLayout's size (scale), yaw (rotation about +Y) and centre (translation).
// One mesh has one material, so the boxes share one colour, the mean of city()'s box colours.
bool writeCityNodes(const std::string& path, int boxes, std::string& error) {
    const procedural::CityLayout layout = procedural::cityLayout(boxes);
    const std::vector<TriangleMesh> meshes = {
        procedural::quad({0.0f, 0.0f}, layout.groundHalf, layout.groundHalf, 0.0f, layout.groundColour),
        procedural::box({-0.5f, 0.0f, -0.5f}, {0.5f, 1.0f, 0.5f}, glm::vec3(0.65f, 0.6f, 0.65f))};
    std::vector<GltfNode> nodes = {GltfNode{}};
    for (const procedural::CityBox& b : layout.boxes) {
        GltfNode n;
        n.mesh = 1;
        n.translation = glm::vec3(b.centre.x, 0.0f, b.centre.y);
        n.rotation = glm::vec4(0.0f, std::sin(0.5f * b.yaw), 0.0f, std::cos(0.5f * b.yaw));
        n.scale = b.size;
        nodes.push_back(n);
    }
    return writeGltfNodes(path, meshes, nodes, error);
}

}  // namespace

void addWriteSceneCommand(CLI::App& app, WriteSceneOptions& o) {
    app.add_option("scene", o.scene, "builtin:NAME or a glTF file")->required();
    app.add_option("--out", o.out, "output .gltf or .glb")->required();
}

int runWriteScene(const WriteSceneOptions& o) {
    OutputFiles outputs;
    OutputFiles::check(o.out, "--out");
    const Scene scene = loadScene(o.scene);
    const std::string builtin = "builtin:";
    const std::optional<int> cityBoxes =
        o.scene.compare(0, builtin.size(), builtin) == 0 ? procedural::cityBoxCount(o.scene.substr(builtin.size())) : std::nullopt;
    std::string error;
    const bool written =
        cityBoxes ? writeCityNodes(outputs.add(o.out), *cityBoxes, error) : writeGltf(outputs.add(o.out), scene.mesh, error);
    if (!written) throw UsageError(error);
    outputs.commit();
    std::cout << "wrote " << o.out << " (" << scene.mesh.triangleCount() << " triangles)\n";
    return 0;
}

}  // namespace svgen::cli
