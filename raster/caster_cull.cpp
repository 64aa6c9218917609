// See caster_cull.h for the test and why it is exact.
#include "caster_cull.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <numeric>

namespace svgen {
namespace {

using glm::dvec2;
using glm::dvec3;

uint32_t findRoot(std::vector<uint32_t>& parent, uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
}

// The light's frame: depth along the axis and grid coordinates (caster_cull.h, gpu::CullFrame).
struct LightFrame {
    bool point = false;
    dvec3 origin{0.0}, axis{0.0}, u{0.0}, v{0.0};

    // Grid coordinates of x, its depth in z; false where the frame cannot place it (a point
    // light's ray more than about 89 degrees off the axis).
    bool project(const dvec3& x, dvec2& st, double& z) const {
        const dvec3 d = x - origin;
        z = glm::dot(d, axis);
        st = dvec2(glm::dot(d, u), glm::dot(d, v));
        if (!point) return true;
        if (!(z > 0.02 * glm::length(d))) return false;
        st /= z;
        return true;
    }
};

dvec3 corner(const Bounds& b, int c) {
    return dvec3((c & 1) ? b.max.x : b.min.x, (c & 2) ? b.max.y : b.min.y, (c & 4) ? b.max.z : b.min.z);
}

double cross2(dvec2 o, dvec2 a, dvec2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

// Counter-clockwise convex hull (Andrew's monotone chain), collinear points dropped.
std::vector<dvec2> convexHull(std::vector<dvec2> pts) {
    std::sort(pts.begin(), pts.end(), [](dvec2 a, dvec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
    pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
    if (pts.size() < 3) return {};
    std::vector<dvec2> h(2 * pts.size());
    size_t k = 0;
    for (size_t i = 0; i < pts.size(); ++i) {
        while (k >= 2 && cross2(h[k - 2], h[k - 1], pts[i]) <= 0.0) --k;
        h[k++] = pts[i];
    }
    for (size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
        while (k >= t && cross2(h[k - 2], h[k - 1], pts[i - 1]) <= 0.0) --k;
        h[k++] = pts[i - 1];
    }
    h.resize(k - 1);
    return h.size() >= 3 ? h : std::vector<dvec2>{};
}

gpu::vec4 toVec4(const dvec3& x, double w) { return {float(x.x), float(x.y), float(x.z), float(w)}; }

}  // namespace

CasterClusters buildCasterClusters(const TriangleMesh& welded, const EdgeBuffer& edges) {
    CasterClusters c;
    const size_t parts = edges.partBounds.size();
    std::vector<uint32_t> parent(parts);
    std::iota(parent.begin(), parent.end(), 0u);
    constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();
    std::vector<uint32_t> owner(welded.positions.size(), kNone);
    c.partTriangles.assign(parts, 0);
    for (uint32_t t = 0; t < welded.triangleCount() && t < edges.triPart.size(); ++t) {
        const uint32_t p = edges.triPart[t];
        ++c.partTriangles[p];
        for (int k = 0; k < 3; ++k) {
            uint32_t& o = owner[welded.indices[3 * size_t(t) + k]];
            if (o == kNone) o = p;
            else parent[findRoot(parent, o)] = findRoot(parent, p);
        }
    }
    std::vector<uint32_t> id(parts, kNone);
    c.partCluster.resize(parts);
    for (uint32_t p = 0; p < parts; ++p) {
        uint32_t& r = id[findRoot(parent, p)];
        if (r == kNone) r = c.clusterCount++;
        c.partCluster[p] = r;
    }
    c.vertexCluster.resize(welded.positions.size());
    for (size_t v = 0; v < owner.size(); ++v) c.vertexCluster[v] = owner[v] == kNone ? 0u : c.partCluster[owner[v]];
    c.clusterCount = std::max(c.clusterCount, 1u);
    return c;
}

CasterCullPlan planCasterCull(const std::vector<Bounds>& partBounds, const std::vector<uint32_t>& partModes,
                              const CasterClusters& clusters, const Bounds& receivers, glm::vec4 light, glm::vec3 eyeIn,
                              const std::vector<uint8_t>* drawFirst, CasterCullOptions options) {
    CasterCullPlan plan;
    plan.clusterFlags.assign(clusters.clusterCount, 0u);
    const size_t parts = std::min({partBounds.size(), partModes.size(), clusters.partCluster.size()});
    if (receivers.empty() || parts == 0 || parts > kMaxCullParts) return plan;
    const dvec3 eye(eyeIn), lo(receivers.min), hi(receivers.max), centre = 0.5 * (lo + hi);
    const double diag = glm::length(hi - lo);
    if (!(diag > 0.0) || !std::isfinite(diag)) return plan;

    LightFrame f;
    f.point = light.w != 0.0f;
    if (f.point) {
        f.origin = dvec3(light) / double(light.w);
        f.axis = centre - f.origin;
    } else {
        f.axis = -dvec3(light);  // light.xyz points toward the light
    }
    const double axisLength = glm::length(f.axis);
    if (!(axisLength > 1e-9 * diag) || !std::isfinite(axisLength)) return plan;
    f.axis /= axisLength;
    if (!f.point) f.origin = centre - (0.51 * diag + 1e-6 * glm::length(centre)) * f.axis;
    f.u = glm::normalize(glm::cross(f.axis, std::abs(f.axis.y) < 0.9 ? dvec3(0, 1, 0) : dvec3(1, 0, 0)));
    f.v = glm::cross(f.axis, f.u);

    // The grid spans the receivers' box as the frame sees it.
    dvec2 glo(std::numeric_limits<double>::infinity()), ghi(-std::numeric_limits<double>::infinity());
    for (int c = 0; c < 8; ++c) {
        dvec2 st;
        double z;
        if (!f.project(corner(receivers, c), st, z)) return plan;  // the light sees the receivers too widely
        glo = glm::min(glo, st), ghi = glm::max(ghi, st);
    }
    const double extent = std::max(ghi.x - glo.x, ghi.y - glo.y);
    if (!(extent > 0.0) || !std::isfinite(extent)) return plan;
    const uint32_t cells = std::clamp<uint32_t>(options.cells, 16u, gpu::SVGEN_CULL_GRID_MAX);
    const double scale = double(cells) / (extent * 1.0001);
    const double absMargin = 1e-4 * (diag + glm::length(centre - f.origin));

    gpu::CullFrame& fr = plan.frame;
    fr.origin = toVec4(f.origin - eye, f.point ? 1.0 : 0.0);
    fr.axis = toVec4(f.axis, 0.0);
    fr.u = toVec4(f.u, 0.0);
    fr.v = toVec4(f.v, 0.0);
    fr.grid = {float(glo.x), float(glo.y), float(scale), 1e-4f};
    fr.cells = cells;

    // The first phase: the biggest casters by box volume (at least an eighth of the largest);
    // parts the frame cannot place go there too.
    std::vector<double> volume(parts, 0.0);
    double largest = 0.0;
    for (size_t p = 0; p < parts; ++p) {
        if (partModes[p] & gpu::SVGEN_PART_SKIP) continue;
        const dvec3 e = dvec3(partBounds[p].max) - dvec3(partBounds[p].min);
        volume[p] = partBounds[p].empty() ? 0.0 : e.x * e.y * e.z;
        largest = std::max(largest, volume[p]);
    }
    std::vector<uint8_t> first(parts, 0);
    std::vector<gpu::CullPart> records;
    std::vector<uint32_t> recordPart;
    for (size_t p = 0; p < parts; ++p) {
        if (partModes[p] & gpu::SVGEN_PART_SKIP) continue;
        if (largest > 0.0 && volume[p] >= largest / 8.0) {
            first[p] = 1;
            continue;
        }
        Bounds box = partBounds[p];
        if (box.empty()) continue;  // no triangles
        const glm::vec3 pad(float(1e-6 * diag));
        box.min -= pad, box.max += pad;
        std::vector<dvec2> g;
        double zmin = std::numeric_limits<double>::infinity();
        bool placed = true;
        for (int c = 0; c < 8 && placed; ++c) {
            dvec2 st;
            double z;
            placed = f.project(corner(box, c), st, z);
            g.push_back((st - glo) * scale);
            zmin = std::min(zmin, z);
        }
        dvec2 gmin = g[0], gmax = g[0];
        for (const dvec2& x : g) gmin = glm::min(gmin, x), gmax = glm::max(gmax, x);
        const auto cell = [&](double x) { return uint32_t(std::clamp(std::floor(x), 0.0, double(cells - 1))); };
        gpu::CullPart r{};
        if (placed) r.cells = {cell(gmin.x - 1.0), cell(gmin.y - 1.0), cell(gmax.x + 1.0), cell(gmax.y + 1.0)};
        if (!placed || uint64_t(r.cells.z - r.cells.x + 1) * (r.cells.w - r.cells.y + 1) > (1u << 20)) {
            first[p] = 1;
            continue;
        }
        const std::vector<dvec2> hull = convexHull(g);
        assert(hull.size() <= gpu::SVGEN_CULL_HULL_LINES);  // the hull of 8 corners
        for (size_t i = 0; i < hull.size(); ++i) {
            const dvec2 a = hull[i], b = hull[(i + 1) % hull.size()];
            const dvec2 n = glm::normalize(dvec2(-(b - a).y, (b - a).x));  // inward: the hull runs counter-clockwise
            r.lines[i] = {float(n.x), float(n.y), float(glm::dot(n, a) - 1.0), 0.0f};
            r.lineCount = uint32_t(i + 1);
        }
        r.boxMin = toVec4(dvec3(box.min) - eye, zmin);
        r.boxMax = toVec4(dvec3(box.max) - eye, absMargin);
        r.cluster = clusters.partCluster[p];
        records.push_back(r);
        recordPart.push_back(uint32_t(p));
    }
    for (size_t p = 0; p < parts; ++p)
        if (first[p] || (drawFirst && clusters.partCluster[p] < drawFirst->size() && (*drawFirst)[clusters.partCluster[p]]))
            plan.clusterFlags[clusters.partCluster[p]] = gpu::SVGEN_CLUSTER_FIRST;
    std::vector<uint8_t> tested(clusters.clusterCount, 0);
    uint64_t testedTriangles = 0, allTriangles = 0;
    for (size_t p = 0; p < parts; ++p) allTriangles += clusters.partTriangles[p];
    for (size_t i = 0; i < records.size(); ++i) {
        if (plan.clusterFlags[records[i].cluster] & gpu::SVGEN_CLUSTER_FIRST) continue;  // drawn first anyway
        plan.parts.push_back(records[i]);
        testedTriangles += clusters.partTriangles[recordPart[i]];
        if (!tested[records[i].cluster]) tested[records[i].cluster] = 1, ++plan.testedClusters;
    }
    plan.active = !plan.parts.empty() && double(testedTriangles) >= double(options.minTestedShare) * double(allTriangles);
    if (!plan.active) plan.parts.clear(), plan.testedClusters = 0;
    fr.partCount = uint32_t(plan.parts.size());
    return plan;
}

std::vector<uint8_t> recentlyNeeded(const CasterCullHistory& h, size_t light, uint32_t clusterCount) {
    if (light >= h.neededAt.size() || h.neededAt[light].size() != clusterCount) return {};
    std::vector<uint8_t> out(clusterCount, 0);
    for (uint32_t c = 0; c < clusterCount; ++c) {
        const uint64_t at = h.neededAt[light][c];
        out[c] = at != 0 && h.frame < at - 1 + CasterCullHistory::kRecentFrames;
    }
    return out;
}

}  // namespace svgen
