#include "view_flags.h"

#include <cstdio>
#include <cstdlib>

#include "numbers.h"

namespace svgen::cli {
namespace {

constexpr uint64_t kMaxTriangleBudget = uint64_t(1) << 26;  // what the loaders can hold at all
constexpr uint64_t kMaxSceneMiB = uint64_t(1) << 16;
constexpr const char* kTripleType = "X,Y,Z";
constexpr const char* kLightType = "point|dir:X,Y,Z[@R,G,B]";

// CLI11 puts "FLAG: " before a check's message: the parsers' own "FLAG " goes.
std::string withoutFlag(const std::string& message, const std::string& flag) {
    return message.rfind(flag + " ", 0) == 0 ? message.substr(flag.size() + 1) : message;
}

// The numbers inside a value, checked while parsing (before any scene is loaded) by the parser
// that reads them later; its UsageError is the check's message.
template <typename Parse>
CLI::Validator parsedBy(const std::string& flag, Parse parse) {
    return CLI::Validator(
        [flag, parse](std::string& text) {
            try {
                parse(text);
            } catch (const UsageError& e) {
                return withoutFlag(e.what(), flag);
            }
            return std::string();
        },
        "");
}

CLI::Validator vectorCheck(const std::string& flag) {
    return parsedBy(flag, [flag](const std::string& text) { parseVec3(text, flag); });
}

// lo < value < hi (CLI::Range includes its ends).
CLI::Validator openInterval(double lo, double hi) {
    return CLI::Validator(
        [lo, hi](std::string& text) {
            const double v = std::strtod(text.c_str(), nullptr);
            if (v > lo && v < hi) return std::string();
            char range[64];
            std::snprintf(range, sizeof range, "%g and %g", lo, hi);
            return "'" + text + "' must lie strictly between " + range;
        },
        "");
}

CLI::Validator positive() {
    return CLI::Validator(
        [](std::string& text) { return std::strtod(text.c_str(), nullptr) > 0.0 ? std::string() : "'" + text + "' is not positive"; }, "");
}

CLI::Validator numberCheck() {
    return CLI::Validator([](std::string& text) { return numberProblem(text); }, "");
}

}  // namespace

bool isNumericOption(const CLI::Option& option) {
    if (option.get_type_size() == 0) return false;  // a flag
    const std::string type = option.get_type_name();
    for (const char* numeric : {"FLOAT", "INT", "UINT", "NUMBER"})
        if (type.rfind(numeric, 0) == 0 && (type.size() == std::string(numeric).size() || type[std::string(numeric).size()] == ':'))
            return true;
    return false;
}

void applyNumberRule(CLI::App& app) {
    for (CLI::Option* option : app.get_options())
        if (isNumericOption(*option)) option->check(numberCheck());
    for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) applyNumberRule(*sub);
}

void addViewOptions(CLI::App& app, ViewOptions& o) {
    app.add_option("scene", o.scene, "glTF 2.0 scene (.gltf/.glb), a mesh (.obj/.off/.stl/.ply), or builtin:NAME")->required();
    CLI::Option* width = app.add_option("--width", o.width, "image width in pixels")->check(CLI::Range(1, kMaxImageSide));
    CLI::Option* height = app.add_option("--height", o.height, "image height in pixels")->check(CLI::Range(1, kMaxImageSide));
    app.add_option("--camera", o.camera, "the scene's camera N (0-based, scene order; default: its first perspective camera)")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--eye", o.eye, "camera position X,Y,Z")->check(vectorCheck("--eye"))->type_name(kTripleType);
    app.add_option("--target", o.target, "point the camera looks at X,Y,Z")->check(vectorCheck("--target"))->type_name(kTripleType);
    app.add_option("--up", o.up, "camera up vector X,Y,Z")->check(vectorCheck("--up"))->type_name(kTripleType);
    app.add_option("--fov", o.fov, "vertical field of view in degrees")->check(openInterval(0.0, 180.0));
    app.add_option("--near", o.nearDist, "near plane distance")->check(positive());
    app.add_option("--light", o.lights, "point:X,Y,Z (position) or dir:X,Y,Z (direction the rays travel), optionally @R,G,B (linear colour, default 1,1,1; lights add); repeatable")
        ->check(parsedBy("--light", [](const std::string& text) { parseLight(text); }))
        ->type_name(kLightType);
    app.add_option("--time", o.time, "animated glTF: seconds on the animation's timeline (clamped to each sampler's range)")
        ->check(CLI::Range(-1e9, 1e9));
    app.add_option("--animation", o.animation, "animated glTF: the animation to play, by index or name (default: the first)");
    app.add_option("--max-triangles", o.maxTriangles, "scene budget: triangles after node instancing (default 4000000)")
        ->check(CLI::Range(uint64_t(1), kMaxTriangleBudget));
    app.add_option("--max-scene-mb", o.maxSceneMiB, "scene budget: MiB of expanded vertices, indices and colours (default 256)")
        ->check(CLI::Range(uint64_t(1), kMaxSceneMiB));
    // Thrown while CLI11 parses, so it must be one of its errors to come out as a usage error.
    app.callback([&o, width, height] {
        o.widthGiven = width->count() > 0;
        o.heightGiven = height->count() > 0;
        try {
            checkImageBudget(o);
        } catch (const UsageError& e) {
            throw CLI::ValidationError(e.what());
        }
    });
}

}  // namespace svgen::cli
