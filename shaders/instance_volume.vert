#version 450
#extension GL_GOOGLE_include_directive : require
// The API's pre-pass, mask and uncut volumes (instance_volume.glsl).
#include "instance_volume.glsl"
