#include "cli_shared.h"

layout(push_constant) uniform Push { RasterParams params; };
