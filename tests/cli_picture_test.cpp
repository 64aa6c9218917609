// svgen render's pictures from the command line: --show volumes / counts, --area-light and
// coloured lights, with their usage errors.
#include <gtest/gtest.h>

#include "../samples/render/count_view.h"
#include "cli_util.h"

namespace {

using cli_test::CliRun;
using cli_test::expectUsageError;
using cli_test::outDir;
using cli_test::png;
using cli_test::svgen;
using svgen::Image8;
using svgen::countViewPixel;
using svgen::kCountLevels;
using svgen::kMaskEmpty;
using svgen::kMaskLit;
using svgen::kMaskShadow;

const std::string kTwoLights = " --light point:2,4,1 --light point:-1.5,4,1.5 --width 160 --height 120 --validate";

TEST(CliPicture, ShowCountsAndVolumesWriteTheirPictures) {
    const std::string d = outDir(), scene = "render builtin:torus-on-plane" + kTwoLights;
    ASSERT_EQ(svgen(scene + " --out " + d + "/p_plain.png").status, 0);
    const CliRun counts = svgen(scene + " --show counts --out " + d + "/p_counts.png");
    ASSERT_EQ(counts.status, 0) << counts.err;
    const CliRun volumes = svgen(scene + " --show volumes --out " + d + "/p_volumes.png");
    ASSERT_EQ(volumes.status, 0) << volumes.err;
    const Image8 plain = png(d + "/p_plain.png"), c = png(d + "/p_counts.png"), v = png(d + "/p_volumes.png");
    ASSERT_EQ(c.pixels.size(), plain.pixels.size());
    size_t level[kCountLevels + 1] = {}, unexplained = 0, changed = 0;
    for (size_t p = 0; p < plain.pixels.size(); p += 4) {
        int k = 0;
        while (k <= kCountLevels && countViewPixel(unsigned(k), &plain.pixels[p]) !=
                                        std::array<uint8_t, 3>{c.pixels[p], c.pixels[p + 1], c.pixels[p + 2]})
            ++k;
        if (k > kCountLevels) ++unexplained;
        else ++level[k];
        changed += v.pixels[p] != plain.pixels[p] || v.pixels[p + 1] != plain.pixels[p + 1] || v.pixels[p + 2] != plain.pixels[p + 2];
    }
    EXPECT_EQ(unexplained, 0u) << "every pixel is a ramp colour over the plain frame";
    for (int k = 0; k <= 2; ++k) EXPECT_GT(level[k], 100u) << "pixels in " << k << " volumes";
    EXPECT_GT(changed, 300u) << "the volumes tint the frame";
    EXPECT_EQ(svgen(scene + " --show counts --method vertex-normal --out " + d + "/p_vn.png").status, 0);
    EXPECT_EQ(svgen(scene + " --show volumes --method cpu-zfail --out " + d + "/p_cpu.png").status, 0);
    EXPECT_EQ(png(d + "/p_cpu.png").pixels, v.pixels) << "cpu-zfail draws the same volumes";
}

TEST(CliPicture, AreaLightMaskHasAPenumbraAndKeepsTheHardShadowsCoreAndLight) {
    const std::string d = outDir();
    const std::string view = "render builtin:cube-on-plane --light point:2,4,1 --eye 0,6,4 --target 0,0,0 --width 240 --height 180 --validate";
    ASSERT_EQ(svgen(view + " --out " + d + "/a_hard.png --mask " + d + "/a_hard_mask.png").status, 0);
    const CliRun r = svgen(view + " --area-light 8 --area-radius 0.3 --out " + d + "/a_soft.png --mask " + d + "/a_soft_mask.png");
    ASSERT_EQ(r.status, 0) << r.err;
    const Image8 hard = png(d + "/a_hard_mask.png"), soft = png(d + "/a_soft_mask.png");
    ASSERT_EQ(soft.pixels.size(), hard.pixels.size()) << "one mask for the one light";
    size_t penumbra = 0, compared = 0, wrong = 0;
    for (uint8_t v : soft.pixels) penumbra += v != kMaskShadow && v != kMaskLit && v != kMaskEmpty;
    const int k = 4;  // away from the hard edges by more than the penumbra's half-width
    for (int y = k; y + k < hard.height; ++y)
        for (int x = k; x + k < hard.width; ++x) {
            bool uniform = true;
            for (int dy = -k; dy <= k && uniform; ++dy)
                for (int dx = -k; dx <= k && uniform; ++dx) uniform = hard.at(x + dx, y + dy) == hard.at(x, y);
            if (!uniform) continue;
            ++compared;
            wrong += soft.at(x, y) != hard.at(x, y);
        }
    EXPECT_GT(penumbra, 50u);
    EXPECT_GT(compared, size_t(hard.width * hard.height / 2));
    EXPECT_EQ(wrong, 0u) << "of " << compared;
}

TEST(CliPicture, ColouredLightsAddTheirColours) {
    const std::string d = outDir(), scene = "render builtin:cube-on-plane --width 96 --height 72 --validate";
    ASSERT_EQ(svgen(scene + " --light point:2,4,1@0,0,0 --out " + d + "/c_black.png").status, 0);
    ASSERT_EQ(svgen(scene + " --light point:2,4,1@1,0,0 --out " + d + "/c_red.png").status, 0);
    ASSERT_EQ(svgen(scene + " --light point:2,4,1@1,0,0 --light dir:0.3,-1,0.2@0,0,0.5 --out " + d + "/c_two.png").status, 0);
    const Image8 black = png(d + "/c_black.png"), red = png(d + "/c_red.png"), two = png(d + "/c_two.png");
    size_t reddened = 0, blued = 0, wrong = 0;
    for (size_t p = 0; p < black.pixels.size(); p += 4) {
        reddened += red.pixels[p] > black.pixels[p] + 20;
        blued += two.pixels[p + 2] > black.pixels[p + 2] + 20;
        wrong += red.pixels[p + 1] != black.pixels[p + 1] || red.pixels[p + 2] != black.pixels[p + 2] ||
                 std::abs(two.pixels[p] - red.pixels[p]) > 1 || std::abs(two.pixels[p + 1] - black.pixels[p + 1]) > 1;
    }
    EXPECT_GT(reddened, 1000u);
    EXPECT_GT(blued, 1000u);
    EXPECT_EQ(wrong, 0u);
}

TEST(CliPicture, BadPictureFlagsGiveOneLineErrors) {
    const std::string out = " --out " + outDir() + "/bad_picture.png", scene = "render builtin:cube-on-plane";
    expectUsageError(scene + " --show everything" + out, "--show");
    expectUsageError(scene + " --show volumes --method shadowmap" + out, "shadowmap");
    expectUsageError(scene + " --show counts --method shadowmap" + out, "shadowmap");
    expectUsageError(scene + " --show volumes --method vertex-normal" + out, "vertex-normal");
    expectUsageError(scene + " --area-light 0" + out, "--area-light");
    expectUsageError(scene + " --area-light 17" + out, "--area-light");
    expectUsageError(scene + " --area-light 9 --light point:1,3,1 --light dir:0,-1,0" + out, "limit of 16");
    expectUsageError(scene + " --area-radius 0.2" + out, "--area-light");
    expectUsageError(scene + " --area-light 4 --area-radius -1" + out, "--area-radius");
    expectUsageError(scene + " --area-light 4 --area-radius inf" + out, "--area-radius");
    expectUsageError(scene + " --area-light 16 --width 8192 --height 8192" + out, "budget");
    expectUsageError(scene + " --light point:1,2,3@1,0" + out, "@R,G,B");
    expectUsageError(scene + " --light point:1,2,3@1,0,x" + out, "@R,G,B");
    expectUsageError(scene + " --light point:1,2,3@-1,0,0" + out, "colour");
    expectUsageError(scene + " --light dir:0,-1,0@nan,0,0" + out, "colour");
    expectUsageError(scene + " --light point:1,2,3@" + out, "@R,G,B");
}

}  // namespace
