// Where `svgen render --mask` (and the embedding example) writes each light's mask.
#pragma once
#include <cstddef>
#include <string>

namespace svgen::cli {

// MASK.png -> MASK_L<i>.png when there are several lights; the path itself for one light.
std::string maskPath(const std::string& base, size_t light, size_t lightCount);

}  // namespace svgen::cli
