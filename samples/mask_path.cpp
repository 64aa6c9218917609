#include "mask_path.h"

namespace svgen::cli {

std::string maskPath(const std::string& base, size_t light, size_t count) {
    if (count <= 1) return base;
    const size_t slash = base.find_last_of('/');
    const size_t dot = base.find_last_of('.');
    const bool hasExt = dot != std::string::npos && (slash == std::string::npos || dot > slash);
    const std::string suffix = "_L" + std::to_string(light);
    return hasExt ? base.substr(0, dot) + suffix + base.substr(dot) : base + suffix;
}

}  // namespace svgen::cli
