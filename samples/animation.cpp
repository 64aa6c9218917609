#include "animation.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "../compute/error.h"

namespace svgen {
namespace {

using Channel = AnimationChannel;

// The keyframe interval holding t: k with times[k] <= t < times[k + 1], and s in [0, 1). Safe for
// any t, NaN included: k is clamped to the intervals that exist (times has at least 2 entries).
void locate(const std::vector<float>& times, double t, size_t& k, double& s) {
    const auto upper = std::upper_bound(times.begin(), times.end(), t, [](double v, float e) { return v < double(e); });
    const size_t above = size_t(upper - times.begin());
    k = std::clamp<size_t>(above, 1, times.size() - 1) - 1;
    const double span = double(times[k + 1]) - double(times[k]);
    s = span > 0.0 ? std::clamp((t - double(times[k])) / span, 0.0, 1.0) : 0.0;
}

// Keyframe k's value (CUBICSPLINE: the middle of its in-tangent, value, out-tangent triple).
const float* valueAt(const Channel& c, size_t k, int part = 1) {
    return c.interpolation == Channel::Interpolation::CubicSpline ? &c.values[(3 * k + size_t(part)) * c.width] : &c.values[k * c.width];
}

glm::dquat quatOf(const float* v) { return glm::dquat(double(v[3]), double(v[0]), double(v[1]), double(v[2])); }

std::vector<float> slerped(const float* a, const float* b, double s) {
    const glm::dquat q = glm::slerp(glm::normalize(quatOf(a)), glm::normalize(quatOf(b)), s);
    return {float(q.x), float(q.y), float(q.z), float(q.w)};
}

glm::dmat4 localMatrix(const AnimatedNode& n, const glm::dvec3& t, const glm::dquat& r, const glm::dvec3& s) {
    if (n.hasMatrix) return n.matrix;
    return glm::translate(glm::dmat4(1.0), t) * glm::mat4_cast(r) * glm::scale(glm::dmat4(1.0), s);
}

struct NodeState {
    glm::dvec3 t, s;
    glm::dquat r;
};

std::vector<NodeState> restStates(const SceneAnimation& a) {
    std::vector<NodeState> states(a.nodes.size());
    for (size_t i = 0; i < a.nodes.size(); ++i) states[i] = {a.nodes[i].translation, a.nodes[i].scale, a.nodes[i].rotation};
    return states;
}

const AnimationClip* clipAt(const SceneAnimation& a, int clip) {
    if (clip < 0) return nullptr;
    if (size_t(clip) >= a.clips.size()) throw InvalidInput("animation " + std::to_string(clip) + " does not exist");
    return &a.clips[size_t(clip)];
}

void requireFiniteTime(double time) {
    if (!std::isfinite(time)) throw InvalidInput("animation time " + std::to_string(time) + " is not finite");
}

}  // namespace

std::vector<float> sampleChannel(const Channel& c, double time) {
    requireFiniteTime(time);
    const size_t n = c.times.size();
    if (n == 0) throw InvalidInput("animation channel has no keyframes");
    if (n == 1 || time <= double(c.times.front())) return std::vector<float>(valueAt(c, 0), valueAt(c, 0) + c.width);
    if (time >= double(c.times.back())) return std::vector<float>(valueAt(c, n - 1), valueAt(c, n - 1) + c.width);
    size_t k = 0;
    double s = 0.0;
    locate(c.times, time, k, s);
    const float* a = valueAt(c, k);
    const float* b = valueAt(c, k + 1);
    std::vector<float> out(c.width);
    switch (c.interpolation) {
        case Channel::Interpolation::Step: return std::vector<float>(a, a + c.width);
        case Channel::Interpolation::Linear:
            if (c.path == Channel::Path::Rotation) return slerped(a, b, s);
            for (uint32_t i = 0; i < c.width; ++i) out[i] = float((1.0 - s) * double(a[i]) + s * double(b[i]));
            return out;
        case Channel::Interpolation::CubicSpline: {
            const double td = double(c.times[k + 1]) - double(c.times[k]);
            const float* outTangent = valueAt(c, k, 2);
            const float* inTangent = valueAt(c, k + 1, 0);
            const double s2 = s * s, s3 = s2 * s;
            for (uint32_t i = 0; i < c.width; ++i)
                out[i] = float((2 * s3 - 3 * s2 + 1) * a[i] + td * (s3 - 2 * s2 + s) * outTangent[i] + (-2 * s3 + 3 * s2) * b[i] +
                               td * (s3 - s2) * inTangent[i]);
            if (c.path == Channel::Path::Rotation) {
                const glm::dquat q = glm::normalize(quatOf(out.data()));
                out = {float(q.x), float(q.y), float(q.z), float(q.w)};
            }
            return out;
        }
    }
    return out;
}

int findClip(const SceneAnimation& a, const std::string& text) {
    for (size_t i = 0; i < a.clips.size(); ++i)
        if (a.clips[i].name == text || std::to_string(i) == text) return int(i);
    std::string known;
    for (size_t i = 0; i < a.clips.size(); ++i)
        known += (i ? ", " : "") + std::to_string(i) + (a.clips[i].name.empty() ? "" : " '" + a.clips[i].name + "'");
    throw InvalidInput("no animation '" + text + "' (" + (a.clips.empty() ? std::string("the scene has none") : "known: " + known) + ")");
}

std::vector<glm::dmat4> nodeWorlds(const SceneAnimation& a, int clipIndex, double time) {
    requireFiniteTime(time);
    std::vector<NodeState> states = restStates(a);
    if (const AnimationClip* clip = clipAt(a, clipIndex))
        for (const Channel& c : clip->channels) {
            if (c.path == Channel::Path::Weights) continue;
            const std::vector<float> v = sampleChannel(c, time);
            NodeState& st = states[size_t(c.node)];
            if (c.path == Channel::Path::Translation) st.t = glm::dvec3(v[0], v[1], v[2]);
            else if (c.path == Channel::Path::Scale) st.s = glm::dvec3(v[0], v[1], v[2]);
            else st.r = glm::normalize(quatOf(v.data()));
        }
    // Parents before children: the loader checked the hierarchy is a forest, so walking each chain
    // up to a computed ancestor terminates.
    std::vector<glm::dmat4> world(a.nodes.size());
    std::vector<char> done(a.nodes.size(), 0);
    std::vector<size_t> chain;
    for (size_t i = 0; i < a.nodes.size(); ++i) {
        chain.clear();
        for (int n = int(i); n >= 0 && !done[size_t(n)]; n = a.nodes[size_t(n)].parent) chain.push_back(size_t(n));
        for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
            const AnimatedNode& node = a.nodes[*it];
            const NodeState& st = states[*it];
            const glm::dmat4 local = localMatrix(node, st.t, st.r, st.s);
            world[*it] = node.parent >= 0 ? world[size_t(node.parent)] * local : local;
            done[*it] = 1;
        }
    }
    return world;
}

