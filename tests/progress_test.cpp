// The progress line of animate and the benches (samples/progress.h): its format, and that nothing
// is written when it is not enabled (stderr not a terminal).
#include <gtest/gtest.h>

#include <sstream>

#include "../samples/progress.h"

namespace svgen::cli {
namespace {

TEST(Progress, LineShowsTheBarDoneTotalAndWhatRuns) {
    EXPECT_EQ(progressLine(0, 4, "torus: gpu", 8), "[        ] 0/4 torus: gpu");
    EXPECT_EQ(progressLine(1, 4, "engine: cpu1", 8), "[##      ] 1/4 engine: cpu1");
    EXPECT_EQ(progressLine(3, 4, "", 8), "[######  ] 3/4");
    EXPECT_EQ(progressLine(4, 4, "done", 8), "[########] 4/4 done");
    EXPECT_EQ(progressLine(9, 4, "", 4), "[####] 4/4") << "done is clamped to the total";
    EXPECT_EQ(progressLine(-2, 4, "", 4), "[    ] 0/4");
    EXPECT_EQ(progressLine(0, 0, "", 4), "[####] 0/0") << "nothing to do is all done";
}

TEST(Progress, RedrawsInPlaceAndEndsTheLineWhenDone) {
    std::ostringstream out;
    {
        Progress p(2, true, out);
        p.show(0, "a");
        p.show(1, "b");
        p.interrupt();
        p.show(1, "b");
        p.show(2, "done");
    }
    const std::string s = out.str();
    EXPECT_EQ(s, "\r" + progressLine(0, 2, "a") + "\033[K" + "\r" + progressLine(1, 2, "b") + "\033[K" + "\r\033[K" + "\r" +
                     progressLine(1, 2, "b") + "\033[K" + "\r" + progressLine(2, 2, "done") + "\033[K\n");
}

TEST(Progress, AnUnfinishedLineIsEndedOnDestruction) {
    std::ostringstream out;
    { Progress(3, true, out).show(1, "x"); }
    EXPECT_EQ(out.str().back(), '\n');
}

TEST(Progress, WritesNothingWhenNotATerminal) {
    std::ostringstream out;
    {
        Progress p(3, false, out);
        p.show(0, "a");
        p.interrupt();
        p.show(3, "done");
    }
    EXPECT_EQ(out.str(), "");
}

}  // namespace
}  // namespace svgen::cli
