#include "fuzz_input_file.h"

#include <cstdio>
#include <cstdlib>
#include <unistd.h>

namespace svgen::fuzz {

FuzzInputFile::FuzzInputFile(const uint8_t* data, size_t size, const std::string& extension)
    : path_("/tmp/svgen-fuzz-" + std::to_string(getpid()) + extension) {
    std::FILE* f = std::fopen(path_.c_str(), "wb");
    if (!f) {
        std::perror(path_.c_str());
        std::abort();
    }
    const bool written = size == 0 || std::fwrite(data, 1, size, f) == size;
    if (std::fclose(f) != 0 || !written) {
        std::perror(path_.c_str());
        std::abort();
    }
}

FuzzInputFile::~FuzzInputFile() { std::remove(path_.c_str()); }

SceneBudget fuzzBudget() {
    SceneBudget budget;
    budget.maxTriangles = uint64_t(1) << 20;
    budget.maxBytes = uint64_t(64) << 20;
    return budget;
}

void checkLoadResult(bool ok, const Scene& scene, const std::string& error) {
    if (!ok) {
        if (error.empty() || error.find('\n') != std::string::npos) {
            std::fprintf(stderr, "load failed without a one-line error: '%s'\n", error.c_str());
            std::abort();
        }
        return;
    }
    const TriangleMesh& m = scene.mesh;
    if (m.indices.size() % 3 != 0) {
        std::fprintf(stderr, "loaded %zu indices, not a multiple of 3\n", m.indices.size());
        std::abort();
    }
    for (uint32_t i : m.indices)
        if (i >= m.positions.size()) {
            std::fprintf(stderr, "loaded index %u past %zu vertices\n", i, m.positions.size());
            std::abort();
        }
}

}  // namespace svgen::fuzz
