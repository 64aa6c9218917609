// `svgen animate`: frames at start + i / fps on the animation's timeline. The camera and default
// lights frame the union of every frame's pose bounds, so the view stays still while the scene
// moves. Per frame the CPU evaluates only the clip (node matrices, palette, morph weights and part
// boxes); positions are deformed, volumes generated and shadows drawn on the GPU.
#include "animate_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>

#include "eval/image_io.h"
#include "area_light.h"
#include "median.h"
#include "mask_path.h"
#include "output_files.h"
#include "progress.h"
#include "scene_view.h"

namespace svgen::cli {
namespace {

// Over the frames that measured it (negative: unavailable); -1 when none did.
double measuredMedian(std::vector<double> v) {
    v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return x < 0.0; }), v.end());
    return v.empty() ? -1.0 : median(v);
}

std::string ms(double v) {
    if (v < 0.0) return "n/a";
    char text[32];
    std::snprintf(text, sizeof text, "%.3f ms", v);
    return text;
}

void write(const std::string& path, const Image8& image) {
    std::string error;
    if (!writePng(path, image, error)) throw UsageError(error);
}

}  // namespace

std::string framePath(const std::string& pattern, int frame, const std::string& flag) {
    std::string out;
    int conversions = 0;
    for (size_t i = 0; i < pattern.size(); ++i) {
        if (pattern[i] != '%') {
            out += pattern[i];
            continue;
        }
        if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
            out += '%';
            ++i;
            continue;
        }
        size_t j = i + 1;
        const bool zero = j < pattern.size() && pattern[j] == '0';
        int width = 0;
        while (j < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[j])) && width < 100) width = width * 10 + (pattern[j++] - '0');
        if (j >= pattern.size() || pattern[j] != 'd' || width > 16)
            throw UsageError(flag + " '" + pattern + "': only %d or %0Nd (N <= 16) and %% may follow a percent sign");
        std::string digits = std::to_string(frame);
        if (int(digits.size()) < width) digits.insert(0, size_t(width) - digits.size(), zero ? '0' : ' ');
        out += digits;
        ++conversions;
        i = j;
    }
    if (conversions != 1) throw UsageError(flag + " '" + pattern + "' needs exactly one frame number (%d or %04d)");
    return out;
}

void addAnimateCommand(CLI::App& app, AnimateOptions& o) {
    RenderOptions& r = o.render;
    addViewOptions(app, r.view);
    app.add_option("--out", r.out, "colour frames, a pattern with one %d or %0Nd (e.g. DIR/frame_%04d.png)")->required();
    app.add_option("--mask", r.mask, "shadow-mask frames, a pattern like --out's (MASK_L<i> per light with several lights)");
    app.add_option("--fps", o.fps, "frames per second of animation time (default 24)")->check(CLI::Range(0.001, 1000.0));
    auto* frames = app.add_option("--frames", o.frames, "number of frames (default: the clip's length at --fps)")->check(CLI::Range(1, 100000));
    app.add_option("--duration", o.duration, "seconds of animation to render")->check(CLI::Range(0.0, 1e6))->excludes(frames);
    addShadowFlags(app, r);
}

int runAnimate(const AnimateOptions& o) {
    const RenderOptions& r = o.render;
    OutputFiles outputs;  // every frame or none (output_files.h)
    OutputFiles::check(framePath(r.out, 0, "--out"), "--out");
    if (!r.mask.empty()) OutputFiles::check(framePath(r.mask, 0, "--mask"), "--mask");
    FrameSettings settings = frameSettings(r);
    SceneTime time;
    Scene scene = loadPosedScene(r.view, &time);
    for (const std::string& note : scene.notes) std::cerr << "note: " << note << "\n";
    if (!scene.animation) throw UsageError("'" + r.view.scene + "' has no skins, morph targets or animations to play");
    const AnimationClip* clip = time.clip >= 0 ? &scene.animation->clips[size_t(time.clip)] : nullptr;
    const double start = r.view.time.value_or(clip ? double(clip->start) : 0.0);
    const double length = o.duration.value_or(clip ? std::max(0.0, double(clip->end) - start) : 0.0);
    const int count = o.frames.value_or(int(std::floor(length * o.fps + 1e-9)) + 1);
    if (count > 100000) throw UsageError("the sequence would have " + std::to_string(count) + " frames, more than 100000");

    GpuSession gpu(r.view.device, validationRequested(r.validate));
    gpu.renderer().requestedCapacity = r.indexCapacity;
    std::optional<GpuScene> sceneGpu(std::in_place, gpu.renderer(), scene);  // destroyed before the exit status
    const auto timeOf = [&](int i) { return SceneTime{time.clip, start + double(i) / o.fps}; };
    Bounds all = sceneGpu->motion()->bounds(timeOf(0));
    for (int i = 1; i < count; ++i) {
        const Bounds b = sceneGpu->motion()->bounds(timeOf(i));
        all.min = glm::min(all.min, b.min);
        all.max = glm::max(all.max, b.max);
    }
    // The file's camera and lights follow their nodes frame by frame; the framing and exposure hold
    // the whole sequence.
    const auto viewAt = [&](int i) {
        poseViewpoints(scene, timeOf(i));
        const ResolvedView view = resolveView(r.view, scene, &all);
        settings.view.width = view.width;
        settings.view.height = view.height;
        settings.view.camera = view.camera;
        settings.view.lights = pictureLights(r.picture, view.lights, all, settings.view.width, settings.view.height);
        return view;
    };
    for (const std::string& note : viewAt(0).notes) std::cerr << "note: " << note << "\n";

    Progress progress(count);  // on a terminal only
    std::vector<double> deform, generate, stencil, shade, frame;
    for (int i = 0; i < count; ++i) {
        if (i > 0) viewAt(i);
        const FrameResult f = sceneGpu->render(settings, timeOf(i));
        write(outputs.add(framePath(r.out, i, "--out")), f.color);
        if (!r.mask.empty()) {
            const std::vector<Image8> masks = clusterMasks(f.masks, r.picture.areaLight);
            for (size_t l = 0; l < masks.size(); ++l) write(outputs.add(maskPath(framePath(r.mask, i, "--mask"), l, masks.size())), masks[l]);
        }
        deform.push_back(f.deformMs);
        frame.push_back(f.frameMs);
        double g = 0.0, s = 0.0, h = 0.0;
        for (const LightStats& l : f.lights) g += l.generateMs, s += l.stencilMs, h += l.shadeMs;
        generate.push_back(f.lights.empty() || f.lights[0].generateMs < 0.0 ? -1.0 : g);
        stencil.push_back(s);
        shade.push_back(h);
        progress.show(i + 1, "frame " + std::to_string(i));
    }
    std::cout << "animated " << count << " frames of '" << r.view.scene << "' (" << (clip && !clip->name.empty() ? clip->name : "clip " + std::to_string(time.clip))
              << ", t = " << start << " .. " << start + double(count - 1) / o.fps << " s, " << settings.view.width << "x"
              << settings.view.height << ", " << settings.view.lights.size() << " light(s), " << r.method << ", " << gpu.deviceName() << ")\n";
    std::cout << "median per frame (all lights): deform " << ms(measuredMedian(deform)) << ", generation " << ms(measuredMedian(generate)) << ", stencil "
              << ms(measuredMedian(stencil)) << ", shading " << ms(measuredMedian(shade)) << ", frame " << ms(measuredMedian(frame)) << "\n";
    sceneGpu.reset();
    const int status = gpu.exitStatus(0);
    if (status == 0) outputs.commit();
    return status;
}

}  // namespace svgen::cli
