// A host process's heap setting for lavapipe: keep freed memory instead of handing it back.
#pragma once

namespace svgen::cli {

// Lavapipe allocates and frees large blocks every frame (binned scenes, vertex output). By
// default glibc hands freed memory back to the kernel (trimming the heap top, unmapping large
// blocks), so the next frame page-faults it in again: measured on the engine benchmark, a third
// of the run's page faults and shadow-map frames up to 1.5x slower and far noisier; samples/embed's
// city frames took 20 or 30 ms by turns without it, 21 ms with it. svgen render and samples/embed
// call it first thing in main (a process-wide malloc setting; the library never changes it).
void keepFreedMemory();

}  // namespace svgen::cli
