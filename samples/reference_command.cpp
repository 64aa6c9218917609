#include "reference_command.h"

#include <chrono>
#include <iostream>

#include "eval/raycast.h"
#include "eval/image_io.h"
#include "output_files.h"
#include "scene_view.h"

namespace svgen::cli {

void addReferenceCommand(CLI::App& app, ReferenceOptions& o) {
    addViewOptions(app, o.view);
    app.add_option("--mask", o.mask, "reference mask (PNG; MASK_L<i>.png with several lights)")->required();
    app.add_option("--grazing", o.grazing, "also write the grazing-pixel mask (PNG, 255 = excluded from scoring)");
    app.add_option("--grazing-degrees", o.grazingDegrees, "terminator band left out of scoring")->check(CLI::Range(0.0f, 45.0f));
}

int runReference(const ReferenceOptions& o) {
    OutputFiles outputs;
    OutputFiles::check(o.mask, "--mask");
    if (!o.grazing.empty()) OutputFiles::check(o.grazing, "--grazing");
    SceneTime time;
    const Scene scene = loadPosedScene(o.view, &time);
    const ResolvedView view = resolveView(o.view, scene);
    const std::vector<Light>& lights = view.lights;
    const auto start = std::chrono::steady_clock::now();
    std::string error;
    RaycastScenePtr rt = buildRaycastScene(scene.mesh, error);
    if (!rt) throw std::runtime_error(error);
    for (size_t l = 0; l < lights.size(); ++l) {
        const ReferenceMask ref = raycastMask(*rt, view.camera, view.width, view.height, lights[l], o.grazingDegrees);
        if (!writePng(outputs.add(maskPath(o.mask, l, lights.size())), ref.mask, error)) throw UsageError(error);
        if (!o.grazing.empty() && !writePng(outputs.add(maskPath(o.grazing, l, lights.size())), ref.grazing, error))
            throw UsageError(error);
    }
    outputs.commit();
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::cout << "reference " << o.mask << " (" << view.width << "x" << view.height << ", "
              << scene.mesh.triangleCount() << " triangles, " << lights.size() << " light(s), " << ms << " ms)\n";
    return 0;
}

}  // namespace svgen::cli
