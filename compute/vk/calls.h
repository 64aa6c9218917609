// For svgen's own .cpp files only (never a header): unqualified vkXxx(...) calls inside namespace
// svgen go to the pointers of dispatch.h. Headers call vk::fn::vkXxx by name instead, so an
// application's code in namespace svgen keeps its own loader's symbols.
#pragma once
#include "dispatch.h"

namespace svgen {
using namespace vk::fn;
}  // namespace svgen
