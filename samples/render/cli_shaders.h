// The CLI's own shaders (shaders/cli/: shading, shadow maps, the counting and picture views, the
// vertex-normal and deform passes), embedded in svgen_app, not in svgen::svgen. Contexts the CLI's
// renderer draws with are created with vk::ContextOptions::extraShaders = svgen::cli::findShader.
#pragma once
#include "../../compute/vk/shaders.h"

namespace svgen::cli {
const vk::EmbeddedShader* findShader(const char* name);  // generated: cli_shader_table.cpp
}  // namespace svgen::cli
