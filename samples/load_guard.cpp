#include "load_guard.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <new>

namespace svgen {
namespace {

constexpr size_t kNotesInError = 5;

std::string byteSize(uint64_t bytes) {
    if (bytes < (uint64_t(1) << 20)) return std::to_string(bytes) + " bytes";
    char text[32];
    std::snprintf(text, sizeof text, "%.1f MiB", double(bytes) / double(1 << 20));
    return text;
}

std::string withNotes(std::string error, const std::vector<std::string>& notes) {
    for (size_t i = 0; i < notes.size() && i < kNotesInError; ++i) error += "; note: " + oneLine(notes[i]);
    if (notes.size() > kNotesInError) error += "; and " + plural(notes.size() - kNotesInError, "more note", "more notes");
    return error;
}

}  // namespace

std::string lowerExtension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

std::string plural(uint64_t n, const std::string& one, const std::string& many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
}

void enforceBudget(const SceneBudget& budget, uint64_t vertices, uint64_t triangles, const std::string& subject,
                   const std::string& qualifier) {
    if (triangles > budget.maxTriangles)
        throw LoadError(subject + " " + plural(triangles, "triangle", "triangles") + qualifier + ", over the budget of " +
                        std::to_string(budget.maxTriangles) + " (--max-triangles raises it)");
    const uint64_t bytes = sceneBytes(vertices, triangles);
    if (bytes > budget.maxBytes)
        throw LoadError(subject + " " + byteSize(bytes) + qualifier + " (" + plural(vertices, "vertex", "vertices") + " at 12 bytes, " +
                        plural(triangles, "triangle", "triangles") + " at 24 bytes), over the budget of " + byteSize(budget.maxBytes) +
                        " (--max-scene-mb raises it)");
}

bool guardedLoad(const std::string& path, Scene& scene, std::string& error, const std::function<void(Scene&)>& parse) {
    Scene loaded;
    try {
        parse(loaded);
        scene = std::move(loaded);
        error.clear();
        return true;
    } catch (const LoadError& e) {
        error = e.what();
    } catch (const std::bad_alloc&) {
        error = "cannot load '" + path + "': out of memory";
    } catch (const std::exception& e) {
        error = "cannot load '" + path + "': " + oneLine(e.what());
    }
    error = withNotes(error, loaded.notes);
    return false;
}

}  // namespace svgen
