// `svgen render`: load, weld, build adjacency, render one frame on the GPU, write colour, masks
// and statistics.
#include "render_command.h"

#include <chrono>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "../raster/image_io.h"
#include "gpu_session.h"

namespace svgen::cli {
namespace {

ShadowMethod parseMethod(const std::string& m) {
    ShadowMethod method;
    if (!parseMethodName(m, method))
        throw UsageError("--method must be auto, zfail, zpass, cpu-zfail, vertex-normal or shadowmap, got '" + m + "'");
    return method;
}

nlohmann::json timing(double ms) { return ms < 0.0 ? nlohmann::json(nullptr) : nlohmann::json(ms); }

nlohmann::json statsJson(const RenderOptions& o, const PreparedMesh& mesh, const FrameSettings& settings,
                         const FrameResult& frame, const std::string& device) {
    nlohmann::json j;
    j["scene"] = o.view.scene;
    j["device"] = device;
    j["method"] = o.method;
    j["width"] = settings.width;
    j["height"] = settings.height;
    j["triangles"] = mesh.welded.triangleCount();
    j["vertices"] = mesh.welded.positions.size();
    j["edges"] = mesh.edges.edges.size();
    j["boundary_edges"] = mesh.edges.boundaryEdges;
    j["non_manifold_edges"] = mesh.edges.nonManifoldEdges;
    j["closed_parts"] = mesh.edges.closedParts;
    j["open_parts"] = mesh.edges.openParts;
    j["index_capacity"] = frame.indexCapacity;
    j["regenerations"] = frame.regenerations;
    j["prepass_ms"] = timing(frame.prepassMs);
    j["frame_ms"] = timing(frame.frameMs);
    nlohmann::json lights = nlohmann::json::array();
    for (size_t l = 0; l < frame.lights.size(); ++l) {
        const LightStats& s = frame.lights[l];
        const glm::vec4 p = settings.lights[l].position;
        lights.push_back({{"light", {p.x, p.y, p.z, p.w}},
                          {"silhouette_edges", s.silhouetteEdges},
                          {"side_triangles", s.sideTriangles},
                          {"cap_triangles", s.capTriangles},
                          {"zfail_parts", s.zfailParts},
                          {"zpass_parts", s.zpassParts},
                          {"culled_parts", s.culledParts},
                          {"stencil_overflow_pixels", s.stencilOverflowPixels < 0 ? nlohmann::json(nullptr) : nlohmann::json(s.stencilOverflowPixels)},
                          {"generation_ms", timing(s.generateMs)},
                          {"stencil_ms", timing(s.stencilMs)},
                          {"shading_ms", timing(s.shadeMs)}});
    }
    j["lights"] = lights;
    return j;
}

void writeImage(const std::string& path, const Image8& image) {
    std::string error;
    if (!writePng(path, image, error)) throw UsageError(error);
}

}  // namespace

void addRenderCommand(CLI::App& app, RenderOptions& o) {
    addViewOptions(app, o.view);
    app.add_option("--out", o.out, "colour image (PNG)")->required();
    app.add_option("--mask", o.mask, "per-light shadow mask (PNG; MASK_L<i>.png with several lights)");
    app.add_option("--stats", o.stats, "statistics and GPU timings (JSON)");
    app.add_option("--method", o.method, "auto (default), zfail, zpass, cpu-zfail, vertex-normal or shadowmap");
    app.add_option("--shadowmap-size", o.shadowMapSize, "shadow map texels per side (per cube face)")->check(CLI::Range(16, 8192));
    app.add_option("--depth-bias", o.depthBias, "shadow map constant bias, in texels")->check(CLI::Range(0.0f, 1000.0f));
    app.add_option("--slope-bias", o.slopeBias, "shadow map slope-scaled bias, in texels")->check(CLI::Range(0.0f, 1000.0f));
    app.add_flag("--pcf", o.pcf, "3x3 percentage-closer filtering for shadow maps");
    app.add_flag("--detect-overflow", o.detectOverflow, "count volume crossings unwrapped; report pixels past the 8-bit stencil");
    app.add_flag("--open-form", o.openForm, "every triangle casts, also in closed parts");
    addDeviceOptions(app, o.view.device, o.validate);
    app.add_option("--index-capacity", o.indexCapacity, "initial volume index buffer size (testing the overflow path)")
        ->check(CLI::Range(0u, 1u << 24));
}

int runRender(const RenderOptions& o) {
    FrameSettings settings;
    settings.method = parseMethod(o.method);
    settings.openForm = o.openForm;
    settings.shadowMap.size = o.shadowMapSize;
    settings.shadowMap.depthBias = o.depthBias;
    settings.shadowMap.slopeBias = o.slopeBias;
    settings.shadowMap.pcf = o.pcf;
    settings.detectStencilOverflow = o.detectOverflow;
    settings.width = o.view.width;
    settings.height = o.view.height;
    const Scene scene = loadScene(o.view.scene, sceneBudget(o.view));
    for (const std::string& note : scene.notes) std::cerr << "note: " << note << "\n";
    const Bounds bounds = scene.mesh.bounds();
    settings.camera = resolveCamera(o.view, bounds);
    settings.lights = resolveLights(o.view, bounds);
    const PreparedMesh mesh = prepareMesh(scene.mesh);

    GpuSession gpu(o.view.device, validationRequested(o.validate));
    gpu.renderer().requestedCapacity = o.indexCapacity;
    SceneGPU sceneGpu = uploadScene(gpu.context(), mesh.welded, mesh.edges);
    FrameResult frame;
    try {
        frame = renderFrame(gpu.renderer(), sceneGpu, settings);
    } catch (...) {
        destroyScene(gpu.context().dev, sceneGpu);
        throw;
    }
    destroyScene(gpu.context().dev, sceneGpu);

    writeImage(o.out, frame.color);
    if (!o.mask.empty())
        for (size_t l = 0; l < frame.masks.size(); ++l) writeImage(maskPath(o.mask, l, frame.masks.size()), frame.masks[l]);
    if (!o.stats.empty()) {
        std::ofstream f(o.stats);
        f << statsJson(o, mesh, settings, frame, gpu.deviceName()).dump(2) << "\n";
        if (!f) throw UsageError("cannot write '" + o.stats + "'");
    }
    std::cout << "rendered " << o.out << " (" << settings.width << "x" << settings.height << ", "
              << mesh.welded.triangleCount() << " triangles, " << settings.lights.size() << " light(s), " << o.method
              << ", " << gpu.deviceName() << ")\n";
    for (size_t l = 0; l < frame.lights.size(); ++l)
        if (frame.lights[l].stencilOverflowPixels > 0)
            std::cerr << "warning: light " << l << ": " << frame.lights[l].stencilOverflowPixels
                      << " pixels have 256 or more volume crossings; 8-bit stencil counts may wrap there\n";
    if (gpu.reportValidation() > 0) {
        std::cerr << "svgen: error: Vulkan validation reported problems\n";
        return 4;
    }
    return 0;
}

}  // namespace svgen::cli