Pose evaluatePose(const SceneAnimation& a, int clipIndex, double time) {
    requireFiniteTime(time);
    const std::vector<glm::dmat4> world = nodeWorlds(a, clipIndex, time);
    Pose pose;
    pose.palette.reserve(a.palette.size());
    for (const PaletteSlot& slot : a.palette) {
        switch (slot.kind) {
            case PaletteSlot::Kind::Identity: pose.palette.emplace_back(1.0f); break;
            case PaletteSlot::Kind::NodeWorld: pose.palette.emplace_back(world[size_t(slot.node)]); break;
            case PaletteSlot::Kind::Joint: pose.palette.emplace_back(world[size_t(slot.node)] * slot.inverseBind); break;
        }
    }
    pose.morphWeights.assign(a.deform.morphWeights, 0.0f);
    for (const MorphInstance& m : a.morphs)
        std::copy(m.defaults.begin(), m.defaults.end(), pose.morphWeights.begin() + m.weightBase);
    if (const AnimationClip* clip = clipAt(a, clipIndex))
        for (const Channel& c : clip->channels) {
            if (c.path != Channel::Path::Weights) continue;
            const std::vector<float> v = sampleChannel(c, time);
            for (const MorphInstance& m : a.morphs)
                if (m.node == c.node)
                    std::copy(v.begin(), v.begin() + std::min(v.size(), m.defaults.size()), pose.morphWeights.begin() + m.weightBase);
        }
    return pose;
}

}  // namespace svgen
