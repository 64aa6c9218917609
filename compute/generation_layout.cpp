#include "generation_layout.h"

#include <algorithm>
#include <stdexcept>

#include "../shaders/svgen_shared.h"
#include "error.h"

namespace svgen {
namespace {

// Which edge k of triangle v runs from a to b (v[k] == a, v[(k+1)%3] == b).
uint32_t edgeNumber(const uint32_t* v, uint32_t a, uint32_t b) {
    for (uint32_t k = 0; k < 3; ++k)
        if (v[k] == a && v[(k + 1) % 3] == b) return k;
    throw Error("edge buffer names an edge its triangle does not have");
}

}  // namespace

GenerationLayout buildGenerationLayout(const TriangleMesh& welded, const EdgeBuffer& edges) {
    const uint32_t n = welded.triangleCount();
    if (n >= (1u << 30)) throw InvalidInput("the generator handles fewer than 2^30 triangles");
    GenerationLayout g;
    g.vertexCount = uint32_t(welded.positions.size());
    const uint32_t parts = uint32_t(edges.partBounds.size());
    g.partClosed.assign(edges.partClosed.begin(), edges.partClosed.end());
    // Counting sort of the triangles by part, stable: generator id of original triangle t.
    g.partStart.assign(parts + 1, 0u);
    for (uint32_t t = 0; t < n; ++t) ++g.partStart[edges.triPart[t] + 1];
    for (uint32_t p = 0; p < parts; ++p) g.partStart[p + 1] += g.partStart[p];
    std::vector<uint32_t> cursor(g.partStart.begin(), g.partStart.end() - 1), toGen(n);
    g.triangles.resize(3 * size_t(n));
    g.triPart.resize(n);
    for (uint32_t t = 0; t < n; ++t) {
        const uint32_t p = edges.triPart[t], at = cursor[p]++;
        toGen[t] = at;
        g.triPart[at] = p;
        std::copy_n(&welded.indices[3 * size_t(t)], 3, &g.triangles[3 * size_t(at)]);
    }
    g.pairEdges.reserve(edges.edges.size());
    g.triAdjacency.assign(n, glm::uvec4(0u));
    for (const gpu::GpuEdge& e : edges.edges) {
        const uint32_t* refs = &edges.edgeTris[e.triOffset];
        if (e.triCount <= 2) {
            const uint32_t t0 = refs[0] >> 1, rev0 = refs[0] & gpu::SVGEN_EDGE_REVERSED;
            const uint32_t* v = &welded.indices[3 * size_t(t0)];
            const uint32_t k0 = rev0 ? edgeNumber(v, e.v1, e.v0) : edgeNumber(v, e.v0, e.v1);
            glm::uvec2 rec((toGen[t0] << 2) | k0, gpu::SVGEN_NO_TRIANGLE);
            glm::uvec4& adj = g.triAdjacency[toGen[t0]];
            uint32_t bits = gpu::SVGEN_ADJ_OWNED;
            if (e.triCount == 2) {
                const uint32_t t1 = refs[1] >> 1, rev1 = refs[1] & gpu::SVGEN_EDGE_REVERSED;
                const bool same = rev0 == rev1;
                rec.y = (toGen[t1] << 1) | (same ? 1u : 0u);
                // t0's edge k0 runs p -> q; t1 runs it p -> q (same) or q -> p, as its own edge k1.
                const uint32_t p = v[k0], q = v[(k0 + 1) % 3];
                const uint32_t* w = &welded.indices[3 * size_t(t1)];
                const uint32_t k1 = same ? edgeNumber(w, p, q) : edgeNumber(w, q, p);
                adj[k0] = w[(k1 + 2) % 3];
                bits |= gpu::SVGEN_ADJ_PAIR | (same ? gpu::SVGEN_ADJ_SAME : 0u) | (k1 << gpu::SVGEN_ADJ_K1_SHIFT);
            }
            if ((adj.w >> (gpu::SVGEN_ADJ_EDGE_BITS * k0)) & 0xffu) throw Error("two edges name one triangle edge");
            adj.w |= bits << (gpu::SVGEN_ADJ_EDGE_BITS * k0);
            g.pairEdges.push_back(rec);
        } else {
            gpu::GpuEdge f = e;
            f.triOffset = uint32_t(g.fanRefs.size());
            for (uint32_t k = 0; k < e.triCount; ++k)
                g.fanRefs.push_back((toGen[refs[k] >> 1] << 1) | (refs[k] & gpu::SVGEN_EDGE_REVERSED));
            g.fanEdges.push_back(f);
        }
    }
    return g;
}

void planLight(const std::vector<uint32_t>& partStart, const std::vector<uint8_t>& partClosed, glm::vec4 position,
               const std::vector<uint32_t>& partModes, LightPlan& plan) {
    plan.position = position;
    plan.uniform = true;
    plan.viewKnown = false;
    plan.clipFromObject = glm::mat4(1.0f);
    plan.group = 0;
    plan.farNormal = glm::vec3(0.0f);
    const size_t parts = partClosed.size();
    if (partModes.size() < parts) throw InvalidInput("one part mode per part is needed");
    plan.parts.resize(parts);
    uint64_t slots = 0;
    for (size_t p = 0; p < parts; ++p) {
        const uint32_t mode = partModes[p];
        uint32_t flags = 0;
        if (mode & gpu::SVGEN_PART_ZFAIL) flags |= gpu::SVGEN_LIGHT_ZFAIL;
        if (partClosed[p] && !(mode & gpu::SVGEN_PART_OPEN)) flags |= gpu::SVGEN_LIGHT_CLOSED_FORM;
        if (mode & gpu::SVGEN_PART_SKIP) flags |= gpu::SVGEN_LIGHT_SKIP;
        const uint32_t stride = capStride(flags);
        plan.parts[p] = {int32_t(int64_t(slots) - int64_t(partStart[p]) * stride), flags};
        slots += uint64_t(partStart[p + 1] - partStart[p]) * stride;
        if (p > 0 && (plan.parts[p].capBase != plan.parts[0].capBase || plan.parts[p].flags != plan.parts[0].flags))
            plan.uniform = false;
    }
    if (slots >= (uint64_t(1) << 31)) throw InvalidInput("cap slots of one light exceed 2^31 indices");
    plan.capSlots = uint32_t(slots);
}

std::vector<uint32_t> withoutPlaceholders(const std::vector<uint32_t>& indices) {
    std::vector<uint32_t> out;
    out.reserve(indices.size());
    for (size_t i = 0; i + 2 < indices.size(); i += 3)
        if (!(indices[i] == indices[i + 1] && indices[i] == indices[i + 2])) out.insert(out.end(), &indices[i], &indices[i] + 3);
    return out;
}

}  // namespace svgen
