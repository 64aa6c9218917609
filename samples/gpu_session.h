// A headless Vulkan context + renderer for CLI commands, with the validation policy: validation
// is on when asked (--validate or SVGEN_VALIDATION=1), and any message it reports fails the run.
#pragma once
#include <functional>
#include <memory>
#include <string>

#include "../compute/adjacency.h"
#include "render/renderer.h"
#include "output_files.h"

namespace svgen::cli {

bool validationRequested(bool flag);

class GpuSession {
public:
    GpuSession(const std::string& device, bool validation);
    ~GpuSession();
    GpuSession(const GpuSession&) = delete;
    GpuSession& operator=(const GpuSession&) = delete;

    vk::Context& context() { return ctx_; }
    Renderer& renderer() { return renderer_; }
    std::string deviceName() const { return ctx_.dev.properties.deviceName; }
    // Validation messages so far; prints them to stderr.
    uint32_t reportValidation();
    // The command's exit status: 4 (with an error line) when validation reported anything, else
    // status. It destroys the renderer and the device first, where validation reports every object
    // still alive (a leak), so the caller must have destroyed its scenes; the session is closed then.
    int exitStatus(int status);

private:
    void close();
    vk::Context ctx_;
    Renderer renderer_;
    bool closed_ = false;
};

// The mesh the GPU consumes: welded, with its edge buffer.
struct PreparedMesh {
    TriangleMesh welded;
    EdgeBuffer edges;
};
PreparedMesh prepareMesh(const TriangleMesh& mesh);

// Runs gnuplot on a script file (no shell involved); returns its exit status, or -1 when it could
// not be started.
int runGnuplot(const std::string& script);
// A chart: its gnuplot script (made by script for a given PNG path) written to gp and run to draw
// png, both as outputs of the run; the script kept names png itself, so it can be run again by hand.
// Returns gnuplot's exit status (-1: it could not run); a chart gnuplot did not draw is not written.
int plotChart(OutputFiles& outputs, const std::string& gp, const std::string& png,
              const std::function<std::string(const std::string& png)>& script);
// A gnuplot single-quoted string literal of s (quotes doubled, line breaks dropped).
std::string gnuplotString(const std::string& s);

}  // namespace svgen::cli
