// Generation at the memory-bandwidth floor. For every mesh and light count, three methods do the
// same work — facing, caps and silhouette sides of z-fail volumes (caps on every part) for L point
// lights in one pass over the mesh:
//   gpu   svgen::record (the public API; all lights in one dispatch), GPU time between two
//         timestamps around it;
//   cpu1  compute/cpu_generator.cpp on one thread;
//   cpuN  the same split across all hardware threads.
// Warm: one untimed run, then the median (and minimum) of --repeats runs.
// min_bytes is the least traffic the work needs whatever the method: positions (12 B a vertex) and
// triangle indices (12 B a triangle) read once, one 8-byte record per edge (two triangle
// references, Doom 3 BFG's silhouette record; non-manifold fans 16 B + 4 B a triangle), and every
// emitted index written once (4 B each, per light). The floor is min_bytes at the streaming read
// bandwidth measured in the same run (one thread, and all threads), over at least 256 MB.
#include "median.h"
#include "bench_generation_command.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <thread>

#include "render/cpu_generator.h"
#include "render/reference_generator.h"
#include "../compute/vk/barrier.h"
#include "cli_options.h"
#include "device_bandwidth.h"
#include "gpu_session.h"
#include "procedural.h"
#include "progress.h"
#include "../compute/generator.h"

