// Speed versus accuracy. Frame time is the GPU time of the whole frame: depth pre-pass (the same
// for every method) + per light volume generation, stencil and shading, or shadow-map render and
// lookup; cpu-zfail adds its CPU generation time. The per-pass columns are kept in the CSV, but on
// lavapipe (deferred rasterization) they shift time between passes. Compare ratios within one run.
// raycast is the exact CPU peer: the Embree mask itself (one primary ray per pixel and one shadow
// ray per lit-facing hit, per light) on as many threads as lavapipe runs (LP_NUM_THREADS, else its
// default), timed per frame like the others and taking turns with them; its masks are the
// reference's own, so its error is zero by construction and its value is its time. build_ms is the
// work done once per scene and kept out of frame_ms: the BVH build for raycast, the weld and
// adjacency for the volume methods.
#include "median.h"
#include "bench_accuracy_command.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "eval/mask_metric.h"
#include "eval/raycast.h"
#include "eval/image_io.h"
#include "render/fill_map.h"
#include "bench_scenes.h"
#include "cli_options.h"
#include "gpu_session.h"
#include "progress.h"

namespace svgen::cli {
namespace {

struct Config {
    std::string label;  // chart / CSV name
    ShadowMethod method;
    ShadowMapSettings shadowMap;
    // The auto-* variants: run only when named; what they change over auto (after the fill-cut
    // flags).
    void (*variant)(FrameSettings&) = nullptr;
    bool raycast = false;  // the Embree mask on the CPU, not a GPU method
    // The name --method also accepts (the method's own; none for raycast).
    std::string alt() const { return raycast ? std::string() : methodName(method); }
};

std::vector<Config> allConfigs() {
    std::vector<Config> c = {{"auto", ShadowMethod::Auto, {}},
                             {"zfail", ShadowMethod::ZFail, {}},
                             {"zpass", ShadowMethod::ZPass, {}},
                             {"cpu-zfail", ShadowMethod::CpuZFail, {}},
                             {"vertex-normal", ShadowMethod::VertexNormal, {}}};
    for (uint32_t size : {512u, 1024u, 2048u, 4096u}) {
        ShadowMapSettings s;
        s.size = size;
        c.push_back({"shadowmap-" + std::to_string(size), ShadowMethod::ShadowMap, s});
    }
    ShadowMapSettings pcf;
    pcf.size = 2048;
    pcf.pcf = true;
    c.push_back({"shadowmap-2048-pcf", ShadowMethod::ShadowMap, pcf});
    // Only when named: exact cuts switched on (or tile culling off), masks compared with auto's.
    const auto variant = [&](const char* label, void (*apply)(FrameSettings&)) { c.push_back({label, ShadowMethod::Auto, {}, apply}); };
    variant("auto-notilecull", [](FrameSettings& s) { s.cuts.tileCulling = TileCulling::Off; });
    Config raycast{"raycast", ShadowMethod::Auto, {}};
    raycast.raycast = true;
    c.push_back(raycast);
    return c;
}

bool selected(const std::vector<std::string>& filter, const std::string& name, const std::string& alt = "") {
    return filter.empty() || std::find(filter.begin(), filter.end(), name) != filter.end() ||
           (!alt.empty() && std::find(filter.begin(), filter.end(), alt) != filter.end());
}

// The whole frame: on lavapipe deferred rasterization blurs the per-pass split, so the total,
// which includes the depth pre-pass that every method shares, is what is compared. cpu-zfail's
// CPU generation runs before the GPU frame and is added.
double methodMs(const FrameResult& f, ShadowMethod m) {
    double ms = std::max(0.0, f.frameMs);
    if (m == ShadowMethod::CpuZFail)
        for (const LightStats& l : f.lights) ms += std::max(0.0, l.generateMs);
    return ms;
}

struct Row {
    std::string scene, config;
    uint32_t triangles = 0;
    double medianMs = 0, minMs = 0, generateMs = 0, stencilMs = 0, shadeMs = 0;
    double buildMs = -1;  // once per scene, outside frame_ms; -1: none (shadow maps)
    int64_t stencilFragments = -1;  // summed over lights, from an untimed counting frame; -1: no stencil pass
    MaskComparison cmp;
};

void writeCsv(const std::string& path, const std::vector<Row>& rows) {
    std::ostringstream f;
    f << "scene,method,triangles,frame_ms_median,frame_ms_min,generate_ms,stencil_ms,shade_ms,interior_error_pct,"
         "interior_mismatches,interior_pixels,boundary_error_pct,boundary_mismatches,boundary_pixels,shadow_error_pct,"
         "excluded_grazing,total_error_pct,total_mismatches,geometry_pixels,stencil_fragments,build_ms\n";
    f << std::setprecision(6);
    for (const Row& r : rows) {
        f << r.scene << "," << r.config << "," << r.triangles << "," << r.medianMs << "," << r.minMs << "," << r.generateMs
          << "," << r.stencilMs << "," << r.shadeMs << "," << r.cmp.interiorErrorPercent() << "," << r.cmp.interiorMismatches
          << "," << r.cmp.interiorPixels << "," << r.cmp.boundaryErrorPercent() << "," << r.cmp.boundaryMismatches << ","
          << r.cmp.boundaryPixels << "," << r.cmp.shadowErrorPercent() << "," << r.cmp.excludedGrazing << ","
          << r.cmp.totalErrorPercent() << "," << r.cmp.totalMismatches() << "," << r.cmp.geometryPixels << ",";
        if (r.stencilFragments >= 0) f << r.stencilFragments;
        f << ",";
        if (r.buildMs >= 0) f << r.buildMs;
        f << "\n";
    }
    writeText(path, f.str());
}

// A gnuplot script with the data inline, two panels sharing the x axis: interior error (the left)
// and total error over all geometry pixels, shadow edges included (the right). Colour per
// method/setting, marker per scene.
std::string chartScript(const std::vector<Row>& rows, const std::vector<std::string>& scenes,
                        const std::vector<std::string>& configs, const std::string& png, const std::string& device,
                        int width, int height) {
    static const char* colors[] = {"#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e", "#e6ab02", "#a6761d", "#666666", "#1f78b4", "#b2df8a"};
    static const int markers[] = {7, 5, 9, 11, 13, 15, 1, 2, 3, 4, 6, 8};
    std::ostringstream s;
    s << "set terminal pngcairo size 1800,820 font ',11'\nset output " << gnuplotString(png) << "\n";
    for (size_t c = 0; c < configs.size(); ++c) {
        s << "$c" << c << " << EOD\n";
        for (const Row& r : rows)
            if (r.config == configs[c]) {
                const size_t si = size_t(std::find(scenes.begin(), scenes.end(), r.scene) - scenes.begin());
                s << std::max(r.medianMs, 1e-3) << " " << std::max(r.cmp.interiorErrorPercent(), 1e-3) << " "
                  << std::max(r.cmp.totalErrorPercent(), 1e-3) << " " << markers[si % 12] << "\n";
            }
        s << "EOD\n";
    }
    s << "set multiplot layout 1,2 title "
      << gnuplotString("svgen speed vs accuracy (" + device + ", " + std::to_string(width) + "x" + std::to_string(height) + ")")
      << "\n";
    s << "set logscale x\nset logscale y\nset xlabel 'frame time on this device, ms (log)'\nset grid\n";
    s << "set yrange [0.0005:*]\n";
    const auto panel = [&](int column, const char* title, const char* ylabel, bool key) {
        s << "set title '" << title << "'\nset ylabel '" << ylabel << "'\n";
        s << (key ? "set key outside right top\n" : "unset key\n");
        s << "plot ";
        for (size_t c = 0; c < configs.size(); ++c) {
            s << "$c" << c << " using 1:" << column << ":4 with points pt variable ps 1.8 lc rgb '" << colors[c % 10]
              << "' notitle, ";
            if (key) s << "NaN with points pt 5 ps 1.8 lc rgb '" << colors[c % 10] << "' title '" << configs[c] << "', ";
        }
        if (!key) {
            s << "NaN notitle\n";
            return;
        }
        for (size_t i = 0; i < scenes.size(); ++i)
            s << "NaN with points pt " << markers[i % 12] << " ps 1.8 lc rgb 'black' title '" << scenes[i] << "'"
              << (i + 1 < scenes.size() ? ", " : "\n");
    };
    panel(2, "interior (3x3 away from shadow edges)", "interior error, % of interior pixels (log; 0 at 0.001)", false);
    panel(3, "total (every geometry pixel, edges included)", "total error, % of geometry pixels (log; 0 at 0.001)", true);
    s << "unset multiplot\n";
    return s.str();
}

// The second chart: frame time against the stencil pass's fragments (volume methods only), one
// colour per method and a marker per scene, as in the accuracy chart.
std::string fillChartScript(const std::vector<Row>& rows, const std::vector<std::string>& scenes,
                            const std::vector<std::string>& configs, const std::string& png, const std::string& device,
                            int width, int height) {
    static const char* colors[] = {"#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e", "#e6ab02", "#a6761d", "#666666", "#1f78b4", "#b2df8a"};
    static const int markers[] = {7, 5, 9, 11, 13, 15, 1, 2, 3, 4, 6, 8};
    std::ostringstream s;
    s << "set terminal pngcairo size 1200,760 font ',11'\nset output " << gnuplotString(png) << "\n";
    std::vector<size_t> used;
    for (size_t c = 0; c < configs.size(); ++c) {
        std::ostringstream data;
        for (const Row& r : rows)
            if (r.config == configs[c] && r.stencilFragments > 0) {
                const size_t si = size_t(std::find(scenes.begin(), scenes.end(), r.scene) - scenes.begin());
                data << double(r.stencilFragments) * 1e-6 << " " << std::max(r.medianMs, 1e-3) << " " << markers[si % 12] << "\n";
            }
        if (data.str().empty()) continue;
        used.push_back(c);
        s << "$c" << c << " << EOD\n" << data.str() << "EOD\n";
    }
    s << "set title " << gnuplotString("stencil-pass fill (" + device + ", " + std::to_string(width) + "x" + std::to_string(height) + ")") << "\n";
    s << "set logscale x\nset logscale y\nset grid\nset key outside right top\n";
    s << "set xlabel 'fragments the stencil pass rasterizes, millions, all lights (log)'\n";
    s << "set ylabel 'frame time on this device, ms (log)'\n";
    s << "plot ";
    for (size_t c : used)
        s << "$c" << c << " using 1:2:3 with points pt variable ps 1.8 lc rgb '" << colors[c % 10] << "' notitle, "
          << "NaN with points pt 5 ps 1.8 lc rgb '" << colors[c % 10] << "' title '" << configs[c] << "', ";
    for (size_t i = 0; i < scenes.size(); ++i)
        s << "NaN with points pt " << markers[i % 12] << " ps 1.8 lc rgb 'black' title '" << scenes[i] << "'"
          << (i + 1 < scenes.size() ? ", " : "\n");
    if (scenes.empty()) s << "NaN notitle\n";
    return s.str();
}

// The threads lavapipe rasterizes on: LP_NUM_THREADS when set (as llvmpipe reads it, clamped to
// its 0..16), else its default of one per CPU, at most 16; at least 1 either way.
unsigned lavapipeThreads() {
    constexpr unsigned kLlvmpipeMax = 16;
    if (const char* v = std::getenv("LP_NUM_THREADS"); v && *v) {
        char* end = nullptr;
        const long n = std::strtol(v, &end, 10);
        if (end && *end == '\0') return unsigned(std::clamp<long>(n, 1, kLlvmpipeMax));
    }
    return std::clamp(std::thread::hardware_concurrency(), 1u, kLlvmpipeMax);
}

void checkNames(const BenchAccuracyOptions& o) {
    for (const std::string& m : o.methods) {
        bool known = false;
        for (const Config& c : allConfigs()) known |= c.label == m || c.alt() == m;
        if (!known) throw UsageError("unknown benchmark method '" + m + "'");
    }
    for (const std::string& s : o.scenes) {
        const std::vector<std::string> known = bench::accuracySceneNames();
        if (std::find(known.begin(), known.end(), s) == known.end()) throw UsageError("unknown benchmark scene '" + s + "'");
    }
}

// What every scene's run shares.
struct BenchRun {
    const BenchAccuracyOptions& o;
    GpuSession& gpu;
    OutputFiles& outputs;
    unsigned raycastThreads;  // lavapipe's thread count
    Progress& progress;
    int& done;  // frames rendered so far, of progress.total()
};

// A scene ready to render and score: its mesh, one ray-traced reference per light, its GPU copy,
// and the Embree scene the references came from (the raycast method traces the same one).
struct LoadedScene {
    const bench::BenchScene& scene;
    PreparedMesh mesh;
    std::vector<ReferenceMask> refs;
    SceneGPU gpu;
    RaycastScenePtr rt;
    double prepareMs = 0, bvhMs = 0;  // weld and adjacency; the BVH build
};

double msSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

LoadedScene loadBenchScene(const BenchRun& run, const bench::BenchScene& scene) {
    const auto prepareStart = std::chrono::steady_clock::now();
    LoadedScene s{scene, prepareMesh(scene.mesh), {}, {}, nullptr};
    s.prepareMs = msSince(prepareStart);
    std::string error;
    const auto bvhStart = std::chrono::steady_clock::now();
    s.rt = buildRaycastScene(scene.mesh, error, run.raycastThreads);
    s.bvhMs = msSince(bvhStart);
    if (!s.rt) throw std::runtime_error(error);
    for (const Light& l : scene.lights) s.refs.push_back(raycastMask(*s.rt, scene.camera, run.o.width, run.o.height, l));
    s.gpu = uploadScene(run.gpu.renderer(), s.mesh.welded, s.mesh.edges);
    return s;
}

struct Timed {
    Config config;
    FrameSettings fs;
    FrameResult frame;  // the last timed frame
    std::vector<double> ms, gen, stencil, shade;
};

// The selected methods' settings on the scene; the auto-* variants only when named.
std::vector<Timed> methodsToTime(const BenchAccuracyOptions& o, const bench::BenchScene& scene) {
    const auto named = [&](const std::string& label) { return std::find(o.methods.begin(), o.methods.end(), label) != o.methods.end(); };
    std::vector<Timed> timed;
    for (const Config& c : allConfigs()) {
        if (!selected(o.methods, c.label, c.alt())) continue;
        if (c.variant && !named(c.label)) continue;
        Timed t{c, {}, {}, {}, {}, {}, {}};
        t.fs.view.width = o.width;
        t.fs.view.height = o.height;
        t.fs.view.camera = scene.camera;
        t.fs.view.lights = scene.lights;
        t.fs.method = c.method;
        t.fs.shadowMap = c.shadowMap;
        applyFillCutFlags(o.fillCuts, t.fs.cuts);
        if (c.variant) c.variant(t.fs);
        timed.push_back(std::move(t));
    }
    return timed;
}

// The methods take turns frame by frame (warm-up frames first, then one timed frame of each per
// round), so a change in the machine's load moves every method's median alike and the ratios
// within a run stay comparable on a shared, noisy machine.
// raycast's frame: every light's Embree mask, as the reference makes it; the time is the wall time
// of the whole frame on the scene's threads.
FrameResult raycastFrame(const BenchRun& run, const LoadedScene& s, double& ms) {
    const auto start = std::chrono::steady_clock::now();
    FrameResult f;
    for (const Light& l : s.scene.lights) f.masks.push_back(raycastMask(*s.rt, s.scene.camera, run.o.width, run.o.height, l).mask);
    ms = msSince(start);
    return f;
}

void timeMethods(const BenchRun& run, const LoadedScene& s, std::vector<Timed>& timed) {
    Renderer& renderer = run.gpu.renderer();
    const int frames = run.o.warmup + run.o.repeats;
    const auto render = [&](Timed& t, int i) {
        run.progress.show(run.done++, s.scene.name + ": " + t.config.label + (i < run.o.warmup ? " (warm-up " : " (frame ") +
                                          std::to_string(i < run.o.warmup ? i + 1 : i - run.o.warmup + 1) + "/" +
                                          std::to_string(i < run.o.warmup ? run.o.warmup : run.o.repeats) + ")");
        double ms = 0.0;
        if (t.config.raycast) t.frame = raycastFrame(run, s, ms);
        else t.frame = renderFrame(renderer, s.gpu, t.fs), ms = methodMs(t.frame, t.config.method);
        return ms;
    };
    for (int i = 0; i < run.o.warmup; ++i)
        for (Timed& t : timed) render(t, i);
    for (int i = run.o.warmup; i < frames; ++i)
        for (Timed& t : timed) {
            t.ms.push_back(render(t, i));
            double g = 0, st = 0, sh = 0;
            for (const LightStats& l : t.frame.lights) g += l.generateMs, st += l.stencilMs, sh += l.shadeMs;
            t.gen.push_back(g), t.stencil.push_back(st), t.shade.push_back(sh);
        }
}

// The variants (the exact cuts that are switches) must leave auto's masks alone: the pixels whose
// mask differs from auto's; -1: not compared.
int64_t masksDifferingFromAuto(const Timed& t, const std::vector<Timed>& timed) {
    const auto plain = std::find_if(timed.begin(), timed.end(), [](const Timed& p) { return p.config.label == "auto"; });
    if (plain == timed.end() || !t.config.variant) return -1;
    int64_t differing = 0;
    for (size_t l = 0; l < t.frame.masks.size() && l < plain->frame.masks.size(); ++l)
        for (size_t i = 0; i < t.frame.masks[l].pixels.size() && i < plain->frame.masks[l].pixels.size(); ++i)
            differing += t.frame.masks[l].pixels[i] != plain->frame.masks[l].pixels[i];
    return differing;
}

// The method's times, its error against the reference and, for the volume methods, the fill of
// one more frame, untimed (and its heat map with --fill-maps).
Row scoreMethod(const BenchRun& run, const LoadedScene& s, const Timed& t) {
    const Config& c = t.config;
    Row r;
    r.scene = s.scene.name;
    r.config = c.label;
    r.triangles = s.mesh.welded.triangleCount();
    r.medianMs = median(t.ms);
    r.minMs = *std::min_element(t.ms.begin(), t.ms.end());
    r.generateMs = median(t.gen), r.stencilMs = median(t.stencil), r.shadeMs = median(t.shade);
    for (size_t l = 0; l < s.refs.size(); ++l) r.cmp += compareMasks(t.frame.masks[l], s.refs[l].mask, &s.refs[l].grazing);
    if (c.raycast) r.buildMs = s.bvhMs;
    if (c.raycast || c.method == ShadowMethod::ShadowMap) return r;
    r.buildMs = s.prepareMs;
    FrameSettings fs = t.fs;
    fs.diagnostics.countFill = true;
    const FrameResult counted = renderFrame(run.gpu.renderer(), s.gpu, fs);
    r.stencilFragments = 0;
    for (const LightStats& l : counted.lights) r.stencilFragments += std::max<int64_t>(0, l.stencilFragments);
    std::string error;
    const std::string map = run.o.outDir + "/fill-" + s.scene.name + "-" + c.label + ".png";
    if (run.o.fillMaps && !writePng(run.outputs.add(map), fillHeatMap(counted.fill, run.o.width, run.o.height), error))
        throw UsageError(error);
    return r;
}

void printRow(const Row& r, int64_t differing) {
    std::cout << std::left << std::setw(18) << r.scene << std::setw(20) << r.config << std::right << std::fixed
              << std::setprecision(2) << std::setw(10) << r.medianMs << " ms  interior error " << std::setprecision(4)
              << r.cmp.interiorErrorPercent() << " %  boundary " << std::setprecision(2) << r.cmp.boundaryErrorPercent()
              << " %  total " << std::setprecision(4) << r.cmp.totalErrorPercent() << " %";
    if (r.stencilFragments >= 0) std::cout << "  stencil fragments " << r.stencilFragments;
    if (differing == 0) std::cout << "  masks = auto's";
    if (differing > 0) std::cout << "  MASKS DIFFER from auto's in " << differing << " pixels";
    std::cout << "\n";
}

// One scene: every selected method timed, then scored and printed, one row each.
void benchScene(const BenchRun& run, const bench::BenchScene& scene, std::vector<Row>& rows) {
    run.progress.show(run.done, scene.name + ": reference and BVH");
    LoadedScene s = loadBenchScene(run, scene);
    std::vector<Timed> timed = methodsToTime(run.o, scene);
    timeMethods(run, s, timed);
    for (const Timed& t : timed) {
        const int64_t differing = masksDifferingFromAuto(t, timed);
        run.progress.show(run.done, scene.name + ": scoring " + t.config.label);
        const Row r = scoreMethod(run, s, t);
        run.progress.interrupt();
        printRow(r, differing);
        rows.push_back(r);
    }
    destroyScene(run.gpu.renderer(), s.gpu);
}

// The CSV and both charts; outputs.commit() keeps them (and the fill maps) only when the run
// stands.
int writeOutputs(const BenchRun& run, const std::vector<Row>& rows, const std::vector<std::string>& sceneNames,
                 const std::vector<std::string>& configNames) {
    const BenchAccuracyOptions& o = run.o;
    const std::string csv = o.outDir + "/accuracy.csv", gp = o.outDir + "/accuracy.gp", png = o.outDir + "/accuracy.png";
    const std::string fillGp = o.outDir + "/fill.gp", fillPng = o.outDir + "/fill.png";
    writeCsv(run.outputs.add(csv), rows);
    const std::string device = run.gpu.deviceName();
    int rc = plotChart(run.outputs, gp, png, [&](const std::string& to) {
        return chartScript(rows, sceneNames, configNames, to, device, o.width, o.height);
    });
    const int fillRc = plotChart(run.outputs, fillGp, fillPng, [&](const std::string& to) {
        return fillChartScript(rows, sceneNames, configNames, to, device, o.width, o.height);
    });
    if (rc == 0) rc = fillRc;
    // A chart gnuplot could not draw still leaves the measurements and the scripts (exit 3).
    const int status = run.gpu.exitStatus(rc == 0 ? 0 : 3);
    if (status == 0 || status == 3) run.outputs.commit();
    std::cout << "wrote " << csv << (rc == 0 ? ", " + png + " and " + fillPng : " (gnuplot failed; chart scripts in " + o.outDir + ")")
              << "\n";
    return status;
}

}  // namespace

void addBenchAccuracyCommand(CLI::App& app, BenchAccuracyOptions& o) {
    app.add_option("--out-dir", o.outDir, "where accuracy.csv and accuracy.png go");
    app.add_option("--width", o.width, "image width")->check(CLI::Range(16, 8192));
    app.add_option("--height", o.height, "image height")->check(CLI::Range(16, 8192));
    app.add_option("--repeats", o.repeats, "timed frames per method (median)")->check(CLI::Range(1, 1000));
    app.add_option("--warmup", o.warmup, "untimed frames first")->check(CLI::Range(0, 100));
    app.add_option("--scene", o.scenes, "only these scenes (repeatable)");
    app.add_option("--method", o.methods, "only these methods, e.g. zfail or shadowmap-2048 (repeatable)");
    app.add_flag("--fill-maps", o.fillMaps, "write fill-<scene>-<method>.png heat maps of the stencil pass's fragments");
    addFillCutFlags(app, o.fillCuts);
    addDeviceOptions(app, o.device, o.validate);
}

int runBenchAccuracy(const BenchAccuracyOptions& o) {
    checkNames(o);
    // Checked before the work; written only at the end, all or none.
    OutputFiles outputs;
    outputs.folder(o.outDir, "--out-dir");
    std::vector<std::string> skipped;
    const std::vector<bench::BenchScene> scenes = bench::accuracyScenes(float(o.width) / float(o.height), &skipped, o.scenes);
    for (const std::string& s : skipped) std::cerr << "note: scene '" << s << "' skipped: its mesh file is not installed\n";
    GpuSession gpu(o.device, validationRequested(o.validate));
    const unsigned threads = lavapipeThreads();
    if (o.methods.empty() || std::find(o.methods.begin(), o.methods.end(), "raycast") != o.methods.end())
        std::cout << "raycast: Embree on " << threads << " thread" << (threads == 1 ? "" : "s")
                  << " (lavapipe's: LP_NUM_THREADS, else its default), BVH build apart from frame_ms\n";
    int frames = 0;
    for (const bench::BenchScene& scene : scenes)
        if (selected(o.scenes, scene.name)) frames += int(methodsToTime(o, scene).size()) * (o.warmup + o.repeats);
    Progress progress(frames);  // on a terminal only
    int done = 0;
    const BenchRun run{o, gpu, outputs, threads, progress, done};
    std::vector<Row> rows;
    std::vector<std::string> sceneNames, configNames;
    for (const Config& c : allConfigs())
        if (selected(o.methods, c.label, c.alt())) configNames.push_back(c.label);
    for (const bench::BenchScene& scene : scenes) {
        if (!selected(o.scenes, scene.name)) continue;
        sceneNames.push_back(scene.name);
        benchScene(run, scene, rows);
    }
    progress.show(frames, "done");
    return writeOutputs(run, rows, sceneNames, configNames);
}

}  // namespace svgen::cli
