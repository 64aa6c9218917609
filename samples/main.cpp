// svgen: GPU shadow volumes from the command line (the commands: cli_app.h).
#include <cstdlib>
#include <malloc.h>

#include "cli_app.h"

namespace {

// Lavapipe allocates and frees large blocks every frame (binned scenes, vertex output). By
// default glibc hands freed memory back to the kernel (trimming the heap top, unmapping large
// blocks), so the next frame page-faults it in again: measured on the engine benchmark, a third
// of the run's page faults and shadow-map frames up to 1.5x slower and far noisier. Keep it.
void keepFreedMemory() {
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    mallopt(M_TOP_PAD, 64 << 20);
    mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's largest (HEAP_MAX_SIZE / 2)
}

}  // namespace

int main(int argc, char** argv) {
    keepFreedMemory();
    setenv("MESA_VK_IGNORE_CONFORMANCE_WARNING", "1", 0);  // lavapipe's banner is not an error
    svgen::cli::CliApp cli;
    return cli.run(argc, argv);
}
