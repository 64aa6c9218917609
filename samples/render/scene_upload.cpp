// A scene on the GPU for the CLI's renderer: the mesh registered with the public API (its uploads
// recorded into a one-shot command buffer), per-triangle colours, area-weighted vertex normals and
// the closed parts' triangles (vertex-normal extrusion).
#include <cstring>

#include "renderer.h"
#include "../../compute/error.h"
#include "../../compute/vk/calls.h"

namespace svgen {
namespace {

std::vector<float> areaWeightedNormals(const TriangleMesh& m) {
    std::vector<glm::vec3> n(m.positions.size(), glm::vec3(0.0f));
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
        const uint32_t a = m.indices[t], b = m.indices[t + 1], c = m.indices[t + 2];
        const glm::vec3 face = glm::cross(m.positions[b] - m.positions[a], m.positions[c] - m.positions[a]);
        n[a] += face, n[b] += face, n[c] += face;
    }
    std::vector<float> out(3 * n.size());
    for (size_t v = 0; v < n.size(); ++v) {
        const float len = glm::length(n[v]);
        const glm::vec3 u = len > 0.0f ? n[v] / len : glm::vec3(0.0f);
        out[3 * v] = u.x, out[3 * v + 1] = u.y, out[3 * v + 2] = u.z;
    }
    return out;
}

}  // namespace

SceneGPU uploadScene(Renderer& r, const TriangleMesh& welded, const EdgeBuffer& edges, const std::vector<uint32_t>* weldClasses) {
    vk::Context& ctx = *r.ctx;
    SceneGPU s;
    MeshDesc desc;
    desc.positions = welded.positions.empty() ? nullptr : &welded.positions[0].x;
    desc.vertexCount = uint32_t(welded.positions.size());
    desc.indices = welded.indices.data();
    desc.indexCount = uint32_t(welded.indices.size());
    if (weldClasses && weldClasses->size() != welded.positions.size()) throw InvalidInput("uploadScene: one weld class per vertex is needed");
    desc.weldClasses = weldClasses ? weldClasses->data() : nullptr;
    VkCommandBuffer cmd = vk::beginOneShot(ctx);
    try {
        s.mesh = createMesh(r.api, desc, cmd);
    } catch (...) {
        vkFreeCommandBuffers(ctx.dev.device, ctx.commandPool, 1, &cmd);
        throw;
    }
    vk::submitAndWait(ctx, cmd);
    finishMeshUpload(r.api, s.mesh);
    s.buffers = meshBuffers(s.mesh);
    s.bounds = welded.bounds();
    s.welded = &welded;
    s.edges = &edges;
    std::vector<float> colors(3 * size_t(welded.triangleCount()), 0.7f);
    for (size_t t = 0; t < welded.triangleColors.size() && t < welded.triangleCount(); ++t)
        std::memcpy(&colors[3 * t], &welded.triangleColors[t], 12);
    s.colors = vk::createStorageBuffer(ctx, colors.data(), colors.size() * 4);
    const std::vector<float> normals = areaWeightedNormals(welded);
    s.vertexNormals = vk::createStorageBuffer(ctx, normals.data(), normals.size() * 4);
    std::vector<uint32_t> closed;
    for (uint32_t t = 0; t < welded.triangleCount(); ++t)
        if (edges.triFlags[t] & gpu::SVGEN_TRI_CLOSED) closed.insert(closed.end(), &welded.indices[3 * t], &welded.indices[3 * t] + 3);
    s.closedIndexCount = uint32_t(closed.size());
    s.closedTriangles = vk::createStorageBuffer(ctx, closed.data(), closed.size() * 4, VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
    return s;
}

void destroyScene(Renderer& r, SceneGPU& s) {
    destroyMesh(r.api, s.mesh);
    for (vk::Buffer* b : {&s.colors, &s.vertexNormals, &s.closedTriangles}) vk::destroyBuffer(r.ctx->dev, *b);
    s = SceneGPU{};
}

}  // namespace svgen
