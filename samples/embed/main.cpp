// svgen_embed: shadow masks drawn with svgen's public API on a Vulkan device of its own, as an
// embedding renderer would: its instance, device, queue, vertex buffer, depth/stencil and mask
// images; svgen records into its command buffers.
//
//   svgen_embed SCENE --mask MASK.png [--width 640] [--height 480] [--eye X,Y,Z --target X,Y,Z
//               --up X,Y,Z --fov DEGREES --near DIST] [--light point:X,Y,Z | --light dir:X,Y,Z]...
//               [--method auto|zfail|zpass] [--max-triangles N] [--max-scene-mb MB]
//               [--device NAME] [--validate] [--repeat N] [--stats STATS.json] [--fill-cuts LIST]
//
// The scene, camera, light and size flags are svgen render's (svgen::view_flags), the scene is
// loaded as svgen render loads it (svgen::scene), and the masks follow its contract and naming
// (MASK_L<i>.png with several lights): 0 in shadow or facing away, 255 lit, 128 no geometry.
// --repeat N (0 to 10000) draws the same frame N more times after the first (record, submit, wait
// for the fence each), as `svgen render --repeat N` does; the masks are the first frame's. --stats
// writes JSON: frame_ms, the median of the N warm frames' GPU times (the first frame's with N = 0;
// null without timestamps), measured as svgen render measures its frame_ms (ShadowMasks::draw),
// warm_frame_ms (each warm frame's), repeat, width, height, lights (per light {"light": [x,y,z,w]},
// as svgen render's), triangles (after welding), method, device and scene. Every output (masks,
// stats) is written only when the whole run succeeds.
// --fill-cuts picks RecordParams::cuts, for measuring what they save: all (the default), none, or
// a comma-separated list of scissor, depth, box, truncate (truncate needs box), tiles (tile
// culling, Auto: from 50k triangles).
// Exit status: 0 success, 2 bad arguments or unreadable input (svgen::InvalidInput included), 3
// device failure, 4 validation messages (--validate or SVGEN_VALIDATION=1).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <svgen/samples/keep_freed_memory.h>
#include <svgen/samples/mask_path.h>
#include <svgen/samples/median.h>
#include <svgen/samples/output_files.h>
#include <svgen/samples/scene_spec.h>
#include <svgen/samples/scene_view.h>
#include <svgen/samples/view_flags.h>

#include "caller_device.h"
#include "mask_png.h"
#include "shadow_masks.h"

namespace {

int report(const std::exception& e, int status) {
    std::string line = e.what();
    for (char& c : line)
        if (c == '\n' || c == '\r') c = ' ';
    std::cerr << "svgen_embed: error: " << line << "\n";
    return status;
}

svgen::PartPolicy policyFor(const std::string& method) {
    svgen::PartPolicy policy;
    if (method == "auto") policy.rule = svgen::VolumeRule::Auto;
    else if (method == "zfail") policy.rule = svgen::VolumeRule::ZFail;
    else if (method == "zpass") policy.rule = svgen::VolumeRule::ZPass;
    else throw svgen::cli::UsageError("--method must be auto, zfail or zpass (the API's volume rules), got '" + method + "'");
    return policy;
}

// --fill-cuts: all, none, or a comma-separated list of the cuts to keep on.
svgen::RecordParams::Cuts cutsFor(const std::string& list) {
    svgen::RecordParams::Cuts c;
    if (list == "all") return c;
    c.scissor = c.depthClip = c.boxClip = c.truncate = false;
    c.tiles = svgen::TileCulling::Off;
    if (list == "none") return c;
    size_t start = 0;
    while (start <= list.size()) {
        const size_t end = std::min(list.find(',', start), list.size());
        const std::string name = list.substr(start, end - start);
        if (name == "scissor") c.scissor = true;
        else if (name == "depth") c.depthClip = true;
        else if (name == "box") c.boxClip = true;
        else if (name == "truncate") c.truncate = true;
        else if (name == "tiles") c.tiles = svgen::TileCulling::Auto;
        else throw svgen::cli::UsageError("--fill-cuts takes all, none or a list of scissor, depth, box, truncate, tiles; got '" + list +
                                          "'");
        start = end + 1;
    }
    return c;
}

nlohmann::json timing(double ms) { return ms < 0.0 ? nlohmann::json(nullptr) : nlohmann::json(ms); }

bool validationRequested(bool flag) {
    const char* env = std::getenv("SVGEN_VALIDATION");
    return flag || (env && std::string(env) == "1");
}

}  // namespace

