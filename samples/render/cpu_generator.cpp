#include "cpu_generator.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <thread>
#include <utility>

#include "../../compute/facing.h"
#include "../../compute/error.h"

namespace svgen {
namespace {

constexpr uint32_t kFar = gpu::SVGEN_FAR_BIT;

struct LightView {
    glm::vec4 position;
    const gpu::PartLight* parts;
    bool uniform;
};

inline int32_t weightOf(uint32_t code, uint32_t l) {
    const uint32_t b = (code >> (2 * l)) & 3u;
    return int32_t(b & 1u) - int32_t(b >> 1);
}

inline void put3(uint32_t* at, uint32_t a, uint32_t b, uint32_t c) {
    at[0] = a;
    at[1] = b;
    at[2] = c;
}

inline uint32_t weightFor(uint32_t f, uint32_t flags) {
    if (flags & gpu::SVGEN_LIGHT_SKIP) return gpu::SVGEN_WEIGHT_ZERO;
    if (f == gpu::SVGEN_FACING_FRONT) return gpu::SVGEN_WEIGHT_PLUS;
    if (f == gpu::SVGEN_FACING_BACK && !(flags & gpu::SVGEN_LIGHT_CLOSED_FORM)) return gpu::SVGEN_WEIGHT_MINUS;
    return gpu::SVGEN_WEIGHT_ZERO;
}

// The code with every 2-bit weight negated (+1 <-> -1).
inline uint32_t negated(uint32_t code) { return ((code & 0x55555555u) << 1) | ((code >> 1) & 0x55555555u); }

void emitQuads(std::vector<uint32_t>& out, uint32_t p, uint32_t q, int32_t m) {
    for (int32_t i = 0; i < m; ++i) {
        const uint32_t quad[6] = {p, p | kFar, q | kFar, p, q | kFar, q};
        out.insert(out.end(), quad, quad + 6);
    }
}

struct SideCounts {
    uint32_t silhouettes[gpu::SVGEN_MAX_LIGHTS] = {};
    uint32_t sides[gpu::SVGEN_MAX_LIGHTS] = {};
};

void emitEdge(uint32_t l, int32_t m, uint32_t p, uint32_t q, uint32_t flags, CpuGeneration& out, unsigned worker,
              SideCounts& counts) {
    const uint32_t n = uint32_t(std::abs(m));
    if (m < 0) std::swap(p, q);
    CpuLightOutput& o = out.lights[l];
    emitQuads((flags & gpu::SVGEN_LIGHT_ZFAIL) ? o.zfailSides[worker] : o.zpassSides[worker], p, q, int32_t(n));
    ++counts.silhouettes[l];
    counts.sides[l] += 2 * n;
}

// Triangles [begin, end), one pass over the same streams the GPU's triangle kernel reads
// (shaders/generate_triangles.comp): per triangle its vertices and 16-byte adjacency record;
// facing, code and caps for every light, then the silhouette test of each edge it owns, the
// neighbour's facing recomputed from the neighbour's own vertex order (the same operations the
// neighbour uses for itself, so both agree bitwise). Code words are stored only when fan edges
// read them afterwards. Returns placeholder triangles per light.
// kLights: the light count as a constant (every light loop unrolls), or 0 for lights.size().
template <uint32_t kLights>
void trianglePass(uint32_t begin, uint32_t end, const GenerationLayout& g, const glm::vec3* pos,
                  const std::vector<LightView>& lights, bool storeCodes, CpuGeneration& out, unsigned worker, uint32_t* placeholders,
                  SideCounts& counts) {
    const uint32_t nl = kLights ? kLights : uint32_t(lights.size());
    bool uniform = true;
    for (const LightView& lv : lights) uniform = uniform && lv.uniform;
    uint32_t flagsOf[gpu::SVGEN_MAX_LIGHTS];
    int32_t capBaseOf[gpu::SVGEN_MAX_LIGHTS];
    glm::vec4 lightOf[gpu::SVGEN_MAX_LIGHTS];
    uint32_t* capsOf[gpu::SVGEN_MAX_LIGHTS];
    for (uint32_t l = 0; l < nl; ++l) {
        flagsOf[l] = lights[l].parts[0].flags;
        capBaseOf[l] = lights[l].parts[0].capBase;
        lightOf[l] = lights[l].position;
        capsOf[l] = out.lights[l].caps.data();
    }
    uint32_t lastPart = uniform ? 0u : ~0u;
    for (uint32_t t = begin; t < end; ++t) {
        const uint32_t* v = &g.triangles[3 * size_t(t)];
        const uint32_t ia = v[0], ib = v[1], ic = v[2];
        const glm::vec3 p[3] = {pos[ia], pos[ib], pos[ic]};
        if (!uniform && g.triPart[t] != lastPart) {
            lastPart = g.triPart[t];
            for (uint32_t l = 0; l < nl; ++l) {
                const gpu::PartLight pl = lights[l].parts[lights[l].uniform ? 0 : lastPart];
                flagsOf[l] = pl.flags;
                capBaseOf[l] = pl.capBase;
            }
        }
        const glm::vec3 n = facingNormal(p[0], p[1], p[2]);
        uint32_t code = 0;
        for (uint32_t l = 0; l < nl; ++l) {
            const uint32_t flags = flagsOf[l];
            const uint32_t f = facingFrom(n, p[0], lightOf[l]);
            code |= weightFor(f, flags) << (2 * l);
            const uint32_t stride = capStride(flags);
            if (!stride) continue;
            uint32_t* at = capsOf[l] + (int64_t(capBaseOf[l]) + int64_t(t) * stride);
            const bool front = f == gpu::SVGEN_FACING_FRONT;
            if (f == gpu::SVGEN_FACING_NONE) {
                put3(at, ia, ia, ia);
                if (stride == 6) put3(at + 3, ia, ia, ia);
                placeholders[l] += stride / 3;
            } else if (flags & gpu::SVGEN_LIGHT_CLOSED_FORM) {
                if (front) put3(at, ia, ib, ic);
                else put3(at, ia | kFar, ib | kFar, ic | kFar);
            } else if (front) {
                put3(at, ia, ib, ic);
                put3(at + 3, ia | kFar, ic | kFar, ib | kFar);
            } else {
                put3(at, ia, ic, ib);
                put3(at + 3, ia | kFar, ib | kFar, ic | kFar);
            }
        }
        if (storeCodes) out.codes[t] = code;
        const glm::uvec4 adj = g.triAdjacency[t];
        for (uint32_t k = 0; k < 3; ++k) {
            const uint32_t bits = (adj.w >> (gpu::SVGEN_ADJ_EDGE_BITS * k)) & 0xffu;
            if (!(bits & gpu::SVGEN_ADJ_OWNED)) continue;
            const uint32_t k2 = k == 2 ? 0 : k + 1;
            uint32_t code1 = 0;
            if (bits & gpu::SVGEN_ADJ_PAIR) {
                const bool same = bits & gpu::SVGEN_ADJ_SAME;
                const uint32_t k1 = (bits >> gpu::SVGEN_ADJ_K1_SHIFT) & 3u;
                // The neighbour holds first at its vertex k1, second at k1 + 1 and r at k1 + 2.
                const glm::vec3& first = same ? p[k] : p[k2];
                const glm::vec3& second = same ? p[k2] : p[k];
                const glm::vec3& r = pos[adj[k]];
                const glm::vec3& x0 = k1 == 0 ? first : (k1 == 1 ? r : second);
                const glm::vec3& x1 = k1 == 0 ? second : (k1 == 1 ? first : r);
                const glm::vec3& x2 = k1 == 0 ? r : (k1 == 1 ? second : first);
                const glm::vec3 n1 = facingNormal(x0, x1, x2);
                for (uint32_t l = 0; l < nl; ++l) code1 |= weightFor(facingFrom(n1, x0, lightOf[l]), flagsOf[l]) << (2 * l);
                if (!same) code1 = negated(code1);
            }
            if ((code | code1) == 0) continue;  // no light sees either triangle cast
            for (uint32_t l = 0; l < nl; ++l) {
                const int32_t m = weightOf(code, l) + weightOf(code1, l);
                if (m != 0) emitEdge(l, m, v[k], v[k2], flagsOf[l], out, worker, counts);
            }
        }
    }
}

using TrianglePass = void (*)(uint32_t, uint32_t, const GenerationLayout&, const glm::vec3*, const std::vector<LightView>&, bool,
                              CpuGeneration&, unsigned, uint32_t*, SideCounts&);

template <uint32_t... N>
TrianglePass trianglePassFor(uint32_t lights, std::integer_sequence<uint32_t, N...>) {
    constexpr TrianglePass passes[] = {&trianglePass<N>...};
    return lights < sizeof...(N) ? passes[lights] : &trianglePass<0>;
}

// Fan edges [begin, end), from the code words the triangle pass stored.
void fanPass(uint32_t begin, uint32_t end, const GenerationLayout& g, const std::vector<LightView>& lights, CpuGeneration& out,
             unsigned worker, SideCounts& counts) {
    const uint32_t nl = uint32_t(lights.size());
    const uint32_t* codes = out.codes.data();
    for (uint32_t e = begin; e < end; ++e) {
        const gpu::GpuEdge& f = g.fanEdges[e];
        for (uint32_t l = 0; l < nl; ++l) {
            int32_t m = 0;
            for (uint32_t k = 0; k < f.triCount; ++k) {
                const uint32_t ref = g.fanRefs[f.triOffset + k];
                const int32_t w = weightOf(codes[ref >> 1], l);
                m += (ref & gpu::SVGEN_EDGE_REVERSED) ? -w : w;
            }
            if (m == 0) continue;
            const uint32_t flags = lights[l].parts[lights[l].uniform ? 0 : g.triPart[g.fanRefs[f.triOffset] >> 1]].flags;
            emitEdge(l, m, f.v0, f.v1, flags, out, worker, counts);
        }
    }
}

template <typename Work>
void parallel(unsigned threads, Work&& work) {
    if (threads <= 1) return work(0u);
    std::vector<std::thread> pool;
    for (unsigned w = 1; w < threads; ++w) pool.emplace_back(work, w);
    work(0u);
    for (std::thread& t : pool) t.join();
}

uint32_t rangeStart(uint32_t n, unsigned worker, unsigned workers) { return uint32_t(uint64_t(n) * worker / workers); }

}  // namespace

size_t CpuLightOutput::indexCount() const {
    size_t n = caps.size();
    for (const auto& s : zfailSides) n += s.size();
    for (const auto& s : zpassSides) n += s.size();
    return n;
}

std::vector<uint32_t> CpuLightOutput::zfailStream() const {
    std::vector<uint32_t> out(caps);
    for (const auto& s : zfailSides) out.insert(out.end(), s.begin(), s.end());
    return out;
}

std::vector<uint32_t> CpuLightOutput::zpassStream() const {
    std::vector<uint32_t> out;
    for (const auto& s : zpassSides) out.insert(out.end(), s.begin(), s.end());
    return out;
}

void generateOnCpu(CpuGeneration& out, const GenerationLayout& g, const std::vector<glm::vec3>& positions,
                   const std::vector<LightPlan>& plans, unsigned threads) {
    if (plans.size() > gpu::SVGEN_MAX_LIGHTS) throw InvalidInput("at most SVGEN_MAX_LIGHTS lights per pass");
    threads = std::max(1u, threads);
    const uint32_t n = g.triangleCount();
    static const gpu::PartLight kNone{0, 0};
    std::vector<LightView> lights;
    for (const LightPlan& p : plans) lights.push_back({p.position, p.parts.empty() ? &kNone : p.parts.data(), p.uniform || p.parts.empty()});
    if (!g.fanEdges.empty() && out.codes.size() != n) out.codes.resize(n);
    out.lights.resize(plans.size());
    for (size_t l = 0; l < plans.size(); ++l) {
        CpuLightOutput& o = out.lights[l];
        if (o.caps.size() != plans[l].capSlots) o.caps.resize(plans[l].capSlots);
        o.zfailSides.resize(threads);
        o.zpassSides.resize(threads);
        for (unsigned w = 0; w < threads; ++w) o.zfailSides[w].clear(), o.zpassSides[w].clear();
    }
    std::vector<uint32_t> placeholders(size_t(threads) * gpu::SVGEN_MAX_LIGHTS, 0u);
    std::vector<SideCounts> counts(threads);
    const uint32_t fans = uint32_t(g.fanEdges.size());
    const TrianglePass pass =
        trianglePassFor(uint32_t(plans.size()), std::make_integer_sequence<uint32_t, gpu::SVGEN_MAX_LIGHTS + 1>{});
    parallel(threads, [&](unsigned w) {
        pass(rangeStart(n, w, threads), rangeStart(n, w + 1, threads), g, positions.data(), lights, fans != 0, out, w,
                     &placeholders[size_t(w) * gpu::SVGEN_MAX_LIGHTS], counts[w]);
    });
    if (fans)
        parallel(threads, [&](unsigned w) {
            fanPass(rangeStart(fans, w, threads), rangeStart(fans, w + 1, threads), g, lights, out, w, counts[w]);
        });
    for (size_t l = 0; l < plans.size(); ++l) {
        CpuLightOutput& o = out.lights[l];
        o.silhouetteEdges = o.sideTriangles = o.capPlaceholders = 0;
        for (unsigned w = 0; w < threads; ++w) {
            o.silhouetteEdges += counts[w].silhouettes[l];
            o.sideTriangles += counts[w].sides[l];
            o.capPlaceholders += placeholders[size_t(w) * gpu::SVGEN_MAX_LIGHTS + l];
        }
    }
}

}  // namespace svgen
