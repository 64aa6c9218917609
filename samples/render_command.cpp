// `svgen render`: load, weld, build adjacency, render one frame on the GPU (then --repeat warm
// frames for the timings, and one untimed frame that counts the stencil pass's fill when asked),
// write colour, masks, statistics and the fill map.
#include "median.h"
#include "render_command.h"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <optional>
#include <nlohmann/json.hpp>

#include "render/fill_map.h"
#include "eval/image_io.h"
#include "area_light.h"
#include "gpu_session.h"
#include "output_files.h"
#include "scene_view.h"

namespace svgen::cli {
namespace {

ShadowMethod parseMethod(const std::string& m) {
    ShadowMethod method;
    if (!parseMethodName(m, method))
        throw UsageError("--method must be auto, zfail, zpass, cpu-zfail, vertex-normal or shadowmap, got '" + m + "'");
    return method;
}

nlohmann::json timing(double ms) { return ms < 0.0 ? nlohmann::json(nullptr) : nlohmann::json(ms); }

// --repeat: the timings of `timed` become the median over warm, field by field (negative:
// unavailable stays unavailable).
void takeMedianTimings(FrameResult& timed, const std::vector<FrameResult>& warm) {
    const auto med = [&](auto field) {
        std::vector<double> v;
        for (const FrameResult& f : warm) v.push_back(field(f));
        return median(v);
    };
    timed.frameMs = med([](const FrameResult& f) { return f.frameMs; });
    timed.prepassMs = med([](const FrameResult& f) { return f.prepassMs; });
    for (size_t l = 0; l < timed.lights.size(); ++l) {
        timed.lights[l].generateMs = med([l](const FrameResult& f) { return f.lights[l].generateMs; });
        timed.lights[l].stencilMs = med([l](const FrameResult& f) { return f.lights[l].stencilMs; });
        timed.lights[l].shadeMs = med([l](const FrameResult& f) { return f.lights[l].shadeMs; });
    }
}

nlohmann::json countOrNull(int64_t n) { return n < 0 ? nlohmann::json(nullptr) : nlohmann::json(n); }

nlohmann::json statsJson(const RenderOptions& o, const PreparedMesh& mesh, const SceneTime& time, const FrameSettings& settings,
                         const FrameResult& frame, const std::vector<double>& warmFrameMs, const std::string& device) {
    nlohmann::json j;
    j["scene"] = o.view.scene;
    j["device"] = device;
    j["method"] = o.method;
    j["width"] = settings.view.width;
    j["height"] = settings.view.height;
    j["animation"] = time.clip < 0 ? nlohmann::json(nullptr) : nlohmann::json(time.clip);  // null: a static scene or the rest pose
    j["time"] = time.seconds;
    j["deform_ms"] = timing(frame.deformMs);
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
    j["repeats"] = o.repeat;  // 0: timings of the first (cold) frame; N: median of N warm frames after it
    j["frame_ms_repeats"] = warmFrameMs;
    const FillCutSettings& cuts = settings.cuts;
    j["volume_scissor"] = cuts.scissorVolumes;
    j["volume_depth_clip"] = cuts.clipVolumeDepth;
    j["volume_box_clip"] = cuts.clipVolumeBox;
    j["side_doubling"] = cuts.sideDoubling == SideDoubling::Off ? "off" : "auto";
    j["far_truncation"] = cuts.clipVolumeBox && cuts.truncateVolumes;
    j["tile_cull"] = cuts.tileCulling == TileCulling::Off ? "off" : cuts.tileCulling == TileCulling::On ? "on" : "auto";
    nlohmann::json lights = nlohmann::json::array();
    for (size_t l = 0; l < frame.lights.size(); ++l) {
        const LightStats& s = frame.lights[l];
        const glm::vec4 p = settings.view.lights[l].position;
        lights.push_back({{"light", {p.x, p.y, p.z, p.w}},
                          {"silhouette_edges", s.silhouetteEdges},
                          {"side_triangles", s.sideTriangles},
                          {"cap_triangles", s.capTriangles},
                          {"zfail_parts", s.zfailParts},
                          {"zpass_parts", s.zpassParts},
                          {"culled_parts", s.culledParts},
                          {"stencil_overflow_pixels", countOrNull(s.stencilOverflowPixels)},
                          {"stencil_fragments", countOrNull(s.stencilFragments)},
                          {"tile_split_triangles", countOrNull(s.tileSplitTriangles)},
                          {"tile_dropped_triangles", countOrNull(s.tileDroppedTriangles)},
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

void addShadowFlags(CLI::App& app, RenderOptions& o) {
    app.add_option("--method", o.method, "auto (default), zfail, zpass, cpu-zfail, vertex-normal or shadowmap");
    app.add_option("--shadowmap-size", o.shadowMapSize, "shadow map texels per side (per cube face)")->check(CLI::Range(16, 8192));
    app.add_option("--depth-bias", o.depthBias, "shadow map constant bias, in texels")->check(CLI::Range(0.0f, 1000.0f));
    app.add_option("--slope-bias", o.slopeBias, "shadow map slope-scaled bias, in texels")->check(CLI::Range(0.0f, 1000.0f));
    app.add_flag("--pcf", o.pcf, "3x3 percentage-closer filtering for shadow maps");
    app.add_flag("--detect-overflow", o.detectOverflow, "count volume crossings unwrapped; report pixels past the 8-bit stencil");
    app.add_flag("--open-form", o.openForm, "every triangle casts, also in closed parts");
    addFillCutFlags(app, o.fillCuts);
    addPictureFlags(app, o.picture);
    addDeviceOptions(app, o.view.device, o.validate);
    app.add_option("--index-capacity", o.indexCapacity, "initial volume index buffer size (testing the overflow path)")
        ->check(CLI::Range(0u, 1u << 24));
}

void addRenderCommand(CLI::App& app, RenderOptions& o) {
    addViewOptions(app, o.view);
    app.add_option("--out", o.out, "colour image (PNG)")->required();
    app.add_option("--mask", o.mask, "per-light shadow mask (PNG; MASK_L<i>.png with several lights)");
    app.add_option("--stats", o.stats, "statistics and GPU timings (JSON)");
    addShadowFlags(app, o);
    app.add_option("--repeat", o.repeat, "render N more warm frames; stats give their median timings")->check(CLI::Range(0, 10000));
    app.add_flag("--count-fill", o.countFill, "count the stencil pass's fragments per light (stats: stencil_fragments), in an extra untimed frame");
    app.add_option("--fill-map", o.fillMap, "heat map of stencil-pass fragments per pixel, summed over lights (PNG, log scale)");
}

FrameSettings frameSettings(const RenderOptions& o) {
    FrameSettings settings;
    settings.method = parseMethod(o.method);
    settings.openForm = o.openForm;
    settings.shadowMap.size = o.shadowMapSize;
    settings.shadowMap.depthBias = o.depthBias;
    settings.shadowMap.slopeBias = o.slopeBias;
    settings.shadowMap.pcf = o.pcf;
    settings.diagnostics.detectStencilOverflow = o.detectOverflow;
    if (!o.fillMap.empty() && settings.method == ShadowMethod::ShadowMap)
        throw UsageError("--fill-map needs a shadow-volume method (shadowmap has no stencil pass)");
    applyFillCutFlags(o.fillCuts, settings.cuts);
    settings.diagnostics.show = parseShow(o.picture, settings.method);
    settings.view.width = o.view.width;
    settings.view.height = o.view.height;
    return settings;
}

int runRender(const RenderOptions& o) {
    FrameSettings settings = frameSettings(o);
    OutputFiles outputs;
    OutputFiles::check(o.out, "--out");
    if (!o.mask.empty()) OutputFiles::check(o.mask, "--mask");
    if (!o.fillMap.empty()) OutputFiles::check(o.fillMap, "--fill-map");
    if (!o.stats.empty()) OutputFiles::check(o.stats, "--stats");
    SceneTime time;
    const Scene scene = loadPosedScene(o.view, &time);
    for (const std::string& note : scene.notes) std::cerr << "note: " << note << "\n";
    const ResolvedView view = resolveView(o.view, scene);
    for (const std::string& note : view.notes) std::cerr << "note: " << note << "\n";
    settings.view.width = view.width;
    settings.view.height = view.height;
    settings.view.camera = view.camera;
    settings.view.lights = pictureLights(o.picture, view.lights, scene.mesh.bounds(), settings.view.width, settings.view.height);

    GpuSession gpu(o.view.device, validationRequested(o.validate));
    gpu.renderer().requestedCapacity = o.indexCapacity;
    std::optional<GpuScene> sceneGpu(std::in_place, gpu.renderer(), scene);  // destroyed before the exit status
    const PreparedMesh& mesh = sceneGpu->mesh();
    FrameResult frame;
    const bool countFill = o.countFill || !o.fillMap.empty();
    std::vector<double> warmFrameMs;
    {
        frame = sceneGpu->render(settings, time);
        std::vector<FrameResult> warm;
        for (int i = 0; i < o.repeat; ++i) warm.push_back(sceneGpu->render(settings, time));
        if (!warm.empty()) takeMedianTimings(frame, warm);
        for (const FrameResult& w : warm) warmFrameMs.push_back(w.frameMs);
        if (countFill) {  // untimed: the counting passes would add to the frame time
            FrameSettings counted = settings;
            counted.diagnostics.countFill = true;
            const FrameResult c = sceneGpu->render(counted, time);
            for (size_t l = 0; l < frame.lights.size(); ++l) frame.lights[l].stencilFragments = c.lights[l].stencilFragments;
            frame.fill = c.fill;
        }
    }

    writeImage(outputs.add(o.out), frame.color);
    const std::vector<Image8> masks = clusterMasks(frame.masks, o.picture.areaLight);
    if (!o.mask.empty())
        for (size_t l = 0; l < masks.size(); ++l) writeImage(outputs.add(maskPath(o.mask, l, masks.size())), masks[l]);
    if (!o.fillMap.empty()) writeImage(outputs.add(o.fillMap), fillHeatMap(frame.fill, settings.view.width, settings.view.height));
    if (!o.stats.empty()) writeText(outputs.add(o.stats), statsJson(o, mesh, time, settings, frame, warmFrameMs, gpu.deviceName()).dump(2) + "\n");
    std::cout << "rendered " << o.out << " (" << settings.view.width << "x" << settings.view.height << ", "
              << mesh.welded.triangleCount() << " triangles, " << settings.view.lights.size() << " light(s), " << o.method
              << ", " << gpu.deviceName() << ")\n";
    for (size_t l = 0; l < frame.lights.size(); ++l)
        if (frame.lights[l].stencilOverflowPixels > 0)
            std::cerr << "warning: light " << l << ": " << frame.lights[l].stencilOverflowPixels
                      << " pixels have 256 or more volume crossings; 8-bit stencil counts may wrap there\n";
    sceneGpu.reset();
    const int status = gpu.exitStatus(0);
    if (status == 0) outputs.commit();
    return status;
}

}  // namespace svgen::cli
