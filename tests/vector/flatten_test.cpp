// Flattening: error within tolerance (property), near-minimal segment counts against a greedy
// reference, contour structure and transform scaling.

#include "vellum/vector/flatten.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

#include "vellum/vector/path_builder.h"

namespace vellum {
namespace {

struct Vec {
    double x, y;
};

Vec eval_cubic(const Point (&p)[4], double t) {
    const double mt = 1.0 - t;
    const double w0 = mt * mt * mt, w1 = 3 * mt * mt * t, w2 = 3 * mt * t * t, w3 = t * t * t;
    return {w0 * double{p[0].x} + w1 * double{p[1].x} + w2 * double{p[2].x} + w3 * double{p[3].x},
            w0 * double{p[0].y} + w1 * double{p[1].y} + w2 * double{p[2].y} + w3 * double{p[3].y}};
}

Vec eval_quad(const Point (&p)[3], double t) {
    const double mt = 1.0 - t;
    const double w0 = mt * mt, w1 = 2 * mt * t, w2 = t * t;
    return {w0 * double{p[0].x} + w1 * double{p[1].x} + w2 * double{p[2].x},
            w0 * double{p[0].y} + w1 * double{p[1].y} + w2 * double{p[2].y}};
}

double segment_distance(Vec p, Vec a, Vec b) {
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double len2 = dx * dx + dy * dy;
    double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

Vec to_vec(Point p) { return {double{p.x}, double{p.y}}; }

// The largest distance from densely sampled curve points (32 per segment) to the polyline
// start + pts, each measured against every segment (brute force: obviously correct).
template <typename Eval>
double max_error(Point start, const std::vector<Point>& pts, Eval eval) {
    std::vector<Vec> poly{to_vec(start)};
    for (Point p : pts) poly.push_back(to_vec(p));
    const std::size_t segs = poly.size() - 1;
    const int samples = static_cast<int>(segs) * 32 + 64;
    double worst = 0.0;
    for (int i = 0; i <= samples; ++i) {
        const Vec c = eval(static_cast<double>(i) / samples);
        double best = segs == 0 ? std::hypot(c.x - poly[0].x, c.y - poly[0].y) : 1e300;
        for (std::size_t k = 0; k < segs; ++k) {
            best = std::min(best, segment_distance(c, poly[k], poly[k + 1]));
        }
        worst = std::max(worst, best);
    }
    return worst;
}

// The greedy minimum segment count: from each start parameter take the longest chord (binary
// search on its end parameter) whose distance to the curve, by dense sampling, stays within
// tol. Greedy is optimal for this monotone "longest admissible chord" structure.
int greedy_min_segments(const Point (&p)[4], double tol) {
    const auto chord_error = [&](double t0, double t1) {
        const Vec a = eval_cubic(p, t0), b = eval_cubic(p, t1);
        double worst = 0.0;
        constexpr int kSamples = 48;
        for (int i = 1; i < kSamples; ++i) {
            const double t = t0 + (t1 - t0) * i / kSamples;
            worst = std::max(worst, segment_distance(eval_cubic(p, t), a, b));
        }
        return worst;
    };
    int count = 0;
    double t0 = 0.0;
    while (t0 < 1.0) {
        ++count;
        if (chord_error(t0, 1.0) <= tol) break;
        double lo = t0, hi = 1.0;  // chord to lo is admissible, to hi is not
        for (int i = 0; i < 30; ++i) {
            const double mid = 0.5 * (lo + hi);
            (chord_error(t0, mid) <= tol ? lo : hi) = mid;
        }
        t0 = lo;
        if (count > 100000) break;
    }
    return count;
}

Point random_point(std::mt19937& rng, float lo, float hi) {
    std::uniform_real_distribution<float> d(lo, hi);
    return {d(rng), d(rng)};
}

Transform random_transform(std::mt19937& rng) {
    std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
    std::uniform_real_distribution<double> log_scale(std::log(0.2), std::log(5.0));
    std::uniform_real_distribution<double> skew(-0.5, 0.5);
    std::uniform_real_distribution<double> shift(-100, 100);
    return Transform::translate(shift(rng), shift(rng)) * Transform::rotate(angle(rng)) *
           Transform::skew_x(skew(rng)) *
           Transform::scale(std::exp(log_scale(rng)), std::exp(log_scale(rng)));
}

// Distance slack for float storage of the output vertices and the sampling of the reference.
constexpr double kEpsilon = 1e-3;

TEST(FlattenCubic, ErrorWithinToleranceOnRandomCubics) {
    std::mt19937 rng(1234);
    std::uniform_real_distribution<float> tol_dist(0.02f, 1.0f);
    double worst_ratio = 0.0;
    for (int i = 0; i < 1000; ++i) {
        const Transform t = random_transform(rng);
        Point c[4];
        for (Point& p : c) p = t.map(random_point(rng, 0, 100));
        const float tol = tol_dist(rng);
        std::vector<Point> out;
        flatten_cubic(c, tol, out);
        ASSERT_FALSE(out.empty());
        EXPECT_EQ(out.back(), c[3]);
        EXPECT_EQ(out.size(), cubic_segment_count(c, tol));
        const double err = max_error(c[0], out, [&](double s) { return eval_cubic(c, s); });
        worst_ratio = std::max(worst_ratio, err / double{tol});
        ASSERT_LE(err, double{tol} + kEpsilon) << "case " << i;
    }
    RecordProperty("worst_error_ratio", std::to_string(worst_ratio));
}

TEST(FlattenQuad, ErrorWithinToleranceOnRandomQuads) {
    std::mt19937 rng(99);
    std::uniform_real_distribution<float> tol_dist(0.02f, 1.0f);
    for (int i = 0; i < 1000; ++i) {
        const Transform t = random_transform(rng);
        Point q[3];
        for (Point& p : q) p = t.map(random_point(rng, 0, 100));
        const float tol = tol_dist(rng);
        std::vector<Point> out;
        flatten_quad(q, tol, out);
        ASSERT_FALSE(out.empty());
        EXPECT_EQ(out.back(), q[2]);
        EXPECT_EQ(out.size(), quad_segment_count(q, tol));
        const double err = max_error(q[0], out, [&](double s) { return eval_quad(q, s); });
        ASSERT_LE(err, double{tol} + kEpsilon) << "case " << i;
    }
}

// Degenerate shapes: collinear control points turning back, cusps, coincident points.
TEST(FlattenCubic, DegenerateCurvesStayWithinTolerance) {
    const float tol = 0.1f;
    const Point cases[][4] = {
        {{0, 0}, {100, 0}, {-50, 0}, {50, 0}},     // collinear, turns back twice
        {{0, 0}, {100, 100}, {0, 100}, {100, 0}},  // cusp-like loop
        {{0, 0}, {100, 100}, {0, 100}, {100, 0}},
        {{0, 0}, {90, 60}, {10, 60}, {100, 0}},       // near cusp
        {{0, 0}, {0, 0}, {100, 50}, {100, 50}},       // controls on the end points
        {{5, 5}, {5, 5}, {5, 5}, {5, 5}},             // a point
        {{0, 0}, {50, 1e-4f}, {50, -1e-4f}, {0, 0}},  // thin closed loop
        {{0, 0}, {30, 0}, {60, 0}, {90, 0}},          // a straight line
    };
    for (const auto& c : cases) {
        std::vector<Point> out;
        flatten_cubic(c, tol, out);
        const double err = max_error(c[0], out, [&](double s) { return eval_cubic(c, s); });
        EXPECT_LE(err, double{tol} + kEpsilon) << c[1].x << "," << c[1].y;
    }
    const Point quads[][3] = {
        {{0, 0}, {100, 0}, {50, 0}},  // collinear, turns back
        {{0, 0}, {100, 0}, {0, 0}},   // out and back
        {{0, 0}, {0, 0}, {100, 0}},   // control on the start
        {{0, 0}, {100, 1e-3f}, {0, 1e-3f}},
    };
    for (const auto& q : quads) {
        std::vector<Point> out;
        flatten_quad(q, tol, out);
        const double err = max_error(q[0], out, [&](double s) { return eval_quad(q, s); });
        EXPECT_LE(err, double{tol} + kEpsilon) << q[1].x << "," << q[1].y;
    }
}

// Near-cusp cubics (control points swapped across the chord, so the curve nearly stops and
// turns): where the closed-form parabola integral underestimates chord errors most, so where a
// one-pass placement without the exact check overshoots the tolerance. Seeded and small.
TEST(FlattenCubic, NearCuspCubicsStayWithinTolerance) {
    std::mt19937 rng(4242);
    std::uniform_real_distribution<float> jitter(-3.0f, 3.0f);
    std::uniform_real_distribution<float> tol_dist(0.05f, 0.5f);
    for (int i = 0; i < 60; ++i) {
        const Point p0 = random_point(rng, 0, 50), p3 = random_point(rng, 150, 200);
        // A cusp sits where p1 - p0 and p3 - p2 are mirror images about the chord; jitter
        // moves it to either side (small loop or sharp near-cusp).
        const Point c[4] = {p0,
                            {p3.x + jitter(rng), p3.y + jitter(rng)},
                            {p0.x + jitter(rng), p0.y + jitter(rng)},
                            p3};
        const float tol = tol_dist(rng);
        std::vector<Point> out;
        flatten_cubic(c, tol, out);
        ASSERT_FALSE(out.empty());
        EXPECT_EQ(out.back(), c[3]);
        const double err = max_error(c[0], out, [&](double s) { return eval_cubic(c, s); });
        ASSERT_LE(err, double{tol} + kEpsilon) << "case " << i;
    }
}

// The requirement: at most 1.1× the fewest segments that meet the tolerance. The +1
// allows for rounding: both counts are whole numbers, and the greedy walk's last segment is
// usually a fraction of a full one, which our count (a rounded-up integral) cannot share.
TEST(FlattenCubic, SegmentCountNearGreedyMinimum) {
    std::mt19937 rng(777);
    long ours_total = 0, greedy_total = 0, wang_total = 0;
    for (int i = 0; i < 150; ++i) {
        Point c[4];
        for (Point& p : c) p = random_point(rng, 0, 200);
        const float tol = 0.1f;
        const auto ours = static_cast<int>(cubic_segment_count(c, tol));
        const int greedy = greedy_min_segments(c, double{tol});
        ours_total += ours;
        greedy_total += greedy;
        wang_total += wang_segment_count(c, tol);
        EXPECT_LE(ours, static_cast<int>(std::floor(1.1 * greedy)) + 1)
            << "case " << i << " greedy " << greedy;
    }
    // Wang's uniform bound is about twice the minimum (docs/architecture.md §2); ours must beat it.
    EXPECT_LT(ours_total, wang_total);
    RecordProperty("ours", std::to_string(ours_total));
    RecordProperty("greedy", std::to_string(greedy_total));
    RecordProperty("wang", std::to_string(wang_total));
    std::printf("segments: ours %ld greedy %ld wang %ld\n", ours_total, greedy_total, wang_total);
}

TEST(FlattenCubic, TightToleranceAddsSegments) {
    const Point c[4] = {{0, 0}, {0, 100}, {100, 100}, {100, 0}};
    const auto coarse = cubic_segment_count(c, 1.0f);
    const auto fine = cubic_segment_count(c, 0.01f);
    // Segment counts grow as 1/sqrt(tolerance): 100× tighter is about 10× more.
    EXPECT_GT(fine, 8 * coarse);
    EXPECT_LT(fine, 12 * coarse);
    // The documented floor: tolerances below 1e-4 behave like 1e-4; NaN too.
    EXPECT_EQ(cubic_segment_count(c, 1e-6f), cubic_segment_count(c, 1e-4f));
    EXPECT_EQ(cubic_segment_count(c, std::nanf("")), cubic_segment_count(c, 1e-4f));
}

TEST(Flatten, ToleranceScalesWithTransform) {
    const Path path = *PathBuilder().move_to({0, 0}).cubic_to({0, 10}, {10, 10}, {10, 0}).finish();
    FlatPath small, big;
    flatten(path, Transform::identity(), {}, small);
    flatten(path, Transform::scale(10, 10), {}, big);
    // 10× larger in device space: about sqrt(10) ≈ 3.2× more segments for the same px error.
    const double ratio =
        static_cast<double>(big.points.size() - 1) / static_cast<double>(small.points.size() - 1);
    EXPECT_GT(ratio, 2.5);
    EXPECT_LT(ratio, 4.0);
    // Points come out in device space.
    EXPECT_EQ(big.points.back(), (Point{100, 0}));
    EXPECT_FLOAT_EQ(big.bounds.right, 100.0f);
    EXPECT_FLOAT_EQ(big.bounds.left, 0.0f);
    EXPECT_NEAR(big.bounds.bottom, 75.0f, 0.1f);
}

TEST(Flatten, ContoursAndLonePoints) {
    const Path path = *PathBuilder()
                           .move_to({0, 0})
                           .line_to({10, 0})
                           .line_to({10, 0})  // exact repeat: deduped
                           .line_to({10, 10})
                           .close()
                           .move_to({20, 20})
                           .close()  // lone move + close: a 1-point contour
                           .move_to({30, 30})
                           .line_to({30, 30})  // zero-length line: a 1-point contour
                           .move_to({40, 40})
                           .line_to({50, 40})  // open
                           .move_to({60, 60})  // trailing bare move: nothing
                           .finish();
    FlatPath flat;
    flatten(path, Transform::identity(), {}, flat);
    ASSERT_EQ(flat.contours.size(), 4u);
    EXPECT_EQ(flat.contours[0].end - flat.contours[0].begin, 3u);
    EXPECT_TRUE(flat.contours[0].closed);
    EXPECT_EQ(flat.contours[1].end - flat.contours[1].begin, 1u);
    EXPECT_TRUE(flat.contours[1].closed);
    EXPECT_EQ(flat.points[flat.contours[1].begin], (Point{20, 20}));
    EXPECT_EQ(flat.contours[2].end - flat.contours[2].begin, 1u);
    EXPECT_FALSE(flat.contours[2].closed);
    EXPECT_EQ(flat.contours[3].end - flat.contours[3].begin, 2u);
    EXPECT_FALSE(flat.contours[3].closed);
    EXPECT_EQ(flat.contours[3].end, flat.points.size());
    EXPECT_EQ(flat.bounds, Rect::from_ltrb(0, 0, 50, 40));
}

TEST(Flatten, ClosedContourDoesNotRepeatItsStart) {
    const Path path = *PathBuilder().add_ellipse({0, 0}, {10, 10}).finish();
    FlatPath flat;
    flatten(path, Transform::identity(), {}, flat);
    ASSERT_EQ(flat.contours.size(), 1u);
    const Contour& c = flat.contours[0];
    EXPECT_TRUE(c.closed);
    EXPECT_NE(flat.points[c.begin], flat.points[c.end - 1]);
    EXPECT_GT(c.end - c.begin, 8u);
    for (std::uint32_t i = c.begin; i < c.end; ++i) {
        EXPECT_NEAR(length(flat.points[i]), 10.0f, 0.1f);
    }
}

TEST(Flatten, EmptyPathGivesNothing) {
    FlatPath flat;
    flat.points.push_back({1, 1});
    flatten(Path(), Transform::identity(), {}, flat);
    EXPECT_TRUE(flat.points.empty());
    EXPECT_TRUE(flat.contours.empty());
    EXPECT_TRUE(flat.bounds.is_empty());
}

}  // namespace
}  // namespace vellum
