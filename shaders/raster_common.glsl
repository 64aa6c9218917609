#include "svgen_shared.h"

layout(push_constant) uniform Push { RasterParams params; };
