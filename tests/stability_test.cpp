// The stability suite in CTest (quick sizes, lavapipe, validation on): the robust methods hold on
// cases 1-7 (exact on the analytic variants, within 0.1% interior error on the real meshes, the
// stencil wrap detected beyond 255 layers), auto does not flicker along the light path, and the
// known failures of the other methods are asserted too, with margin below what was measured
// (z-pass 55% on case 1, finite-far z-fail 84% on case 2, vertex-normal 0.96% on the coarse torus,
// a 512 shadow map 0.88% under the grazing sun), so the cases cannot silently stop breaking them.
// Case 11 (a skinned tube folded through itself, deformed on the GPU) is held to the same bar.
#include <gtest/gtest.h>

#include <cctype>

#include "../samples/gpu_scene.h"
#include "../samples/stability_cases.h"
#include "gpu_test_util.h"

namespace svgen::test {
namespace {

constexpr double kRobustPercent = 0.1;

class StabilityTest : public GpuTest {
protected:
    // The case, or null (test skipped) when its mesh file is not installed.
    const bench::StabilityCase* load(const std::string& id) {
        std::vector<std::string> skipped;
        cases_ = bench::stabilityCases(true, {id}, &skipped);
        if (cases_.empty()) return nullptr;
        reference_ = bench::stabilityReference(cases_[0]);
        scene_ = std::make_unique<cli::GpuScene>(renderer, scene());
        return &cases_[0];
    }
    // cutsOn: the exact fill cuts that are switches forced on (tile culling).
    bench::CaseScore score(const std::string& method, bool cutsOn = false) {
        const SceneTime time = cases_[0].time;
        const auto render = [&](const FrameSettings& s) {
            FrameSettings with = s;
            if (cutsOn) with.cuts.tileCulling = TileCulling::On;
            return scene_->render(with, time);
        };
        return bench::scoreStabilityCase(render, cases_[0], reference_, bench::stabilityMethod(method));
    }
    void TearDown() override {
        scene_.reset();
        GpuTest::TearDown();
    }

private:
    Scene scene() const {
        Scene s;
        s.mesh = cases_[0].mesh;
        s.animation = cases_[0].animation;
        return s;
    }
    std::vector<bench::StabilityCase> cases_;
    bench::CaseReference reference_;
    std::unique_ptr<cli::GpuScene> scene_;
};

std::string describe(const bench::CaseScore& s) {
    return std::to_string(s.interiorMismatches) + " of " + std::to_string(s.interiorPixels) + " interior pixels differ (worst light " +
           std::to_string(s.interiorErrorPercent) + "%)";
}

// ---- auto and z-fail hold on cases 1-7 --------------------------------------------------------

class StabilityRobust : public StabilityTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(StabilityRobust, AutoAndZFailMatchTheReference) {
    const bench::StabilityCase* c = load(GetParam());
    if (!c) GTEST_SKIP() << "mesh file not installed";
    for (const char* method : {"auto", "zfail"}) {
        SCOPED_TRACE(method);
        const bench::CaseScore s = score(method);
        if (c->analytic)
            EXPECT_EQ(s.interiorMismatches, 0u) << describe(s);
        else
            EXPECT_LE(s.interiorErrorPercent, kRobustPercent) << describe(s);
    }
}

// The exact cuts that are switches change no mask: every score is the same with them all forced on.
TEST_P(StabilityRobust, ExactCutsForcedOnChangeNoScore) {
    const bench::StabilityCase* c = load(GetParam());
    if (!c) GTEST_SKIP() << "mesh file not installed";
    for (const char* method : {"auto", "zfail", "zpass"}) {
        SCOPED_TRACE(method);
        const bench::CaseScore off = score(method), on = score(method, true);
        EXPECT_EQ(on.interiorMismatches, off.interiorMismatches) << describe(on);
        EXPECT_EQ(on.totalMismatches, off.totalMismatches);
        EXPECT_EQ(on.flicker, off.flicker);
    }
}

std::vector<std::string> robustCaseIds() {
    std::vector<std::string> ids;
    for (const std::string& id : bench::stabilityCaseIds())
        if (const int group = std::stoi(id); (group >= 1 && group <= 7 && id != "6-depth-300") || group == 11) ids.push_back(id);
    return ids;
}

std::string paramName(const ::testing::TestParamInfo<std::string>& info) {
    std::string name;
    for (char ch : info.param) name += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
    return name;
}

INSTANTIATE_TEST_SUITE_P(StabilityCases, StabilityRobust, ::testing::ValuesIn(robustCaseIds()), paramName);

// ---- case 6: beyond 255 layers the wrap must be detected ---------------------------------------

class StabilityStencilLimit : public StabilityTest {};

TEST_F(StabilityStencilLimit, WrapBeyond255LayersIsRealAndDetected) {
    ASSERT_TRUE(load("6-depth-300"));
    const bench::CaseScore zfail = score("zfail");
    EXPECT_GT(zfail.interiorErrorPercent, 1.0) << "256 volumes over the ring must wrap the 8-bit count (measured 3.1%)";
    for (const char* method : {"auto", "zfail"}) {
        SCOPED_TRACE(method);
        const bench::CaseScore s = score(method);
        EXPECT_GT(s.overflowPixels, 0) << "overflow not detected; " << describe(s);
    }
}

TEST_F(StabilityStencilLimit, NothingIsFlaggedWithinTheLimit) {
    ASSERT_TRUE(load("6-depth-200"));
    for (const char* method : {"auto", "zfail"}) {
        SCOPED_TRACE(method);
        const bench::CaseScore s = score(method);
        EXPECT_EQ(s.overflowPixels, 0) << describe(s);
        EXPECT_EQ(s.interiorMismatches, 0u) << describe(s);
    }
}

// ---- case 9: no flicker beyond the reference's -------------------------------------------------

class StabilityTemporal : public StabilityTest {};

TEST_F(StabilityTemporal, AutoDoesNotFlickerAlongTheLightPath) {
    ASSERT_TRUE(load("9-light-orbit"));
    const bench::CaseScore s = score("auto");
    EXPECT_LE(s.flicker, s.referenceFlicker) << "auto flickers at " << s.flicker << " pixel-steps; " << describe(s);
    EXPECT_LE(s.interiorErrorPercent, kRobustPercent) << describe(s);
}

// ---- group 10: low lights over fine casters, judged with the shadow edges ---------------------

class StabilityLowLight : public StabilityTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(StabilityLowLight, VolumesPutEveryEdgeWhereTheReferenceDoes) {
    const bench::StabilityCase* c = load(GetParam());
    ASSERT_TRUE(c);
    ASSERT_TRUE(c->judgeTotalError);
    for (const char* method : {"auto", "zfail"}) {
        SCOPED_TRACE(method);
        const bench::CaseScore s = score(method);
        EXPECT_EQ(s.interiorMismatches, 0u) << describe(s);
        EXPECT_LE(s.totalErrorPercent, 0.01) << s.totalMismatches << " of " << s.geometryPixels << " geometry pixels";
    }
}

TEST_P(StabilityLowLight, ShadowMapsDisplaceTheEdges) {
    ASSERT_TRUE(load(GetParam()));
    EXPECT_GT(score("shadowmap-512").totalErrorPercent, 0.2) << "measured 0.5-4.1%";
    EXPECT_GT(score("shadowmap-2048").totalErrorPercent, 0.03) << "measured 0.09-1.0%";
}

std::vector<std::string> lowLightCaseIds() {
    std::vector<std::string> ids;
    for (const std::string& id : bench::stabilityCaseIds())
        if (std::stoi(id) == 10) ids.push_back(id);
    return ids;
}

INSTANTIATE_TEST_SUITE_P(StabilityCases, StabilityLowLight, ::testing::ValuesIn(lowLightCaseIds()), paramName);

// ---- the known failures really fail -------------------------------------------------------------

class StabilityKnownFailures : public StabilityTest {};

TEST_F(StabilityKnownFailures, ZPassBreaksWithTheEyeInsideAVolume) {
    ASSERT_TRUE(load("1-eye-in-volume"));
    EXPECT_GT(score("zpass").interiorErrorPercent, 10.0) << "measured 55%";
}

TEST_F(StabilityKnownFailures, ZFailBreaksWithAFiniteFarPlane) {
    ASSERT_TRUE(load("2-finite-far"));
    EXPECT_GT(score("zfail-finite-far").interiorErrorPercent, 10.0) << "measured 84%";
    EXPECT_EQ(score("zfail").interiorMismatches, 0u) << "with Pinf the same case is exact";
}

TEST_F(StabilityKnownFailures, VertexNormalExtrusionBreaksOnACoarseTorus) {
    ASSERT_TRUE(load("8-coarse-torus"));
    EXPECT_GT(score("vertex-normal").interiorErrorPercent, 0.4) << "measured 0.96%";
    EXPECT_EQ(score("auto").interiorMismatches, 0u);
}

TEST_F(StabilityKnownFailures, CoarseShadowMapBreaksUnderAGrazingSun) {
    ASSERT_TRUE(load("5-grazing-sun"));
    EXPECT_GT(score("shadowmap-512").interiorErrorPercent, 0.3) << "measured 0.88%";
}

}  // namespace
}  // namespace svgen::test
