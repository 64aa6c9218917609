#include "keep_freed_memory.h"

#include <malloc.h>

namespace svgen::cli {

void keepFreedMemory() {
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    mallopt(M_TOP_PAD, 64 << 20);
    mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's largest (HEAP_MAX_SIZE / 2)
}

}  // namespace svgen::cli
