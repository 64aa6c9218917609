// svgen: GPU shadow volumes from the command line (the commands: cli_app.h).
#include <cstdlib>

#include "cli_app.h"
#include "keep_freed_memory.h"

int main(int argc, char** argv) {
    svgen::cli::keepFreedMemory();
    setenv("MESA_VK_IGNORE_CONFORMANCE_WARNING", "1", 0);  // lavapipe's banner is not an error
    svgen::cli::CliApp cli;
    return cli.run(argc, argv);
}
