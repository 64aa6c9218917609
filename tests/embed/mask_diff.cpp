// svgen_mask_diff A.png B.png: compares two shadow masks pixel by pixel after decoding and prints
// "differ=N pixels=M geometry=G shadow=S": N pixels whose values differ, M pixels in all, G pixels
// where either mask has geometry (not 128), S pixels of A in shadow (0). Exit 0 when both are
// single-channel masks of one size, 2 otherwise. The embed test (run.cmake) holds N to its limit.
#include <cstdio>
#include <string>

#include "../../samples/eval/image_io.h"

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: svgen_mask_diff A.png B.png\n");
        return 2;
    }
    svgen::Image8 a, b;
    std::string error;
    if (!svgen::readPng(argv[1], a, error) || !svgen::readPng(argv[2], b, error)) {
        std::fprintf(stderr, "svgen_mask_diff: %s\n", error.c_str());
        return 2;
    }
    if (a.channels != 1 || b.channels != 1 || a.width != b.width || a.height != b.height) {
        std::fprintf(stderr, "svgen_mask_diff: %s is %dx%dx%d, %s is %dx%dx%d: not two masks of one size\n", argv[1], a.width, a.height,
                     a.channels, argv[2], b.width, b.height, b.channels);
        return 2;
    }
    size_t differ = 0, geometry = 0, shadow = 0;
    for (size_t i = 0; i < a.pixels.size(); ++i) {
        differ += a.pixels[i] != b.pixels[i];
        shadow += a.pixels[i] == svgen::kMaskShadow;
        geometry += a.pixels[i] != svgen::kMaskEmpty || b.pixels[i] != svgen::kMaskEmpty;
    }
    std::printf("differ=%zu pixels=%zu geometry=%zu shadow=%zu\n", differ, a.pixels.size(), geometry, shadow);
    return 0;
}
