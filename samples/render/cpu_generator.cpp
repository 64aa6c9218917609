#include "cpu_generator.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <thread>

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

// Triangles [begin, end): codes and caps. Returns placeholder triangles per light.
void trianglePass(uint32_t begin, uint32_t end, const GenerationLayout& g, const glm::vec3* pos,
                  const std::vector<LightView>& lights, CpuGeneration& out, uint32_t* placeholders) {
    const uint32_t nl = uint32_t(lights.size());
    for (uint32_t t = begin; t < end; ++t) {
        const uint32_t* v = &g.triangles[3 * size_t(t)];
        const uint32_t ia = v[0], ib = v[1], ic = v[2];
        const glm::vec3 a = pos[ia], b = pos[ib], c = pos[ic];
        const uint32_t part = g.triPart[t];
        uint32_t code = 0;
        for (uint32_t l = 0; l < nl; ++l) {
            const gpu::PartLight pl = lights[l].parts[lights[l].uniform ? 0 : part];
            const uint32_t f = facingOf(a, b, c, lights[l].position);
            const bool closedForm = pl.flags & gpu::SVGEN_LIGHT_CLOSED_FORM;
            const bool skip = pl.flags & gpu::SVGEN_LIGHT_SKIP;
            uint32_t w = gpu::SVGEN_WEIGHT_ZERO;
            if (!skip && f == gpu::SVGEN_FACING_FRONT) w = gpu::SVGEN_WEIGHT_PLUS;
            if (!skip && f == gpu::SVGEN_FACING_BACK && !closedForm) w = gpu::SVGEN_WEIGHT_MINUS;
            code |= w << (2 * l);
            const uint32_t stride = capStride(pl.flags);
            if (!stride) continue;
            uint32_t* at = out.lights[l].caps.data() + (int64_t(pl.capBase) + int64_t(t) * stride);
            const bool front = f == gpu::SVGEN_FACING_FRONT;
            if (f == gpu::SVGEN_FACING_NONE) {
                put3(at, ia, ia, ia);
                if (stride == 6) put3(at + 3, ia, ia, ia);
                placeholders[l] += stride / 3;
            } else if (closedForm) {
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
        out.codes[t] = code;
    }
}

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

// Pair edges [begin, end) and then fan edges [fanBegin, fanEnd).
void edgePass(uint32_t begin, uint32_t end, uint32_t fanBegin, uint32_t fanEnd, const GenerationLayout& g,
              const std::vector<LightView>& lights, CpuGeneration& out, unsigned worker, SideCounts& counts) {
    const uint32_t nl = uint32_t(lights.size());
    const uint32_t* codes = out.codes.data();
    for (uint32_t e = begin; e < end; ++e) {
        const glm::uvec2 rec = g.pairEdges[e];
        const uint32_t t0 = rec.x >> 2;
        const uint32_t c0 = codes[t0];
        const bool pair = rec.y != gpu::SVGEN_NO_TRIANGLE;
        const uint32_t c1 = pair ? codes[rec.y >> 1] : 0u;
        if ((c0 | c1) == 0) continue;  // no light sees either triangle cast
        const bool same = rec.y & 1u;
        for (uint32_t l = 0; l < nl; ++l) {
            const int32_t w1 = weightOf(c1, l);
            const int32_t m = weightOf(c0, l) + (same ? w1 : -w1);
            if (m == 0) continue;
            const uint32_t k = rec.x & 3u;
            const uint32_t a = g.triangles[3 * size_t(t0) + k], b = g.triangles[3 * size_t(t0) + (k + 1) % 3];
            const uint32_t flags = lights[l].parts[lights[l].uniform ? 0 : g.triPart[t0]].flags;
            emitEdge(l, m, a, b, flags, out, worker, counts);
        }
    }
    for (uint32_t e = fanBegin; e < fanEnd; ++e) {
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
    if (out.codes.size() != n) out.codes.resize(n);
    out.lights.resize(plans.size());
    for (size_t l = 0; l < plans.size(); ++l) {
        CpuLightOutput& o = out.lights[l];
        if (o.caps.size() != plans[l].capSlots) o.caps.resize(plans[l].capSlots);
        o.zfailSides.resize(threads);
        o.zpassSides.resize(threads);
        for (unsigned w = 0; w < threads; ++w) o.zfailSides[w].clear(), o.zpassSides[w].clear();
    }
    std::vector<uint32_t> placeholders(size_t(threads) * gpu::SVGEN_MAX_LIGHTS, 0u);
    parallel(threads, [&](unsigned w) {
        trianglePass(rangeStart(n, w, threads), rangeStart(n, w + 1, threads), g, positions.data(), lights, out,
                     &placeholders[size_t(w) * gpu::SVGEN_MAX_LIGHTS]);
    });
    std::vector<SideCounts> counts(threads);
    const uint32_t pairs = uint32_t(g.pairEdges.size()), fans = uint32_t(g.fanEdges.size());
    parallel(threads, [&](unsigned w) {
        edgePass(rangeStart(pairs, w, threads), rangeStart(pairs, w + 1, threads), rangeStart(fans, w, threads),
                 rangeStart(fans, w + 1, threads), g, lights, out, w, counts[w]);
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
