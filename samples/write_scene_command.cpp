#include "write_scene_command.h"

#include <iostream>

#include "cli_options.h"
#include "gltf_writer.h"
#include "output_files.h"

namespace svgen::cli {

void addWriteSceneCommand(CLI::App& app, WriteSceneOptions& o) {
    app.add_option("scene", o.scene, "builtin:NAME or a glTF file")->required();
    app.add_option("--out", o.out, "output .gltf or .glb")->required();
}

int runWriteScene(const WriteSceneOptions& o) {
    OutputFiles outputs;
    OutputFiles::check(o.out, "--out");
    const Scene scene = loadScene(o.scene);
    std::string error;
    if (!writeGltf(outputs.add(o.out), scene.mesh, error)) throw UsageError(error);
    outputs.commit();
    std::cout << "wrote " << o.out << " (" << scene.mesh.triangleCount() << " triangles)\n";
    return 0;
}

}  // namespace svgen::cli
