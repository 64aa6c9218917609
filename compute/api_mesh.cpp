// Public API (compute/svgen.h): meshes registered from CPU arrays.
#include <cmath>
#include <cstring>

#include "api_internal.h"
#include "vk/barrier.h"

namespace svgen {
namespace {

TriangleMesh meshFrom(const MeshDesc& d) {
    require(d.vertexCount == 0 || d.positions, "svgen::createMesh: positions is null");
    require(d.positionStride >= 12 && d.positionStride % 4 == 0, "svgen::createMesh: positionStride must be a multiple of 4, at least 12");
    require(d.indexCount % 3 == 0, "svgen::createMesh: indexCount " + std::to_string(d.indexCount) + " is not a multiple of 3");
    require(d.indexCount == 0 || d.indices, "svgen::createMesh: indices is null");
    TriangleMesh m;
    m.positions.resize(d.vertexCount);
    const auto* bytes = reinterpret_cast<const uint8_t*>(d.positions);
    for (uint32_t v = 0; v < d.vertexCount; ++v) {
        std::memcpy(&m.positions[v], bytes + size_t(v) * d.positionStride, 12);
        const glm::vec3& p = m.positions[v];
        require(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && std::fabs(p.x) <= 1e15f && std::fabs(p.y) <= 1e15f &&
                    std::fabs(p.z) <= 1e15f,
                "svgen::createMesh: vertex " + std::to_string(v) + " is not finite or beyond 1e15");
    }
    m.indices.resize(d.indexCount);
    for (uint32_t i = 0; i < d.indexCount; ++i) {
        const uint32_t index = d.indexType == IndexType::Uint16 ? static_cast<const uint16_t*>(d.indices)[i]
                                                                : static_cast<const uint32_t*>(d.indices)[i];
        require(index < d.vertexCount, "svgen::createMesh: index " + std::to_string(i) + " is " + std::to_string(index) +
                                           ", beyond the " + std::to_string(d.vertexCount) + " vertices");
        m.indices[i] = index;
    }
    return m;
}

}  // namespace

Mesh* createMesh(Context* ctx, const MeshDesc& desc, VkCommandBuffer cmd) {
    require(ctx && cmd, "svgen::createMesh: context and upload command buffer are required");
    const TriangleMesh input = meshFrom(desc);
    auto* m = new Mesh;
    try {
        std::vector<uint32_t> classes, remap;
        if (desc.weldClasses) classes.assign(desc.weldClasses, desc.weldClasses + desc.vertexCount);
        m->welded = weldPositions(input, desc.weldClasses ? &classes : nullptr, &remap);
        m->edges = buildEdgeBuffer(m->welded);
        m->callerVertices = desc.vertexCount;
        m->upload = vk::recordedUploader(ctx->dev, cmd);
        m->gpu = uploadGeneratorMesh(m->upload, m->welded, m->edges);
        std::vector<uint32_t> map(m->welded.positions.size(), UINT32_MAX);
        for (uint32_t v = 0; v < desc.vertexCount; ++v) {
            uint32_t& slot = map[remap[v]];
            if (slot == UINT32_MAX) slot = v;
        }
        m->weldMap = vk::createStorageBuffer(m->upload, map.data(), map.size() * 4);
        vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                          VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT,
                          VK_ACCESS_2_SHADER_READ_BIT | VK_ACCESS_2_INDEX_READ_BIT);
    } catch (const Error&) {
        destroyMesh(ctx, m);
        throw;
    } catch (const std::exception& e) {
        destroyMesh(ctx, m);
        throw Error(std::string("svgen::createMesh: ") + e.what());
    }
    return m;
}

void finishMeshUpload(Context*, Mesh* m) {
    if (m) vk::releaseStaging(m->upload);
}

void destroyMesh(Context* ctx, Mesh* m) {
    if (!m) return;
    vk::releaseStaging(m->upload);
    destroyGeneratorMesh(ctx->dev, m->gpu);
    vk::destroyBuffer(ctx->dev, m->weldMap);
    delete m;
}

MeshInfo meshInfo(const Mesh* m) {
    MeshInfo i;
    if (!m) return i;
    i.vertices = uint32_t(m->welded.positions.size());
    i.triangles = m->welded.triangleCount();
    i.edges = uint32_t(m->edges.edges.size());
    i.parts = uint32_t(m->edges.partBounds.size());
    i.closedParts = m->edges.closedParts;
    return i;
}

std::vector<uint32_t> triangleParts(const Mesh* m) {
    require(m != nullptr, "svgen::triangleParts: mesh is null");
    return m->edges.triPart;
}

MeshBuffers meshBuffers(const Mesh* m) {
    MeshBuffers b;
    if (!m) return b;
    b.positions = m->gpu.positions.buffer;
    b.triangles = m->gpu.triangles.buffer;
    b.vertexCount = m->gpu.vertexCount;
    b.triangleCount = m->gpu.triangleCount;
    return b;
}

}  // namespace svgen
