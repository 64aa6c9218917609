// What the scene loaders (glTF, OBJ/OFF/STL/PLY) share: one error type for validation failures,
// the scene budget check, and one wrapper that turns any failure into a one-line message (with
// the notes gathered so far) and leaves the caller's scene untouched.
#pragma once
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>

#include "../compute/text.h"
#include "scene.h"

namespace svgen {

// A loader's validation failure; its message is the one-line error the user sees.
struct LoadError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// The file's extension, lower case, with its dot ("" when it has none).
std::string lowerExtension(const std::string& path);

// "1 triangle", "2 triangles".
std::string plural(uint64_t n, const std::string& one, const std::string& many);

// Throws LoadError when the counts exceed the budget. The message reads
// "<subject> <figure><qualifier>, over the budget of <limit> (<flag> raises it)".
void enforceBudget(const SceneBudget& budget, uint64_t vertices, uint64_t triangles, const std::string& subject,
                   const std::string& qualifier);

// Runs parse on a fresh Scene and moves it into scene on success. On failure returns false with
// error set: a LoadError's message, or "cannot load 'PATH': ...", followed by the notes the
// parse had gathered ("; note: ...").
bool guardedLoad(const std::string& path, Scene& scene, std::string& error, const std::function<void(Scene&)>& parse);

}  // namespace svgen