int main(int argc, char** argv) {
    svgen::cli::keepFreedMemory();  // as svgen render: lavapipe's per-frame blocks stay mapped
    setenv("MESA_VK_IGNORE_CONFORMANCE_WARNING", "1", 0);  // lavapipe's banner is not an error
    CLI::App app{"svgen_embed: shadow masks with svgen's public API on a device of its own"};
    svgen::cli::ViewOptions view;
    std::string mask, method = "auto", stats;
    bool validate = false;
    std::string fillCuts = "all";
    int repeat = 0;
    svgen::cli::addViewOptions(app, view);
    app.add_option("--mask", mask, "per-light shadow mask (PNG; MASK_L<i>.png with several lights)")->required();
    app.add_option("--method", method, "auto (default), zfail or zpass");
    app.add_option("--device", view.device, "Vulkan device name (substring); default: a discrete GPU, else integrated, else any");
    app.add_flag("--validate", validate, "enable Vulkan validation; any message fails the run (also SVGEN_VALIDATION=1)");
    app.add_option("--repeat", repeat, "draw the frame N more times; --stats gives their median time")->check(CLI::Range(0, 10000));
    app.add_option("--stats", stats, "frame time and run facts (JSON)");
    app.add_option("--fill-cuts", fillCuts, "all (default), none, or a list of scissor,depth,box,truncate,tiles (RecordParams::cuts)");
    svgen::cli::applyNumberRule(app);  // svgen render's rule for every number
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        return report(e, 2);
    }
    try {
        const svgen::PartPolicy policy = policyFor(method);
        const svgen::RecordParams::Cuts cuts = cutsFor(fillCuts);
        svgen::cli::OutputFiles outputs;  // the masks and stats, all or none (written when the run succeeds)
        svgen::cli::OutputFiles::check(mask, "--mask");
        if (!stats.empty()) svgen::cli::OutputFiles::check(stats, "--stats");
        // An animated glTF is posed on the CPU at --time: the positions this caller writes into its buffer.
        const svgen::Scene scene = svgen::cli::loadPosedScene(view);
        for (const std::string& note : scene.notes) std::cerr << "note: " << note << "\n";
        if (scene.mesh.triangleCount() == 0) throw svgen::cli::UsageError("'" + view.scene + "' has no triangles");
        const svgen::cli::ResolvedView resolved = svgen::cli::resolveView(view, scene);
        for (const std::string& note : resolved.notes) std::cerr << "note: " << note << "\n";
        const svgen::View v{resolved.camera, uint32_t(resolved.width), uint32_t(resolved.height)};
        const std::vector<svgen::Light>& lights = resolved.lights;

        embed::CallerDevice dev(view.device, validationRequested(validate));
        embed::ShadowMasks frame(dev, scene.mesh, v, lights, policy, cuts);
        const double firstMs = frame.draw();
        const std::vector<std::vector<uint8_t>> masks = frame.masks();
        std::vector<double> warmMs;
        for (int i = 0; i < repeat; ++i) warmMs.push_back(frame.draw());
        for (size_t l = 0; l < masks.size(); ++l)
            embed::writeMaskPng(outputs.add(svgen::cli::maskPath(mask, l, masks.size())), masks[l], v.width, v.height);
        if (!stats.empty()) {
            const bool timed = firstMs >= 0.0 && std::all_of(warmMs.begin(), warmMs.end(), [](double ms) { return ms >= 0.0; });
            nlohmann::json j;
            j["scene"] = view.scene;
            j["device"] = dev.name();
            j["method"] = method;
            j["fill_cuts"] = fillCuts;
            j["width"] = v.width;
            j["height"] = v.height;
            j["triangles"] = frame.triangles();
            nlohmann::json perLight = nlohmann::json::array();
            for (const svgen::Light& light : lights) {
                const glm::vec4 p = light.position;
                perLight.push_back({{"light", {p.x, p.y, p.z, p.w}}});
            }
            j["lights"] = perLight;
            j["repeat"] = repeat;  // 0: frame_ms is the first (cold) frame's; N: the median of N warm frames after it
            j["frame_ms"] = timed ? nlohmann::json(warmMs.empty() ? firstMs : svgen::cli::median(warmMs)) : nlohmann::json(nullptr);
            nlohmann::json warm = nlohmann::json::array();
            for (double ms : warmMs) warm.push_back(timing(ms));
            j["warm_frame_ms"] = warm;
            svgen::cli::writeText(outputs.add(stats), j.dump(2) + "\n");
        }
        std::cout << "wrote " << masks.size() << " mask(s) to " << mask << " (" << v.width << "x" << v.height << ", "
                  << scene.mesh.triangleCount() << " triangles, " << method << ", " << dev.name() << ")\n";
        if (dev.validationMessages()) {
            std::cerr << "svgen_embed: error: " << dev.validationMessages() << " validation message(s)\n";
            return 4;
        }
        outputs.commit();
        return 0;
    } catch (const svgen::cli::UsageError& e) {
        return report(e, 2);
    } catch (const svgen::InvalidInput& e) {  // what was passed to svgen breaks its contract
        return report(e, 2);
    } catch (const embed::NoSuitableDevice& e) {
        return report(e, 2);
    } catch (const std::exception& e) {  // svgen::Error (vk::VulkanError: the device), embed::DeviceError
        return report(e, 3);
    }
}