namespace svgen::cli {
namespace {

const char* kEngine = "/usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb";
// Many small closed parts: 10,000 boxes (12 triangles each) on a ground quad (samples/procedural.h).
const char* kBoxes = "builtin:city-10000";

// Streaming read bandwidth in GB/s: the best of several sums over `bytes`, split across threads.
double streamReadGBps(const std::vector<uint64_t>& data, unsigned threads) {
    std::vector<uint64_t> sums(threads * 8);
    double best = 0;
    for (int rep = 0; rep < 5; ++rep) {
        const auto start = std::chrono::steady_clock::now();
        std::vector<std::thread> pool;
        for (unsigned w = 0; w < threads; ++w)
            pool.emplace_back([&, w] {
                const size_t n = data.size(), a = n * w / threads, b = n * (w + 1) / threads;
                uint64_t s0 = 0, s1 = 0, s2 = 0, s3 = 0;
                size_t i = a;
                for (; i + 4 <= b; i += 4) s0 += data[i], s1 += data[i + 1], s2 += data[i + 2], s3 += data[i + 3];
                for (; i < b; ++i) s0 += data[i];
                sums[w * 8] = s0 + s1 + s2 + s3;
            });
        for (std::thread& t : pool) t.join();
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        best = std::max(best, double(data.size() * 8) / s / 1e9);
    }
    uint64_t total = 0;
    for (uint64_t s : sums) total += s;
    if (total == 42) std::cout << "";  // keeps the sums alive
    return best;
}

struct Bandwidth {
    double one = 0, all = 0;
    unsigned threads = 1;
    uint64_t bytes = 0;
};

Bandwidth measureBandwidth() {
    Bandwidth b;
    b.threads = std::max(1u, std::thread::hardware_concurrency());
    std::vector<uint64_t> data(size_t(512) << 17);  // 512 MiB
    for (size_t i = 0; i < data.size(); ++i) data[i] = i * 0x9E3779B97F4A7C15ull;
    b.bytes = data.size() * 8;
    b.one = streamReadGBps(data, 1);
    b.all = streamReadGBps(data, b.threads);
    return b;
}

struct BenchMesh {
    std::string name;
    TriangleMesh welded;
    EdgeBuffer edges;
    GenerationLayout layout;
    glm::vec3 center{0.0f};
    float radius = 1.0f;
};

// A closed torus of at least n triangles (2 * major * minor of them).
TriangleMesh torusOf(uint64_t n) {
    const uint64_t half = std::max<uint64_t>(9, (n + 1) / 2);
    const int minor = std::max(3, int(std::lround(std::sqrt(double(half) / 2.0))));
    const int major = std::max(3, int((half + uint64_t(minor) - 1) / uint64_t(minor)));
    return procedural::torus(glm::vec3(0.0f), 1.0f, 0.3f, major, minor);
}

void prepare(BenchMesh& m, const TriangleMesh& mesh) {
    m.welded = weldPositions(mesh);
    m.edges = buildEdgeBuffer(m.welded);
    m.layout = buildGenerationLayout(m.welded, m.edges);
    const Bounds b = m.welded.bounds();
    m.center = b.center();
    m.radius = std::max(1e-3f, b.radius());
}

// L point lights around and above the mesh, outside its bounds (closed parts use the closed form).
// Point lights around and above the mesh, outside every part's box.
std::vector<Light> lightsFor(const BenchMesh& m, int lights) {
    std::vector<Light> out;
    for (int l = 0; l < lights; ++l) {
        const float a = 6.2831853f * (float(l) + 0.25f) / float(lights);
        out.push_back(Light::point(m.center + m.radius * glm::vec3(2.5f * std::cos(a), 1.5f + 0.1f * float(l), 2.5f * std::sin(a))));
    }
    return out;
}

// The CPU loops' plans: caps on every part (what svgen::record makes of the z-fail rule without
// culling for lights outside every part).
std::vector<LightPlan> plansFor(const BenchMesh& m, const std::vector<Light>& lights) {
    const std::vector<uint32_t> modes = uniformPartModes(m.edges, gpu::SVGEN_GEN_CAPS);
    std::vector<LightPlan> plans;
    for (const Light& l : lights) plans.push_back(planLight(m.layout, l.position, modes));
    return plans;
}

uint64_t inputBytes(const BenchMesh& m) {
    const GenerationLayout& g = m.layout;
    return 12ull * g.vertexCount + 12ull * g.triangleCount() + 8ull * g.pairEdges.size() + 16ull * g.fanEdges.size() +
           4ull * g.fanRefs.size();
}

struct Timing {
    double medianMs = 0, minMs = 0;
    uint64_t indices = 0;  // of the volumes over all lights (multiplicity counted)
    // gpu only, medians over the timed runs (ms; negative: not measured): the lights' upload, the
    // kernels (compute/generator.h's timestamps) and the position gather (svgen::updatePositions,
    // timed before the record and not part of medianMs).
    double uploadMs = -1, trianglesMs = -1, edgesMs = -1, sidesMs = -1, finalizeMs = -1, gatherMs = -1;
};

// Queries of timeGpu's pool: the gather's start, the record's start, the generator's own
// (kGeneratorTimestamps), the record's end.
constexpr uint32_t kGatherQuery = 0, kRecordQuery = 1, kGeneratorQuery = 2, kEndQuery = kGeneratorQuery + kGeneratorTimestamps,
                   kQueries = kEndQuery + 1;

// GPU: every light in one svgen::record (the public API: z-fail rule, no culling), timed by
// timestamps around it, with the generator's per-kernel timestamps in between; before it, in the
// same command buffer, svgen::updatePositions (the per-frame gather of a caller's positions),
// timed on its own. The first runs may overflow and grow the streams; the timed runs never do.
Timing timeGpu(GpuSession& gpu, Mesh* mesh, const std::vector<glm::vec3>& positions, const std::vector<Light>& lights, int repeats) {
    vk::Context& ctx = gpu.context();
    Renderer& r = gpu.renderer();
    VkQueryPoolCreateInfo qi{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    qi.queryType = VK_QUERY_TYPE_TIMESTAMP;
    qi.queryCount = kQueries;
    VkQueryPool pool;
    VK_CHECK(vkCreateQueryPool(ctx.dev.device, &qi, nullptr, &pool));
    vk::Buffer source = vk::createStorageBuffer(ctx, positions.data(), positions.size() * sizeof(glm::vec3));
    const GeneratorTimestamps kernels{pool, kGeneratorQuery};
    Volumes* volumes = createVolumes(r.api);
    RecordParams p;
    p.mesh = mesh;
    p.lights = lights.data();
    p.lightCount = uint32_t(lights.size());
    p.view = {Camera{}, 64, 64};
    p.policy.rule = VolumeRule::ZFail;
    p.policy.cullVolumes = false;
    FrameStatus last;
    const double period = ctx.dev.properties.limits.timestampPeriod * 1e-6;
    std::vector<double> ms, upload, tri, edges, sides, fin, gather;
    const auto run = [&](bool keep) {
        VkCommandBuffer cmd = vk::beginOneShot(ctx);
        vkCmdResetQueryPool(cmd, pool, 0, kQueries);
        vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool, kGatherQuery);
        updatePositions(r.api, mesh, cmd, PositionBuffer{source.buffer, 0, 12});
        vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool, kRecordQuery);
        setGeneratorTimestamps(&kernels);
        record(r.api, volumes, cmd, p);
        setGeneratorTimestamps(nullptr);
        vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool, kEndQuery);
        vk::submitAndWait(ctx, cmd);
        last = collect(r.api, volumes, p.frame++);
        uint64_t t[kQueries];
        VK_CHECK(vkGetQueryPoolResults(ctx.dev.device, pool, 0, kQueries, sizeof(t), t, 8, VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
        if (!keep) return;
        const auto between = [&](uint32_t a, uint32_t b) { return double(t[b] - t[a]) * period; };
        const uint32_t g = kGeneratorQuery;
        ms.push_back(between(kRecordQuery, kEndQuery));
        gather.push_back(between(kGatherQuery, kRecordQuery));
        upload.push_back(between(g, g + 1));
        tri.push_back(between(g + 1, g + 2));
        edges.push_back(between(g + 2, g + 3));
        sides.push_back(between(g + 3, g + 4));
        fin.push_back(between(g + 4, g + 5));
    };
    run(false);
    for (int grow = 0; last.overflowed && grow < 4; ++grow) run(false);
    run(false);  // warm-up at the final size
    for (int i = 0; i < repeats; ++i) run(true);
    if (last.overflowed) throw std::runtime_error("bench-generation: GPU output overflowed after resizing");
    Timing t;
    // The volume's indices, as the CPU loop emits them: a side the GPU writes once for two (open
    // parts, SideDoubling) counts twice, so the check below compares the same volume.
    for (const SlotCounters& c : last.slots) t.indices += 3ull * (c.sideTriangles + c.capTriangles);
    t.medianMs = median(ms);
    t.minMs = *std::min_element(ms.begin(), ms.end());
    t.uploadMs = median(upload), t.trianglesMs = median(tri), t.edgesMs = median(edges), t.sidesMs = median(sides);
    t.finalizeMs = median(fin), t.gatherMs = median(gather);
    destroyVolumes(r.api, volumes);
    vk::destroyBuffer(ctx.dev, source);
    vkDestroyQueryPool(ctx.dev.device, pool, nullptr);
    return t;
}

Timing timeCpu(const BenchMesh& m, const std::vector<LightPlan>& plans, unsigned threads, int repeats) {
    CpuGeneration state;
    generateOnCpu(state, m.layout, m.welded.positions, plans, threads);  // warm-up, sizes the buffers
    std::vector<double> ms;
    for (int i = 0; i < repeats; ++i) {
        const auto start = std::chrono::steady_clock::now();
        generateOnCpu(state, m.layout, m.welded.positions, plans, threads);
        ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    Timing t;
    for (const CpuLightOutput& o : state.lights) t.indices += o.indexCount();
    t.medianMs = median(ms);
    t.minMs = *std::min_element(ms.begin(), ms.end());
    return t;
}

struct Row {
    std::string mesh, method;
    uint64_t triangles = 0;
    int lights = 0;
    Timing t;
    uint64_t minBytes = 0;
};

// A per-kernel column: empty where the method does not measure it.
std::string msCell(double ms) {
    if (ms < 0.0) return "";
    std::ostringstream s;
    s << std::setprecision(6) << ms;
    return s.str();
}

void writeCsv(const std::string& path, const std::vector<Row>& rows, const Bandwidth& bw, const DeviceBandwidth& dbw,
              const std::string& device, int repeats) {
    std::ostringstream f;
    f << "triangles,lights,method,median_ms,min_bytes,gbps,floor1_ratio,floorN_ratio,mesh,min_ms,repeats,indices,"
         "bw1_gbps,bwN_gbps,threads,device,bwdev_gbps,floordev_ratio,upload_ms,triangles_ms,edges_ms,sides_ms,finalize_ms,"
         "gather_ms\n";
    f << std::setprecision(6);
    for (const Row& r : rows) {
        const double gbps = double(r.minBytes) / (r.t.medianMs * 1e-3) / 1e9;
        f << r.triangles << ',' << r.lights << ',' << r.method << ',' << r.t.medianMs << ',' << r.minBytes << ',' << gbps << ','
          << bw.one / gbps << ',' << bw.all / gbps << ',' << r.mesh << ',' << r.t.minMs << ',' << repeats << ',' << r.t.indices << ','
          << bw.one << ',' << bw.all << ',' << bw.threads << ",\"" << device << "\"," << dbw.gbps << ',';
        if (r.method == "gpu" && dbw.gbps > 0.0) f << dbw.gbps / gbps;  // the kernels against their own device's read floor
        for (double ms : {r.t.uploadMs, r.t.trianglesMs, r.t.edgesMs, r.t.sidesMs, r.t.finalizeMs, r.t.gatherMs}) f << ',' << msCell(ms);
        f << '\n';
    }
    writeText(path, f.str());
}

std::string plotScript(const std::string& png, const std::vector<Row>& rows, const std::vector<int>& lights, const Bandwidth& bw,
                       const std::string& device) {
    std::ostringstream s;
    s << "set terminal pngcairo size 1200,800 font ',11'\nset output " << gnuplotString(png) << "\n";
    s << "set title " << gnuplotString("svgen volume generation (" + device + "), z-fail caps, point lights, closed tori") << "\n";
    s << "set logscale xy\nset grid\nset key outside right top\nset xlabel 'triangles'\nset ylabel 'median ms'\n";
    s << "set format x '10^{%T}'\n";
    std::vector<std::string> series;
    std::ostringstream data;
    const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c"};
    const char* methods[] = {"gpu", "cpu1", "cpuN"};
    int block = 0;
    for (size_t li = 0; li < lights.size(); ++li)
        for (int mi = 0; mi < 3; ++mi) {
            std::vector<const Row*> pts;
            for (const Row& r : rows)
                if (r.mesh == "torus" && r.method == methods[mi] && r.lights == lights[li]) pts.push_back(&r);
            if (pts.empty()) continue;
            for (const Row* r : pts) data << r->triangles << ' ' << r->t.medianMs << '\n';
            data << "\n\n";
            std::ostringstream p;
            p << "$data index " << block++ << " using 1:2 with linespoints lc rgb '" << colours[mi] << "' dt " << (li + 1)
              << " pt " << (5 + 2 * int(li)) << " lw 2 title '" << methods[mi] << ", " << lights[li] << " light"
              << (lights[li] > 1 ? "s'" : "'");
            series.push_back(p.str());
        }
    // The single-thread bandwidth floor of each light count.
    for (size_t li = 0; li < lights.size(); ++li) {
        std::vector<const Row*> pts;
        for (const Row& r : rows)
            if (r.mesh == "torus" && r.method == "cpu1" && r.lights == lights[li]) pts.push_back(&r);
        if (pts.empty()) continue;
        for (const Row* r : pts) data << r->triangles << ' ' << double(r->minBytes) / (bw.one * 1e9) * 1e3 << '\n';
        data << "\n\n";
        std::ostringstream p;
        p << "$data index " << block++ << " using 1:2 with lines lc rgb '#777777' dt " << (li + 1) << " lw 1 title '1-thread floor, "
          << lights[li] << " light" << (lights[li] > 1 ? "s'" : "'");
        series.push_back(p.str());
    }
    s << "$data << EOD\n" << data.str() << "EOD\n";
    s << "plot ";
    for (size_t i = 0; i < series.size(); ++i) s << (i ? ", \\\n     " : "") << series[i];
    s << "\n";
    return s.str();
}

}  // namespace

void addBenchGenerationCommand(CLI::App& app, BenchGenerationOptions& o) {
    app.add_option("--csv", o.csv, "CSV file to write")->required();
    app.add_option("--triangles", o.triangles, "closed torus of at least N triangles (repeatable; default 1k 10k 100k 1M 4M)")
        ->check(CLI::Range(uint64_t(8), uint64_t(1) << 26));
    app.add_option("--lights", o.lights, "point lights in one dispatch (repeatable; default 1 4 16)")
        ->check(CLI::Range(1, int(kMaxLights)));
    app.add_option("--repeats", o.repeats, "timed runs per row (median and minimum reported)")->check(CLI::Range(1, 1000));
    app.add_option("--plot", o.plot, "log-log chart of time against triangles (PNG, needs gnuplot)");
    app.add_flag("--no-engine", o.noEngine, "leave out the rows of the 121k-triangle engine mesh");
    app.add_flag("--no-boxes", o.noBoxes, "leave out the rows of builtin:city-10000 (boxes10k: 10,000 closed boxes, 120k triangles)");
    addDeviceOptions(app, o.device, o.validate);
}

int runBenchGeneration(const BenchGenerationOptions& o) {
    // Checked now, not after the benchmark's minutes of work.
    OutputFiles outputs;
    OutputFiles::check(o.csv, "--csv");
    if (!o.plot.empty()) OutputFiles::check(o.plot, "--plot");
    std::vector<uint64_t> sizes = o.triangles;
    if (sizes.empty()) sizes = {1000, 10000, 100000, 1000000, 4000000};
    std::vector<int> lights = o.lights;
    if (lights.empty()) lights = {1, 4, 16};
    GpuSession gpu(o.device, validationRequested(o.validate));
    const std::string device = gpu.deviceName();
    std::cout << "measuring memory bandwidth (streaming read of 512 MiB) ..." << std::endl;
    const Bandwidth bw = measureBandwidth();
    std::cout << std::fixed << std::setprecision(2) << "bandwidth: " << bw.one << " GB/s on 1 thread, " << bw.all << " GB/s on "
              << bw.threads << " threads\n";
    const DeviceBandwidth dbw = measureDeviceBandwidth(gpu.context(), 256ull << 20);
    if (dbw.gbps > 0.0)
        std::cout << "device: a compute kernel streams " << dbw.gbps << " GB/s (texel fetches, " << (dbw.bytes >> 20) << " MiB; "
                  << bw.one / dbw.gbps << "x below one CPU thread's loop)\n";

    std::vector<std::pair<std::string, std::string>> meshes;  // name, source
    for (uint64_t n : sizes) meshes.emplace_back("torus", std::to_string(n));
    if (!o.noEngine) {
        if (std::filesystem::exists(kEngine)) meshes.emplace_back("engine", kEngine);
        else std::cout << "note: " << kEngine << " not installed (assimp-testmodels); engine rows left out\n";
    }
    if (!o.noBoxes) meshes.emplace_back("boxes10k", kBoxes);
    std::vector<Row> rows;
    std::cout << std::left << std::setw(9) << "mesh" << std::right << std::setw(10) << "triangles" << std::setw(7) << "lights"
              << std::setw(7) << "method" << std::setw(11) << "median ms" << std::setw(11) << "min_bytes" << std::setw(8) << "GB/s"
              << std::setw(11) << "x 1T floor" << std::setw(11) << "x NT floor"
              << "   gpu kernels ms: upload triangles edges sides finalize (gather)\n";
    Progress progress(int(meshes.size() * lights.size() * 3));  // on a terminal only
    int done = 0;
    for (const auto& [name, source] : meshes) {
        BenchMesh m;
        m.name = name;
        progress.show(done, name + ": preparing the mesh");
        prepare(m, name == "torus" ? torusOf(std::stoull(source)) : loadScene(source).mesh);
        SceneGPU scene = uploadScene(gpu.renderer(), m.welded, m.edges);
        for (int l : lights) {
            const std::vector<Light> lightSet = lightsFor(m, l);
            const std::vector<LightPlan> plans = plansFor(m, lightSet);
            const std::string what = name + " " + std::to_string(m.welded.triangleCount()) + " tris, " + std::to_string(l) +
                                     " light" + (l > 1 ? "s" : "") + ": ";
            progress.show(done++, what + "gpu");
            const Timing g = timeGpu(gpu, scene.mesh, m.welded.positions, lightSet, o.repeats);
            progress.show(done++, what + "cpu1");
            const Timing c1 = timeCpu(m, plans, 1, o.repeats);
            progress.show(done++, what + "cpuN");
            const Timing cn = timeCpu(m, plans, bw.threads, o.repeats);
            progress.show(done, what + "done");
            if (g.indices != c1.indices || cn.indices != c1.indices)
                throw std::runtime_error("bench-generation: gpu and cpu emitted different index counts (" + std::to_string(g.indices) +
                                         " vs " + std::to_string(c1.indices) + ")");
            const uint64_t minBytes = inputBytes(m) + 4ull * c1.indices;
            progress.interrupt();
            for (const auto& [method, t] : {std::pair<const char*, Timing>{"gpu", g}, {"cpu1", c1}, {"cpuN", cn}}) {
                Row r{m.name, method, m.welded.triangleCount(), l, t, minBytes};
                rows.push_back(r);
                const double gbps = double(minBytes) / (t.medianMs * 1e-3) / 1e9;
                std::cout << std::left << std::setw(9) << r.mesh << std::right << std::setw(10) << r.triangles << std::setw(7) << l
                          << std::setw(7) << method << std::setw(11) << std::setprecision(3) << t.medianMs << std::setw(11)
                          << minBytes << std::setw(8) << std::setprecision(2) << gbps << std::setw(11) << bw.one / gbps
                          << std::setw(11) << bw.all / gbps;
                if (t.trianglesMs >= 0.0)
                    std::cout << std::setprecision(3) << "   " << t.uploadMs << " " << t.trianglesMs << " " << t.edgesMs << " " << t.sidesMs
                              << " " << t.finalizeMs << " (" << t.gatherMs << ")";
                std::cout << std::endl;
            }
        }
        destroyScene(gpu.renderer(), scene);
    }
    writeCsv(outputs.add(o.csv), rows, bw, dbw, device, o.repeats);
    int rc = 0;
    if (!o.plot.empty())
        rc = plotChart(outputs, o.plot + ".gp", o.plot, [&](const std::string& to) { return plotScript(to, rows, lights, bw, device); });
    const int status = gpu.exitStatus(0);
    if (status == 0) outputs.commit();
    std::cout << "wrote " << o.csv << "\n";
    if (!o.plot.empty()) std::cout << (rc == 0 ? "wrote " + o.plot : "gnuplot failed; chart script in " + o.plot + ".gp") << "\n";
    return status;
}

}  // namespace svgen::cli
