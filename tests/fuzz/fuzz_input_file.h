// What the loader fuzz targets share. The loaders take a path, so a fuzz input goes to a file
// first: one per process under /tmp (libFuzzer's -jobs/-fork workers each get their own), removed
// when the FuzzInputFile goes.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

#include "samples/scene.h"

namespace svgen::fuzz {

class FuzzInputFile {
public:
    // Writes data to /tmp/svgen-fuzz-<pid><extension>; aborts when that fails (a broken
    // harness, not a finding).
    FuzzInputFile(const uint8_t* data, size_t size, const std::string& extension);
    ~FuzzInputFile();
    FuzzInputFile(const FuzzInputFile&) = delete;
    FuzzInputFile& operator=(const FuzzInputFile&) = delete;
    const std::string& path() const { return path_; }

private:
    std::string path_;
};

// The budget the loader targets run under: small enough that a file that passes validation
// cannot expand past a few hundred MiB (libFuzzer's default -rss_limit_mb is 2048).
SceneBudget fuzzBudget();

// Aborts (a libFuzzer finding) when a load reported failure without a one-line message, or
// succeeded with a mesh that breaks the TriangleMesh contract.
void checkLoadResult(bool ok, const Scene& scene, const std::string& error);

}  // namespace svgen::fuzz
