#include "deform.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <string>
#include <tuple>

#include "../compute/error.h"

namespace svgen {
namespace {

bool finite(const glm::vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

std::string vertexName(size_t v) { return "deforming vertex " + std::to_string(v); }

}  // namespace

gpu::DeformVertex deformVertex(const glm::vec3& bind, const std::vector<DeformInfluence>& influences, uint32_t morphFirst,
                               uint32_t morphCount, uint32_t weightBase) {
    if (influences.size() > kMaxInfluences)
        throw InvalidInput(std::to_string(influences.size()) + " influences on one vertex, at most " + std::to_string(kMaxInfluences));
    gpu::DeformVertex v{};
    v.bind = {bind.x, bind.y, bind.z, 1.0f};
    uint32_t pairs[4] = {};
    float weights[8] = {};
    for (size_t i = 0; i < influences.size(); ++i) {
        if (influences[i].joint >= kMaxPalette) throw InvalidInput("joint " + std::to_string(influences[i].joint) + " past the 16-bit palette");
        pairs[i / 2] |= influences[i].joint << (16 * (i % 2));
        weights[i] = influences[i].weight;
    }
    v.jointPairs0 = pairs[0], v.jointPairs1 = pairs[1], v.jointPairs2 = pairs[2], v.jointPairs3 = pairs[3];
    std::memcpy(&v.weights0, weights, 16);
    std::memcpy(&v.weights1, weights + 4, 16);
    v.morphFirst = morphFirst;
    v.morphCount = morphCount;
    v.weightBase = weightBase;
    return v;
}

uint32_t jointOf(const gpu::DeformVertex& v, uint32_t i) {
    const uint32_t pair = i < 2 ? v.jointPairs0 : i < 4 ? v.jointPairs1 : i < 6 ? v.jointPairs2 : v.jointPairs3;
    return (i & 1) == 0 ? (pair & 0xFFFFu) : (pair >> 16);
}

float weightOf(const gpu::DeformVertex& v, uint32_t i) {
    const gpu::vec4& w = i < 4 ? v.weights0 : v.weights1;
    const float c[4] = {w.x, w.y, w.z, w.w};
    return c[i % 4];
}

void checkDeformMesh(const DeformMesh& m) {
    if (m.paletteSize == 0 || m.paletteSize > kMaxPalette)
        throw InvalidInput("deforming mesh: palette of " + std::to_string(m.paletteSize) + " matrices (1 .. 65536)");
    for (size_t v = 0; v < m.vertices.size(); ++v) {
        const gpu::DeformVertex& d = m.vertices[v];
        if (!finite(glm::vec3(d.bind.x, d.bind.y, d.bind.z))) throw InvalidInput(vertexName(v) + ": bind position is not finite");
        float sum = 0.0f;
        for (uint32_t i = 0; i < kMaxInfluences; ++i) {
            const float w = weightOf(d, i);
            if (!std::isfinite(w) || w < 0.0f) throw InvalidInput(vertexName(v) + ": weight " + std::to_string(i) + " is negative or not finite");
            if (w != 0.0f && jointOf(d, i) >= m.paletteSize)
                throw InvalidInput(vertexName(v) + ": joint " + std::to_string(jointOf(d, i)) + " is past the palette of " +
                                   std::to_string(m.paletteSize));
            sum += w;
        }
        if (std::fabs(sum - 1.0f) > 1e-3f) throw InvalidInput(vertexName(v) + ": weights sum to " + std::to_string(sum) + ", not 1");
        if (uint64_t(d.morphFirst) + d.morphCount > m.deltas.size() || uint64_t(d.weightBase) + d.morphCount > m.morphWeights)
            throw InvalidInput(vertexName(v) + ": morph deltas or weights out of range");
    }
    for (size_t i = 0; i < m.deltas.size(); ++i)
        if (!finite(m.deltas[i])) throw InvalidInput("deforming mesh: morph delta " + std::to_string(i) + " is not finite");
}

void checkPose(const DeformMesh& m, const Pose& pose) {
    if (pose.palette.size() != m.paletteSize || pose.morphWeights.size() != m.morphWeights)
        throw InvalidInput("pose has " + std::to_string(pose.palette.size()) + " matrices and " + std::to_string(pose.morphWeights.size()) +
                           " morph weights; the mesh needs " + std::to_string(m.paletteSize) + " and " + std::to_string(m.morphWeights));
    for (size_t j = 0; j < pose.palette.size(); ++j)
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                if (!std::isfinite(pose.palette[j][c][r])) throw InvalidInput("pose matrix " + std::to_string(j) + " is not finite");
    for (float w : pose.morphWeights)
        if (!std::isfinite(w)) throw InvalidInput("pose has a non-finite morph weight");
}

glm::vec3 deformOnCpu(const DeformMesh& m, const Pose& pose, uint32_t vertex) {
    const gpu::DeformVertex& d = m.vertices[vertex];
    glm::vec3 q(d.bind.x, d.bind.y, d.bind.z);
    for (uint32_t k = 0; k < d.morphCount; ++k) q += pose.morphWeights[d.weightBase + k] * m.deltas[d.morphFirst + k];
    glm::vec3 p(0.0f);
    for (uint32_t i = 0; i < kMaxInfluences; ++i) {
        const float w = weightOf(d, i);
        if (w != 0.0f) p += w * glm::vec3(pose.palette[jointOf(d, i)] * glm::vec4(q, 1.0f));
    }
    return p;
}

std::vector<glm::vec3> deformOnCpu(const DeformMesh& m, const Pose& pose) {
    checkPose(m, pose);
    std::vector<glm::vec3> out(m.vertices.size());
    for (uint32_t v = 0; v < out.size(); ++v) out[v] = deformOnCpu(m, pose, v);
    return out;
}

std::vector<uint32_t> deformWeldClasses(const DeformMesh& m) {
    std::map<std::vector<uint32_t>, uint32_t> classes;
    std::vector<uint32_t> out(m.vertices.size());
    std::vector<uint32_t> key;
    for (size_t v = 0; v < m.vertices.size(); ++v) {
        const gpu::DeformVertex& d = m.vertices[v];
        key.clear();
        for (uint32_t i = 0; i < kMaxInfluences; ++i) {
            const float w = weightOf(d, i);
            if (w == 0.0f) continue;
            uint32_t bits;
            std::memcpy(&bits, &w, 4);
            key.insert(key.end(), {jointOf(d, i), bits});
        }
        key.insert(key.end(), {d.weightBase, d.morphCount});
        for (uint32_t k = 0; k < d.morphCount; ++k) {
            uint32_t bits[3];
            std::memcpy(bits, &m.deltas[d.morphFirst + k], 12);
            key.insert(key.end(), bits, bits + 3);
        }
        out[v] = classes.emplace(key, uint32_t(classes.size())).first->second;
    }
    return out;
}

PoseBounds poseBoundsTable(const DeformMesh& m, const std::vector<uint32_t>& triangles, const std::vector<uint32_t>& triPart,
                           uint32_t parts) {
    if (triPart.size() * 3 != triangles.size()) throw InvalidInput("poseBoundsTable: one part per triangle is needed");
    PoseBounds table;
    table.parts = parts;
    std::map<std::tuple<uint32_t, uint32_t, uint32_t>, size_t> index;
    for (size_t c = 0; c < triangles.size(); ++c) {
        const uint32_t part = triPart[c / 3];
        if (part >= parts || triangles[c] >= m.vertices.size()) throw InvalidInput("poseBoundsTable: part or vertex out of range");
        const gpu::DeformVertex& d = m.vertices[triangles[c]];
        const glm::vec3 bind(d.bind.x, d.bind.y, d.bind.z);
        for (uint32_t i = 0; i < kMaxInfluences; ++i) {
            if (weightOf(d, i) == 0.0f) continue;
            const auto key = std::make_tuple(part, jointOf(d, i), d.morphCount ? d.weightBase : UINT32_MAX);
            auto [it, fresh] = index.emplace(key, table.groups.size());
            if (fresh) {
                PoseBounds::Group g;
                g.part = part;
                g.joint = jointOf(d, i);
                g.weightBase = d.weightBase;
                g.bind = Bounds::none();
                g.deltas.assign(d.morphCount, Bounds::none());
                table.groups.push_back(g);
            }
            PoseBounds::Group& g = table.groups[it->second];
            g.bind.grow(bind);
            for (uint32_t k = 0; k < d.morphCount && k < g.deltas.size(); ++k) g.deltas[k].grow(m.deltas[d.morphFirst + k]);
        }
    }
    return table;
}

std::vector<Bounds> poseBounds(const PoseBounds& table, const Pose& pose) {
    std::vector<Bounds> out(table.parts, Bounds::none());
    for (const PoseBounds::Group& g : table.groups) {
        if (g.joint >= pose.palette.size() || (!g.deltas.empty() && g.weightBase + g.deltas.size() > pose.morphWeights.size()))
            throw InvalidInput("poseBounds: the pose does not fit the table");
        Bounds q = g.bind;
        for (size_t k = 0; k < g.deltas.size(); ++k) {
            const float w = pose.morphWeights[g.weightBase + k];
            const glm::vec3 a = w * g.deltas[k].min, b = w * g.deltas[k].max;
            q.min += glm::min(a, b);
            q.max += glm::max(a, b);
        }
        Bounds moved = transformed(q, glm::dmat4(pose.palette[g.joint]));
        // Slack for rounding: the kernel's sums and these corners round differently.
        const glm::vec3 reach = glm::max(glm::abs(moved.min), glm::abs(moved.max));
        const float pad = 1e-5f * (1.0f + std::max({reach.x, reach.y, reach.z}));
        moved.min -= glm::vec3(pad);
        moved.max += glm::vec3(pad);
        out[g.part].grow(moved);
    }
    return out;
}

Bounds unionOf(const std::vector<Bounds>& boxes) {
    Bounds u = Bounds::none();
    for (const Bounds& b : boxes) u.grow(b);
    return u;
}

}  // namespace svgen
