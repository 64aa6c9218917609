// The one rule for every number a user types: each numeric flag of every command (view_flags.h's
// applyNumberRule walks the flag registry and puts it on all of them) and each number inside a
// flag's value (--eye X,Y,Z, --light's position and @R,G,B colour). A number reads whole, is
// finite, and lies within float's range, because every svgen quantity ends up a float (so 1e308
// is refused even where a double holds it); only then is the flag's own range checked. NaN needs
// this rule: it passes every range check, every comparison with it being false.
#pragma once
#include <string>

#include <glm/vec3.hpp>

namespace svgen::cli {

// Empty when text is such a number; otherwise why not, as "'TEXT' is not a number" / "is not
// finite" / "is out of range".
std::string numberProblem(const std::string& text);

// Exactly three comma-separated numbers that each follow the rule; otherwise a UsageError
// "FLAG: ..." naming the flag and the value (form names what was expected, e.g. "X,Y,Z").
glm::vec3 parseNumberTriple(const std::string& text, const std::string& flag, const std::string& form);

}  // namespace svgen::cli
