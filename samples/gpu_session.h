// A headless Vulkan context + renderer for CLI commands, with the validation policy: validation
// is on when asked (--validate or SVGEN_VALIDATION=1), and any message it reports fails the run.
#pragma once
#include <functional>
#include <memory>
#include <string>

#include "../compute/adjacency.h"
#include "../raster/renderer.h"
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

// Where adjacency is built. Scene: coincident vertices weld whichever primitive they belong to,
// so touching primitives merge into one part. Primitive: only within a primitive
// (TriangleMesh::vertexGroups), so each primitive's parts stay its own: a closed primitive casts
// in closed form however it touches the others, and one edge buffer serves every instance of it.
enum class WeldScope { Scene, Primitive };

// The mesh the GPU consumes: welded, with its edge buffer.
struct PreparedMesh {
    TriangleMesh welded;
    EdgeBuffer edges;
    std::vector<uint32_t> weldClasses;  // per welded vertex its group (WeldScope::Primitive), else empty
};
// WeldScope::Primitive throws InvalidInput when mesh.vertexGroups is neither empty nor one per
// vertex (Scene ignores the groups).
PreparedMesh prepareMesh(const TriangleMesh& mesh, WeldScope scope = WeldScope::Scene);
// The weld classes of a soup for the scope: its groups (Primitive), else none (empty).
std::vector<uint32_t> weldGroups(const TriangleMesh& mesh, WeldScope scope);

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
