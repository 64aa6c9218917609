#version 450
#extension GL_GOOGLE_include_directive : require
// The API's volumes with their fill cuts (instance_volume.glsl, raster/fill_cuts.h).
#define SVGEN_INSTANCE_CUTS 1
#include "instance_volume.glsl"
