// svgen::volumeSteps, the public draw contract: one light's stencil count as an ordered list.
// Hand-made VolumeDraws (no device: the handles are only compared).
#include <gtest/gtest.h>

#include <vector>

#include "../compute/svgen.h"

namespace svgen {
namespace {

VkBuffer fakeBuffer(uint64_t id) { return reinterpret_cast<VkBuffer>(uintptr_t(id)); }  // 64-bit: handles are pointers

// A slot as record leaves it, at 100 x 80 pixels; offsets numbered so each names its command.
VolumeDraw slot(uint32_t s, bool doubles) {
    VolumeDraw d;
    d.slot = s;
    d.indexBuffer = fakeBuffer(0x100 + s);
    d.indirectBuffer = fakeBuffer(0x200);
    const VkDeviceSize base = 1000 * VkDeviceSize(s + 1);
    d.zfailDrawOffset = base + 1, d.zpassDrawOffset = base + 2, d.upParityDrawOffset = base + 3, d.downParityDrawOffset = base + 4;
    d.upTwiceDrawOffset = base + 5, d.downTwiceDrawOffset = base + 6, d.doublingDrawOffset = base + 7;
    d.doubleSides = doubles;
    d.viewExtent = {100, 80};
    d.zfailScissor = d.zpassScissor = {{0, 0}, {100, 80}};
    return d;
}

std::vector<VolumeStep> stepsOf(const std::vector<VolumeDraw>& draws, const VkRect2D* caller = nullptr) {
    std::vector<VolumeStep> out(kMaxStepsPerDraw * draws.size());
    const uint32_t n = volumeSteps(draws.data(), uint32_t(draws.size()), caller, out.data(), uint32_t(out.size()));
    EXPECT_LE(n, out.size());
    out.resize(n);
    return out;
}

using Op = VolumeStep::Op;

TEST(VolumeStepsTest, DoubledSidesGoAroundTheBitStepsThenEveryStream) {
    std::vector<VolumeDraw> draws = {slot(0, true), slot(1, false)};
    draws[0].zpassScissor = {{10, 20}, {30, 40}};
    draws[0].tiled = true;
    const std::vector<VolumeStep> s = stepsOf(draws);
    const std::vector<std::pair<Op, VkDeviceSize>> want = {
        {Op::BitSet, 1007}, {Op::UpParity, 1003}, {Op::BitClear, 1007}, {Op::DownParity, 1004}, {Op::ZPass, 1005},
        {Op::ZPass, 1006},  {Op::ZFail, 1001},    {Op::ZFail, 2001},    {Op::ZPass, 1002},      {Op::ZPass, 2002}};
    ASSERT_EQ(s.size(), want.size());
    for (size_t i = 0; i < want.size(); ++i) {
        EXPECT_EQ(s[i].op, want[i].first) << i;
        EXPECT_EQ(s[i].offset, want[i].second) << i;
    }
    // The bit steps cover the doubling slot's z-pass scissor and clip nothing.
    EXPECT_EQ(s[0].scissor.offset.x, 10);
    EXPECT_EQ(s[0].scissor.extent.height, 40u);
    EXPECT_EQ(s[0].clip, nullptr);
    // The z-pass steps of a tiled slot name their tile command; z-fail ones are never tiled.
    EXPECT_TRUE(s[1].tiled && s[1].tileCommand == 1);
    EXPECT_TRUE(s[3].tiled && s[3].tileCommand == 2);
    EXPECT_TRUE(s[5].tiled && s[5].tileCommand == 4);
    EXPECT_FALSE(s[6].tiled);
    EXPECT_TRUE(s[8].tiled && s[8].tileCommand == 0);
    EXPECT_FALSE(s[9].tiled);
    EXPECT_EQ(s[6].clip, &draws[0].zfailClip);
    EXPECT_EQ(s[8].clip, &draws[0].zpassClip);
    EXPECT_EQ(s[9].draw, &draws[1]);
}

TEST(VolumeStepsTest, StreamsThatCannotCountAreLeftOutAndScissorsMeetTheCallers) {
    std::vector<VolumeDraw> draws = {slot(0, true)};
    draws[0].zpassDrawn = false;  // no bit or parity steps either: they are z-pass
    draws[0].zfailScissor = {{50, 0}, {50, 80}};
    const VkRect2D caller{{0, 0}, {60, 10}};
    const std::vector<VolumeStep> s = stepsOf(draws, &caller);
    ASSERT_EQ(s.size(), 1u);
    EXPECT_EQ(s[0].op, Op::ZFail);
    EXPECT_EQ(s[0].scissor.offset.x, 50);
    EXPECT_EQ(s[0].scissor.extent.width, 10u);
    EXPECT_EQ(s[0].scissor.extent.height, 10u);
    const VkRect2D outside{{0, 0}, {40, 10}};
    EXPECT_TRUE(stepsOf(draws, &outside).empty());
}

TEST(VolumeStepsTest, ReportsTheCountBeyondCapacityAndRefusesForeignDraws) {
    std::vector<VolumeDraw> draws = {slot(0, true), slot(1, true)};
    VolumeStep few[3];
    EXPECT_EQ(volumeSteps(draws.data(), 2, nullptr, few, 3), 16u);
    EXPECT_EQ(few[0].op, Op::BitSet);
    EXPECT_EQ(few[1].op, Op::BitSet);
    EXPECT_EQ(few[2].op, Op::UpParity);
    EXPECT_EQ(volumeSteps(draws.data(), 2, nullptr, nullptr, 0), 16u);
    draws[1].indexBuffer = VK_NULL_HANDLE;
    EXPECT_THROW(volumeSteps(draws.data(), 2, nullptr, few, 3), InvalidInput);
}

}  // namespace
}  // namespace svgen
