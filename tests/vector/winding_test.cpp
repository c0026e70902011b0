// Winding numbers: orientation convention, nesting, self-intersection, and curves against a
// densely flattened polygon.

#include "vellum/vector/winding.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "vellum/vector/path_builder.h"

namespace vellum {
namespace {

// The reference: crossing count of a polygon (every contour closed), the textbook
// half-open rule, in double.
int polygon_winding(const std::vector<std::vector<Point>>& contours, Point p) {
    const double px = p.x, py = p.y;
    int w = 0;
    for (const auto& c : contours) {
        for (std::size_t i = 0; i < c.size(); ++i) {
            const Point a = c[i], b = c[(i + 1) % c.size()];
            const double ay = a.y, by = b.y, ax = a.x, bx = b.x;
            const bool up = ay <= py && py < by, down = by <= py && py < ay;
            if (!up && !down) continue;
            const double x = ax + (py - ay) * (bx - ax) / (by - ay);
            if (x > px) w += up ? 1 : -1;
        }
    }
    return w;
}

Path square(float x0, float y0, float size, bool clockwise) {
    PathBuilder b;
    if (clockwise) {
        b.move_to({x0, y0})
            .line_to({x0 + size, y0})
            .line_to({x0 + size, y0 + size})
            .line_to({x0, y0 + size});
    } else {
        b.move_to({x0, y0})
            .line_to({x0, y0 + size})
            .line_to({x0 + size, y0 + size})
            .line_to({x0 + size, y0});
    }
    return *b.close().finish();
}

TEST(Winding, SquaresBothOrientations) {
    // Clockwise on screen (y down) winds +1, counter-clockwise -1.
    EXPECT_EQ(winding_number(square(0, 0, 10, true), {5, 5}), 1);
    EXPECT_EQ(winding_number(square(0, 0, 10, false), {5, 5}), -1);
    EXPECT_EQ(winding_number(square(0, 0, 10, true), {15, 5}), 0);
    EXPECT_EQ(winding_number(square(0, 0, 10, true), {-5, 5}), 0);
    EXPECT_EQ(winding_number(square(0, 0, 10, true), {5, -5}), 0);
    EXPECT_TRUE(contains(square(0, 0, 10, false), {5, 5}, FillRule::kNonZero));
    EXPECT_TRUE(contains(square(0, 0, 10, false), {5, 5}, FillRule::kEvenOdd));
}

TEST(Winding, SubpathsAreImplicitlyClosed) {
    // An open triangle still winds.
    const Path open = *PathBuilder().move_to({0, 0}).line_to({10, 0}).line_to({10, 10}).finish();
    EXPECT_EQ(winding_number(open, {8, 2}), 1);
}

TEST(Winding, NestedContours) {
    PathBuilder b;
    b.add_rect(Rect::from_xywh(0, 0, 30, 30));
    b.add_rect(Rect::from_xywh(10, 10, 10, 10));  // same direction: winding 2 inside
    const Path same = *b.finish();
    EXPECT_EQ(winding_number(same, {15, 15}), 2);
    EXPECT_EQ(winding_number(same, {5, 15}), 1);
    EXPECT_TRUE(contains(same, {15, 15}, FillRule::kNonZero));
    EXPECT_FALSE(contains(same, {15, 15}, FillRule::kEvenOdd));

    PathBuilder h;
    h.add_rect(Rect::from_xywh(0, 0, 30, 30));
    h.move_to({10, 10}).line_to({10, 20}).line_to({20, 20}).line_to({20, 10}).close();
    const Path hole = *h.finish();
    EXPECT_EQ(winding_number(hole, {15, 15}), 0);
    EXPECT_FALSE(contains(hole, {15, 15}, FillRule::kNonZero));
}

TEST(Winding, FigureEight) {
    // Lobes of opposite orientation: +1 in one, -1 in the other.
    const Path eight = *PathBuilder()
                            .move_to({0, 0})
                            .line_to({10, 10})
                            .line_to({10, 0})
                            .line_to({0, 10})
                            .close()
                            .finish();
    const int left = winding_number(eight, {2, 5});
    const int right = winding_number(eight, {8, 5});
    EXPECT_EQ(std::abs(left), 1);
    EXPECT_EQ(left, -right);
    EXPECT_EQ(winding_number(eight, {5, 1}), 0);
}

TEST(Winding, CircleWithCurves) {
    const Path circle = *PathBuilder().add_ellipse({0, 0}, {10, 10}).finish();
    EXPECT_EQ(winding_number(circle, {0, 0}), 1);
    EXPECT_EQ(winding_number(circle, {9.9f, 0.5f}), 1);
    EXPECT_EQ(winding_number(circle, {7.2f, 7.2f}), 0);  // outside, inside the control hull
    EXPECT_EQ(winding_number(circle, {-9.9f, -0.5f}), 1);
    // The ray through the start point (an on-curve vertex) counts once.
    EXPECT_EQ(winding_number(circle, {5, 0}), 1);
}

// Random curved paths against a densely flattened polygon. Points closer than the polygon's
// error to the boundary may legitimately differ, so those are skipped.
TEST(Winding, CurvesMatchDenselyFlattenedPolygon) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> c(0, 100);
    int compared = 0;
    for (int shape = 0; shape < 40; ++shape) {
        PathBuilder b;
        std::vector<std::vector<Point>> poly;
        for (int sub = 0; sub < 2; ++sub) {
            Point cur{c(rng), c(rng)};
            b.move_to(cur);
            poly.push_back({cur});
            for (int seg = 0; seg < 3; ++seg) {
                const Point c1{c(rng), c(rng)}, c2{c(rng), c(rng)}, end{c(rng), c(rng)};
                const bool quad = (seg + shape) % 2 == 0;
                if (quad) {
                    b.quad_to(c1, end);
                } else {
                    b.cubic_to(c1, c2, end);
                }
                const double x0 = cur.x, y0 = cur.y, x1 = c1.x, y1 = c1.y, x2 = c2.x, y2 = c2.y,
                             x3 = end.x, y3 = end.y;
                constexpr int kSteps = 2000;
                for (int i = 1; i <= kSteps; ++i) {
                    const double t = static_cast<double>(i) / kSteps, mt = 1 - t;
                    double x, y;
                    if (quad) {
                        x = mt * mt * x0 + 2 * mt * t * x1 + t * t * x3;
                        y = mt * mt * y0 + 2 * mt * t * y1 + t * t * y3;
                    } else {
                        x = mt * mt * mt * x0 + 3 * mt * mt * t * x1 + 3 * mt * t * t * x2 +
                            t * t * t * x3;
                        y = mt * mt * mt * y0 + 3 * mt * mt * t * y1 + 3 * mt * t * t * y2 +
                            t * t * t * y3;
                    }
                    poly.back().push_back({static_cast<float>(x), static_cast<float>(y)});
                }
                cur = end;
            }
        }
        const Path path = *b.finish();
        // Distance from p to the polygon's edges, to skip points on the boundary.
        const auto near_boundary = [&](Point p) {
            for (const auto& ring : poly) {
                for (std::size_t i = 0; i < ring.size(); ++i) {
                    const Point a = ring[i], e = ring[(i + 1) % ring.size()];
                    const Point d = e - a;
                    const float len2 = dot(d, d);
                    float t = len2 > 0 ? dot(p - a, d) / len2 : 0.0f;
                    t = std::clamp(t, 0.0f, 1.0f);
                    // Chords of 2000-step polygons deviate by < 0.01 from the curve here.
                    if (distance(p, a + d * t) < 0.05f) return true;
                }
            }
            return false;
        };
        for (int i = 0; i < 25; ++i) {
            const Point p{c(rng), c(rng)};
            if (near_boundary(p)) continue;
            EXPECT_EQ(winding_number(path, p), polygon_winding(poly, p))
                << "shape " << shape << " point " << p.x << "," << p.y;
            ++compared;
        }
    }
    EXPECT_GT(compared, 900);
}

}  // namespace
}  // namespace vellum
