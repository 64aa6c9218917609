#pragma once
#include <CLI/CLI.hpp>

#include <string>

namespace svgen::cli {

struct WriteSceneOptions {
    std::string scene;
    std::string out;
};

// `svgen write-scene SCENE --out FILE.gltf|.glb`: a built-in (or loaded) scene as self-contained glTF.
void addWriteSceneCommand(CLI::App& app, WriteSceneOptions& options);
int runWriteScene(const WriteSceneOptions& options);

}  // namespace svgen::cli
