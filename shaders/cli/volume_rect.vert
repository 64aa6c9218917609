#version 450
// svgen render's own draws of a slot's doubling rectangle (samples/render/doubling_rect.h): two
// triangles over the NDC rectangle at VolumeDraw::doublingRectOffset (push: its word index) in
// the draws' indirect buffer. No attributes; the draw is indirect, 6 vertices or none.
layout(push_constant) uniform Push { uint word; } push;
layout(std430, binding = 0) readonly buffer Words { float words[]; };
layout(location = 0) out vec3 worldPos;  // unused; the fill count's fragment shader takes it

void main() {
    vec4 r = vec4(words[push.word], words[push.word + 1u], words[push.word + 2u], words[push.word + 3u]);
    const uint corner[6] = uint[6](0u, 1u, 2u, 2u, 1u, 3u);
    uint c = corner[gl_VertexIndex % 6];
    worldPos = vec3(0.0);
    gl_Position = vec4((c & 1u) != 0u ? r.z : r.x, (c & 2u) != 0u ? r.w : r.y, 0.5, 1.0);
}
