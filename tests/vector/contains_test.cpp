// Point-in-area tests for hit testing (path.h's Path::contains, contains.h's stroke_contains),
// against geometry worked out by hand: distances from lines and circles, caps and joins.

#include "vellum/vector/contains.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "vellum/vector/path_builder.h"

namespace vellum {
namespace {

Path line(Point a, Point b) { return *PathBuilder().move_to(a).line_to(b).finish(); }

Path circle(Point c, float r) { return *PathBuilder().add_ellipse(c, {r, r}).finish(); }

StrokeStyle width(float w) {
    StrokeStyle s;
    s.width = w;
    return s;
}

TEST(PathContains, EvenOddHoleAndNonZeroNesting) {
    // Two squares of the same direction: nonzero fills the inner one (winding 2), even-odd
    // leaves it a hole.
    PathBuilder b;
    b.add_rect(Rect::from_xywh(0, 0, 100, 100)).add_rect(Rect::from_xywh(25, 25, 50, 50));
    const Path p = *b.finish();
    EXPECT_TRUE(p.contains({50, 50}));  // The default rule is nonzero.
    EXPECT_TRUE(p.contains({50, 50}, FillRule::kNonZero));
    EXPECT_FALSE(p.contains({50, 50}, FillRule::kEvenOdd));
    EXPECT_TRUE(p.contains({10, 50}, FillRule::kEvenOdd));
    EXPECT_FALSE(p.contains({110, 50}, FillRule::kNonZero));
    EXPECT_FALSE(p.contains({-0.5f, 50}, FillRule::kEvenOdd));
    EXPECT_FALSE(Path{}.contains({0, 0}));
}

TEST(PathContains, CurvesAreExactNotFlattened) {
    // Four cubics approximate the circle within 0.03 % of the radius: 0.03 at r = 100, so
    // points 0.1 in and out are decided by the curve, as no 0.1-tolerance polygon could.
    const Path c = circle({0, 0}, 100);
    for (int i = 0; i < 32; ++i) {
        const double a = 2 * std::numbers::pi * i / 32 + 0.1;
        const auto at = [&](double r) {
            return Point{static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a))};
        };
        EXPECT_TRUE(c.contains(at(99.9))) << i;
        EXPECT_FALSE(c.contains(at(100.1))) << i;
    }
}

TEST(StrokeReach, BoundsEveryCapAndJoin) {
    StrokeStyle s = width(10);
    s.join = LineJoin::kMiter;
    s.miter_limit = 4;
    EXPECT_FLOAT_EQ(stroke_reach(s), 20);
    s.join = LineJoin::kRound;
    EXPECT_FLOAT_EQ(stroke_reach(s), 5);
    s.cap = LineCap::kSquare;
    EXPECT_FLOAT_EQ(stroke_reach(s), 5 * std::numbers::sqrt2_v<float>);
    EXPECT_EQ(stroke_reach(width(0)), 0);
    EXPECT_EQ(stroke_reach(width(NAN)), 0);
}

TEST(StrokeContains, HalfTheWidthEachSideOfALine) {
    const Path l = line({0, 50}, {100, 50});
    const StrokeStyle s = width(10);
    EXPECT_TRUE(stroke_contains(l, s, {50, 50}));
    EXPECT_TRUE(stroke_contains(l, s, {50, 54.9f}));
    EXPECT_TRUE(stroke_contains(l, s, {50, 45.1f}));
    EXPECT_FALSE(stroke_contains(l, s, {50, 55.1f}));
    EXPECT_FALSE(stroke_contains(l, s, {50, 44.9f}));
    EXPECT_FALSE(stroke_contains(l, s, {50, 80}));  // Rejected by the bounds alone.
}

TEST(StrokeContains, CapsDecideTheEnds) {
    const Path l = line({0, 50}, {100, 50});
    StrokeStyle s = width(10);
    EXPECT_FALSE(stroke_contains(l, s, {100.5f, 50}));  // Butt: nothing past the end.
    EXPECT_TRUE(stroke_contains(l, s, {99.5f, 50}));
    s.cap = LineCap::kSquare;
    EXPECT_TRUE(stroke_contains(l, s, {104.5f, 54.5f}));  // The square's corner.
    EXPECT_FALSE(stroke_contains(l, s, {105.5f, 50}));
    s.cap = LineCap::kRound;
    EXPECT_TRUE(stroke_contains(l, s, {103.4f, 53.4f}));   // 4.81 from the end point.
    EXPECT_FALSE(stroke_contains(l, s, {104.5f, 54.5f}));  // 6.36: outside the half disc.
    EXPECT_TRUE(stroke_contains(l, s, {-4.8f, 50}));
}

TEST(StrokeContains, MiterAndBevelJoins) {
    // A right angle at (50, 50): the miter's tip is at (55, 45), sqrt 2 · 5 from the corner.
    const Path corner =
        *PathBuilder().move_to({0, 50}).line_to({50, 50}).line_to({50, 100}).finish();
    StrokeStyle s = width(10);
    s.join = LineJoin::kMiter;
    EXPECT_TRUE(stroke_contains(corner, s, {54.5f, 45.5f}));
    // The bevel joins the outer corners (50, 45) and (55, 50): the line x - y = 5.
    s.join = LineJoin::kBevel;
    EXPECT_FALSE(stroke_contains(corner, s, {54.5f, 45.5f}));
    EXPECT_FALSE(stroke_contains(corner, s, {53, 47.5f}));  // x - y = 5.5
    EXPECT_TRUE(stroke_contains(corner, s, {52, 47.5f}));   // x - y = 4.5
}

TEST(StrokeContains, CurvesAndTheirInside) {
    // A circle of radius 40 stroked 8 wide: the ring 36..44, the centre empty.
    const Path c = circle({50, 50}, 40);
    const StrokeStyle s = width(8);
    for (int i = 0; i < 16; ++i) {
        const double a = 2 * std::numbers::pi * i / 16 + 0.05;
        const auto at = [&](double r) {
            return Point{static_cast<float>(50 + r * std::cos(a)),
                         static_cast<float>(50 + r * std::sin(a))};
        };
        EXPECT_TRUE(stroke_contains(c, s, at(43.7))) << i;
        EXPECT_TRUE(stroke_contains(c, s, at(36.3))) << i;
        EXPECT_FALSE(stroke_contains(c, s, at(44.3))) << i;
        EXPECT_FALSE(stroke_contains(c, s, at(35.7))) << i;
    }
    EXPECT_FALSE(stroke_contains(c, s, {50, 50}));
}

TEST(StrokeContains, DashesLeaveGaps) {
    const Path l = line({0, 50}, {100, 50});
    StrokeStyle s = width(10);
    s.dashes = {10, 10};
    EXPECT_TRUE(stroke_contains(l, s, {5, 52}));
    EXPECT_FALSE(stroke_contains(l, s, {15, 52}));
    EXPECT_TRUE(stroke_contains(l, s, {25, 48}));
    s.dash_offset = 10;  // Shifts the pattern: the gap comes first.
    EXPECT_FALSE(stroke_contains(l, s, {5, 52}));
    EXPECT_TRUE(stroke_contains(l, s, {15, 52}));
}

TEST(StrokeContains, NothingStrokedContainsNothing) {
    EXPECT_FALSE(stroke_contains(line({0, 0}, {10, 0}), width(0), {5, 0}));
    EXPECT_FALSE(stroke_contains(Path{}, width(10), {0, 0}));
}

}  // namespace
}  // namespace vellum
