#include "numbers.h"

#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "usage_error.h"

namespace svgen::cli {

std::string numberProblem(const std::string& text) {
    const std::string quoted = "'" + text + "'";
    const char* begin = text.c_str();
    char* end = nullptr;
    errno = 0;
    const long double v = std::strtold(begin, &end);
    if (text.empty() || end == begin || *end != '\0' || std::isspace(static_cast<unsigned char>(text.front())))
        return quoted + " is not a number";
    if (!std::isfinite(v)) return quoted + " is not finite";
    if (std::fabs(v) > FLT_MAX || (errno == ERANGE && std::fabs(v) > 1.0L)) return quoted + " is out of range (beyond float's +-3.4e38)";
    return "";
}

glm::vec3 parseNumberTriple(const std::string& text, const std::string& flag, const std::string& form) {
    std::vector<std::string> parts(1);
    for (char c : text) {
        if (c == ',') parts.emplace_back();
        else parts.back() += c;
    }
    if (parts.size() != 3) throw UsageError(flag + " expects " + form + " (three comma-separated numbers), got '" + text + "'");
    glm::vec3 v;
    for (int i = 0; i < 3; ++i) {
        const std::string problem = numberProblem(parts[size_t(i)]);
        if (!problem.empty()) throw UsageError(flag + " expects " + form + ", got '" + text + "': " + problem);
        v[i] = std::strtof(parts[size_t(i)].c_str(), nullptr);
    }
    return v;
}

}  // namespace svgen::cli
