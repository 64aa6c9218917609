#include "picture_flags.h"

#include "../compute/svgen.h"
#include "area_light.h"
#include "usage_error.h"
#include "view_options.h"

namespace svgen::cli {

void addPictureFlags(CLI::App& app, PictureOptions& o) {
    app.add_option("--show", o.show,
                   "shaded (default); volumes: every light's shadow volumes drawn translucent in its colour over the "
                   "shaded scene; counts: per pixel, the stencil counts of all lights summed (how many volumes the "
                   "visible point is in), dimmed scene for 0, then blue, red, green, yellow, cyan, purple, grey for 1-7; "
                   "8 or more saturate to white");
    CLI::Option* area = app.add_option("--area-light", o.areaLight,
                                       "soft shadows: every light becomes N lights (1/N of its colour each) on a disc "
                                       "of --area-radius facing the scene centre, a sun N directions in a cone; "
                                       "--mask then writes each original light's lit fraction, floor(255 x lit/N)")
                            ->check(CLI::Range(1, int(kMaxLights)));
    app.add_option("--area-radius", o.areaRadius,
                   "--area-light's disc radius (default 0.05 x the scene's bounding radius); a sun's cone has half-angle "
                   "atan(R / scene radius)")
        ->check(CLI::PositiveNumber)
        ->needs(area);
}

FrameShow parseShow(const PictureOptions& o, ShadowMethod method) {
    FrameShow show;
    if (o.show == "shaded") return FrameShow::Shaded;
    if (o.show == "volumes") show = FrameShow::Volumes;
    else if (o.show == "counts") show = FrameShow::Counts;
    else throw UsageError("--show must be shaded, volumes or counts, got '" + o.show + "'");
    if (method == ShadowMethod::ShadowMap)
        throw UsageError("--show " + o.show + " needs a shadow-volume method; shadowmap has no volumes or stencil counts");
    if (show == FrameShow::Volumes && method == ShadowMethod::VertexNormal)
        throw UsageError("--show volumes draws the generated volumes (auto, zfail, zpass, cpu-zfail); vertex-normal extrudes "
                         "in its vertex shader and has none");
    return show;
}

std::vector<Light> pictureLights(const PictureOptions& o, const std::vector<Light>& lights, const Bounds& bounds, int width,
                                 int height) {
    const uint64_t total = uint64_t(lights.size()) * uint64_t(o.areaLight);
    if (total > kMaxLights)
        throw UsageError("--area-light " + std::to_string(o.areaLight) + " x " + std::to_string(lights.size()) + " light(s) = " +
                         std::to_string(total) + " lights, over svgen's limit of " + std::to_string(kMaxLights));
    if (uint64_t(width) * uint64_t(height) * total > kMaxPixels)
        throw UsageError("--width x --height x " + std::to_string(total) + " area-light samples exceeds the budget of " +
                         std::to_string(kMaxPixels) + " pixels (width x height x lights)");
    return spreadLights(lights, o.areaLight, o.areaRadius ? *o.areaRadius : defaultAreaRadius(bounds), bounds);
}

}  // namespace svgen::cli
