#include "gpu_session.h"
#include "render/cli_shaders.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <iostream>

namespace svgen::cli {

bool validationRequested(bool flag) {
    const char* env = std::getenv("SVGEN_VALIDATION");
    return flag || (env && std::strcmp(env, "0") != 0 && *env);
}

GpuSession::GpuSession(const std::string& device, bool validation) {
    vk::ContextOptions options;
    options.getInstanceProcAddr = vkGetInstanceProcAddr;
    options.extraShaders = cli::findShader;
    options.validation = validation;
    options.deviceName = device;
    try {
        vk::createContext(ctx_, options);
        renderer_ = createRenderer(ctx_);
    } catch (...) {
        vk::destroyContext(ctx_);
        throw;
    }
}

GpuSession::~GpuSession() { close(); }

void GpuSession::close() {
    if (closed_) return;
    closed_ = true;
    destroyRenderer(renderer_);
    vk::destroyContext(ctx_);
}

uint32_t GpuSession::reportValidation() {
    const uint32_t n = ctx_.validationMessages.load();
    std::lock_guard<std::mutex> lock(ctx_.messageMutex);
    for (const std::string& m : ctx_.messages) std::cerr << "validation: " << m << "\n";
    ctx_.messages.clear();
    return n;
}

int GpuSession::exitStatus(int status) {
    close();
    if (reportValidation() == 0) return status;
    std::cerr << "svgen: error: Vulkan validation reported problems\n";
    return 4;
}

PreparedMesh prepareMesh(const TriangleMesh& mesh) {
    PreparedMesh p;
    p.welded = weldPositions(mesh);
    p.edges = buildEdgeBuffer(p.welded);
    return p;
}

std::string gnuplotString(const std::string& s) {
    std::string out = "'";
    for (char c : s) {
        if (c == '\n' || c == '\r') continue;
        out += c;
        if (c == '\'') out += '\'';
    }
    return out + "'";
}

int plotChart(OutputFiles& outputs, const std::string& gp, const std::string& png,
              const std::function<std::string(const std::string& png)>& script) {
    const std::string gpTemp = outputs.add(gp), pngTemp = outputs.add(png);
    writeText(gpTemp, script(pngTemp));
    const int rc = runGnuplot(gpTemp);
    writeText(gpTemp, script(png));
    return rc;
}

int runGnuplot(const std::string& script) {
    std::string program = "gnuplot", path = script;
    char* argv[] = {program.data(), path.data(), nullptr};
    pid_t pid;
    if (posix_spawnp(&pid, "gnuplot", nullptr, nullptr, argv, ::environ) != 0) return -1;
    int status = 0;
    if (waitpid(pid, &status, 0) < 0) return -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace svgen::cli
