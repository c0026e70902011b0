// Stroker tests: seeded properties (the nonzero fill of the stroke is exactly the set of points
// within width/2 of the path, for round joins and caps; on smooth paths that cover themselves
// once the winding is exactly 0 or 1, as analytic coverage needs), one outline per subpath and
// its size, plus examples for every join, cap and degenerate case.

#include "vellum/vector/stroke.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <vector>

#include "vellum/vector/flatten.h"
#include "vellum/vector/path_builder.h"
#include "vellum/vector/winding.h"

namespace vellum {
namespace {

/// The tolerance every example strokes with, in user units.
constexpr float kTolerance = 0.1f;

float segment_distance(Point p, Point a, Point b) {
    const Point ab = b - a;
    const float len2 = dot(ab, ab);
    const float t = len2 > 0.0f ? std::clamp(dot(p - a, ab) / len2, 0.0f, 1.0f) : 0.0f;
    return distance(p, a + ab * t);
}

/// The path flattened far below the stroke tolerance, so distances to it are the reference.
struct DenseReference {
    explicit DenseReference(const Path& path) {
        ApproximationOptions options;
        options.tolerance_px = 2e-4f;
        flatten(path, Transform::identity(), options, flat);
    }

    float distance_to(Point p) const {
        float best = std::numeric_limits<float>::infinity();
        for (const Contour& c : flat.contours) {
            if (c.end - c.begin == 1) best = std::min(best, distance(p, flat.points[c.begin]));
            for (std::uint32_t i = c.begin; i + 1 < c.end; ++i) {
                best = std::min(best, segment_distance(p, flat.points[i], flat.points[i + 1]));
            }
            if (c.closed && c.end - c.begin > 1) {
                best = std::min(best,
                                segment_distance(p, flat.points[c.end - 1], flat.points[c.begin]));
            }
        }
        return best;
    }

    FlatPath flat;
};

/// Checks the stroke property at `samples` random points around the path: winding ≠ 0 exactly
/// where the distance to the path is ≤ w/2, outside a band of the tolerance (the outline's
/// allowed error) plus 1e-3 (float error of the reference distance). Also checks the winding
/// is never negative. Returns the number of failures (reported with the first few).
int check_round_stroke(const Path& path, float width, std::mt19937& rng, int samples) {
    StrokeStyle style;
    style.width = width;
    style.join = LineJoin::kRound;
    style.cap = LineCap::kRound;
    const std::optional<Path> stroke = stroke_to_path(path, style, kTolerance);
    if (!stroke) {
        ADD_FAILURE() << "no stroke";
        return 1;
    }
    const DenseReference ref(path);
    const float h = width * 0.5f;
    const float band = kTolerance + 1e-3f;
    const Rect area = path.control_bounds().outset(h + 2.0f);
    std::uniform_real_distribution<float> ux(area.left, area.right);
    std::uniform_real_distribution<float> uy(area.top, area.bottom);
    std::uniform_real_distribution<float> near(-0.6f, 0.6f);
    int failures = 0;
    for (int i = 0; i < samples; ++i) {
        Point p{ux(rng), uy(rng)};
        if (i % 2 == 1 && !ref.flat.points.empty()) {
            // Half the samples near the outline, where mistakes live: a random reference point
            // pushed out by about h.
            const Point q =
                ref.flat.points[static_cast<std::size_t>(rng() % ref.flat.points.size())];
            const float a = std::uniform_real_distribution<float>(0.0f, 6.2831853f)(rng);
            const float r = h * (1.0f + near(rng) * 0.2f);
            p = q + Point{std::cos(a), std::sin(a)} * r;
        }
        const float d = ref.distance_to(p);
        if (std::abs(d - h) < band) continue;
        const int w = winding_number(*stroke, p);
        const bool inside = d < h;
        if (w < 0 || (w != 0) != inside) {
            if (++failures <= 5) {
                ADD_FAILURE() << "point (" << p.x << ", " << p.y << ") distance " << d
                              << " half width " << h << " winding " << w;
            }
        }
    }
    return failures;
}

Point random_point(std::mt19937& rng) {
    std::uniform_real_distribution<float> u(0.0f, 100.0f);
    return {u(rng), u(rng)};
}

/// A random subpath or two of lines, quadratics and cubics, sometimes closed.
Path random_path(std::mt19937& rng) {
    PathBuilder b;
    const int subpaths = 1 + static_cast<int>(rng() % 2);
    for (int s = 0; s < subpaths; ++s) {
        b.move_to(random_point(rng));
        const int segments = 1 + static_cast<int>(rng() % 4);
        for (int i = 0; i < segments; ++i) {
            switch (rng() % 3) {
                case 0:
                    b.line_to(random_point(rng));
                    break;
                case 1:
                    b.quad_to(random_point(rng), random_point(rng));
                    break;
                default:
                    b.cubic_to(random_point(rng), random_point(rng), random_point(rng));
                    break;
            }
        }
        if (rng() % 3 == 0) b.close();
    }
    return *b.finish();
}

StrokeStyle style_of(float width, LineJoin join, LineCap cap) {
    StrokeStyle s;
    s.width = width;
    s.join = join;
    s.cap = cap;
    return s;
}

bool covers(const std::optional<Path>& stroke, Point p) {
    return stroke && winding_number(*stroke, p) != 0;
}

TEST(Stroke, RoundStrokeIsExactlyThePointsWithinHalfWidth) {
    std::mt19937 rng(20261213);
    for (int i = 0; i < 30; ++i) {
        const Path path = random_path(rng);
        const float width = std::uniform_real_distribution<float>(0.5f, 30.0f)(rng);
        SCOPED_TRACE(testing::Message() << "path " << i << " width " << width);
        EXPECT_EQ(check_round_stroke(path, width, rng, 250), 0);
    }
}

TEST(Stroke, BevelLiesInsideRoundAndMiter) {
    // A bevel triangle lies inside the round join's inscribed arc and inside the miter kite,
    // so coverage nests: bevel ⊆ round (which is exactly d < h) and bevel ⊆ miter. (A bevel
    // does not hold every point within h: past a sharp corner it is close to the vertex.)
    std::mt19937 rng(99);
    for (int i = 0; i < 12; ++i) {
        const Path path = random_path(rng);
        const float width = std::uniform_real_distribution<float>(1.0f, 25.0f)(rng);
        StrokeStyle style = style_of(width, LineJoin::kBevel, LineCap::kRound);
        style.miter_limit = 20.0f;
        const auto bevel = stroke_to_path(path, style, kTolerance);
        style.join = LineJoin::kRound;
        const auto round = stroke_to_path(path, style, kTolerance);
        style.join = LineJoin::kMiter;
        const auto miter = stroke_to_path(path, style, kTolerance);
        ASSERT_TRUE(bevel && round && miter);
        const DenseReference ref(path);
        const float h = 0.5f * width;
        const Rect area = path.control_bounds().outset(h + 2.0f);
        std::uniform_real_distribution<float> ux(area.left, area.right);
        std::uniform_real_distribution<float> uy(area.top, area.bottom);
        int failures = 0;
        for (int k = 0; k < 200; ++k) {
            const Point p{ux(rng), uy(rng)};
            const float d = ref.distance_to(p);
            // Points on or near the outline may land either side in float.
            if (std::abs(d - h) < kTolerance + 1e-3f) continue;
            const bool b = covers(bevel, p);
            const bool r = covers(round, p);
            const bool m = covers(miter, p);
            if ((b && !r) || (b && !m) || (d < h) != r) {
                if (++failures <= 3) {
                    ADD_FAILURE() << "point (" << p.x << ", " << p.y << ") distance " << d
                                  << " half width " << h << " bevel " << b << " round " << r
                                  << " miter " << m;
                }
            }
        }
        EXPECT_EQ(failures, 0) << "path " << i << " width " << width;
    }
}

TEST(Stroke, CuspIsCoveredWithoutHoles) {
    // B'(0.5) = 0: a cusp at (50, 50) (the control polygon crosses itself symmetrically).
    const Path path =
        *PathBuilder().move_to({0, 100}).cubic_to({100, 0}, {0, 0}, {100, 100}).finish();
    std::mt19937 rng(7);
    for (float width : {2.0f, 12.0f, 40.0f}) {
        SCOPED_TRACE(width);
        EXPECT_EQ(check_round_stroke(path, width, rng, 1500), 0);
    }
}

TEST(Stroke, CurveTighterThanHalfWidthIsCoveredWithoutHoles) {
    // The apex of this parabola has a radius of curvature of 2.5, far below h = 20.
    const Path path = *PathBuilder().move_to({0, 0}).quad_to({50, 100}, {100, 0}).finish();
    const Path loop =
        *PathBuilder().move_to({10, 50}).cubic_to({120, 0}, {120, 100}, {60, 20}).finish();
    std::mt19937 rng(8);
    EXPECT_EQ(check_round_stroke(path, 40.0f, rng, 1500), 0);
    EXPECT_EQ(check_round_stroke(loop, 30.0f, rng, 1500), 0);
}

TEST(Stroke, NothingToDraw) {
    const Path line = *PathBuilder().move_to({0, 0}).line_to({10, 0}).finish();
    EXPECT_FALSE(stroke_to_path(line, style_of(0.0f, LineJoin::kMiter, LineCap::kRound), 0.1f));
    EXPECT_FALSE(stroke_to_path(line, style_of(-1.0f, LineJoin::kMiter, LineCap::kRound), 0.1f));
    EXPECT_FALSE(stroke_to_path(Path(), style_of(1.0f, LineJoin::kMiter, LineCap::kRound), 0.1f));
    const Path dot = *PathBuilder().move_to({10, 10}).close().finish();
    EXPECT_FALSE(stroke_to_path(dot, style_of(4.0f, LineJoin::kMiter, LineCap::kButt), 0.1f));
    EXPECT_TRUE(stroke_to_path(line, StrokeStyle{}, 0.1f));
}

TEST(Stroke, Caps) {
    const Path line = *PathBuilder().move_to({10, 50}).line_to({90, 50}).finish();
    const auto butt = stroke_to_path(line, style_of(10, LineJoin::kMiter, LineCap::kButt), 0.1f);
    const auto round = stroke_to_path(line, style_of(10, LineJoin::kMiter, LineCap::kRound), 0.1f);
    const auto square =
        stroke_to_path(line, style_of(10, LineJoin::kMiter, LineCap::kSquare), 0.1f);
    // Along the line, just inside and outside each end.
    for (const auto& s : {butt, round, square}) {
        EXPECT_TRUE(covers(s, {12, 50}));
        EXPECT_TRUE(covers(s, {50, 54}));
        EXPECT_FALSE(covers(s, {50, 56}));
        EXPECT_FALSE(covers(s, {3, 50}));
    }
    EXPECT_FALSE(covers(butt, {8, 50}));
    EXPECT_FALSE(covers(butt, {92, 50}));
    EXPECT_TRUE(covers(round, {6, 50}));
    EXPECT_TRUE(covers(round, {94, 50}));
    EXPECT_TRUE(covers(square, {6, 50}));
    EXPECT_TRUE(covers(square, {94, 50}));
    // The corner of the square cap, 5.3 from the end point: square only.
    EXPECT_TRUE(covers(square, {6.5f, 54}));
    EXPECT_FALSE(covers(round, {6.5f, 54}));
    EXPECT_TRUE(covers(square, {93.5f, 46}));
    EXPECT_FALSE(covers(round, {93.5f, 46}));
}

TEST(Stroke, CapsFollowTheCurveTangentNotTheChord) {
    // A wide stroke of a curve: the butt end must be normal to the analytic tangent (vertical
    // here, the tangent at the end is horizontal), not to the last flattened chord, which would
    // tilt it by h·sin α, far beyond the tolerance.
    const Path arc = *PathBuilder().move_to({0, 100}).quad_to({0, 0}, {100, 0}).finish();
    const auto s = stroke_to_path(arc, style_of(40, LineJoin::kMiter, LineCap::kButt), 0.1f);
    for (float y : {-19.0f, -10.0f, 10.0f, 19.0f}) {
        EXPECT_TRUE(covers(s, {99.8f, y})) << y;
        EXPECT_FALSE(covers(s, {100.2f, y})) << y;
    }
}

TEST(Stroke, ZeroLengthSubpaths) {
    const Path closed_dot = *PathBuilder().move_to({10, 10}).close().finish();
    const Path line_dot = *PathBuilder().move_to({10, 10}).line_to({10, 10}).finish();
    for (const Path& p : {closed_dot, line_dot}) {
        const auto round = stroke_to_path(p, style_of(10, LineJoin::kMiter, LineCap::kRound), 0.1f);
        const auto square =
            stroke_to_path(p, style_of(10, LineJoin::kMiter, LineCap::kSquare), 0.1f);
        EXPECT_FALSE(stroke_to_path(p, style_of(10, LineJoin::kMiter, LineCap::kButt), 0.1f));
        EXPECT_TRUE(covers(round, {10, 14.5f}));
        EXPECT_TRUE(covers(round, {13, 13}));
        EXPECT_FALSE(covers(round, {14, 14}));  // 5.66 from the centre
        // The square is axis-aligned with side w.
        EXPECT_TRUE(covers(square, {14, 14}));
        EXPECT_TRUE(covers(square, {6, 14.5f}));
        EXPECT_FALSE(covers(square, {15.5f, 10}));
        EXPECT_FALSE(covers(square, {10, 4.5f}));
    }
    // A zero-length subpath beside a real one draws its dot; butt draws only the real one.
    const Path both =
        *PathBuilder().move_to({10, 10}).close().move_to({50, 50}).line_to({80, 50}).finish();
    const auto butt = stroke_to_path(both, style_of(10, LineJoin::kMiter, LineCap::kButt), 0.1f);
    EXPECT_FALSE(covers(butt, {10, 10}));
    EXPECT_TRUE(covers(butt, {60, 50}));
}

/// Two segments meeting at (50, 0) with interior angle theta_deg: from (0, 0) along +x, then
/// back towards the left at theta_deg from the first segment.
Path corner(float theta_deg) {
    const float t = theta_deg * std::numbers::pi_v<float> / 180.0f;
    return *PathBuilder()
                .move_to({0, 0})
                .line_to({50, 0})
                .line_to({50 - 40 * std::cos(t), 40 * std::sin(t)})
                .finish();
}

/// The point at distance r from the corner (50, 0) along the outer bisector of corner().
Point outer_point(float theta_deg, float r) {
    const float t = theta_deg * std::numbers::pi_v<float> / 180.0f;
    const Point bisector =
        Point{1.0f + std::cos(t), -std::sin(t)} / length(Point{1.0f + std::cos(t), -std::sin(t)});
    return Point{50, 0} + bisector * r;
}

TEST(Stroke, MiterLimitFollowsOneOverSinHalfAngle) {
    // miter length / width = 1 / sin(θ/2): 9.98 at 11.5°, 10.07 at 11.4°; the limit is 10.
    StrokeStyle style = style_of(2, LineJoin::kMiter, LineCap::kButt);
    style.miter_limit = 10.0f;
    const float h = 1.0f;
    for (float theta : {11.5f, 11.4f}) {
        const float tip = h / std::sin(0.5f * theta * std::numbers::pi_v<float> / 180.0f);
        const auto s = stroke_to_path(corner(theta), style, 0.1f);
        const bool miter = theta > 11.45f;
        EXPECT_EQ(covers(s, outer_point(theta, 0.97f * tip)), miter) << theta;
        // Beyond the tip, never.
        EXPECT_FALSE(covers(s, outer_point(theta, 1.03f * tip))) << theta;
        // The bevel is h·sin(θ/2) from the corner: covered either way just inside it.
        EXPECT_TRUE(covers(
            s, outer_point(theta,
                           0.9f * h * std::sin(0.5f * theta * std::numbers::pi_v<float> / 180.0f))))
            << theta;
    }
}

TEST(Stroke, JoinsAtARightAngle) {
    const Path path = *PathBuilder().move_to({0, 0}).line_to({50, 0}).line_to({50, 50}).finish();
    const auto miter = stroke_to_path(path, style_of(10, LineJoin::kMiter, LineCap::kButt), 0.1f);
    const auto round = stroke_to_path(path, style_of(10, LineJoin::kRound, LineCap::kButt), 0.1f);
    const auto bevel = stroke_to_path(path, style_of(10, LineJoin::kBevel, LineCap::kButt), 0.1f);
    // The outer corner is at (55, -5); the outer bisector points along (1, -1).
    const Point near_tip{54.5f, -4.5f};    // 6.4 from the corner: miter only
    const Point mid{53.39f, -3.39f};       // 4.8 from the corner: miter and round
    const Point near_bevel{52.3f, -2.3f};  // 3.25, inside the bevel at 3.54
    EXPECT_TRUE(covers(miter, near_tip));
    EXPECT_FALSE(covers(round, near_tip));
    EXPECT_FALSE(covers(bevel, near_tip));
    EXPECT_TRUE(covers(miter, mid));
    EXPECT_TRUE(covers(round, mid));
    EXPECT_FALSE(covers(bevel, mid));
    for (const auto& s : {miter, round, bevel}) {
        EXPECT_TRUE(covers(s, near_bevel));
        EXPECT_TRUE(covers(s, {47, 3}));  // the inner corner goes through the pivot
        EXPECT_FALSE(covers(s, {44, 6}));
    }
    // A miter limit below √2 turns the right-angle miter into a bevel.
    StrokeStyle low = style_of(10, LineJoin::kMiter, LineCap::kButt);
    low.miter_limit = 1.4f;
    EXPECT_FALSE(covers(stroke_to_path(path, low, 0.1f), mid));
}

TEST(Stroke, ReversalTurnsOnItself) {
    const Path path = *PathBuilder().move_to({10, 50}).line_to({90, 50}).line_to({50, 50}).finish();
    const auto round = stroke_to_path(path, style_of(10, LineJoin::kRound, LineCap::kButt), 0.1f);
    const auto miter = stroke_to_path(path, style_of(10, LineJoin::kMiter, LineCap::kButt), 0.1f);
    const auto bevel = stroke_to_path(path, style_of(10, LineJoin::kBevel, LineCap::kButt), 0.1f);
    // A 180° turn: the round join is a half disc past the turning point; miter falls back to
    // bevel (its length is infinite), which adds nothing there.
    EXPECT_TRUE(covers(round, {93, 50}));
    EXPECT_TRUE(covers(round, {92, 53}));
    EXPECT_FALSE(covers(miter, {91, 50}));
    EXPECT_FALSE(covers(bevel, {91, 50}));
    for (const auto& s : {round, miter, bevel}) {
        EXPECT_TRUE(covers(s, {70, 53}));
        EXPECT_TRUE(covers(s, {89, 47}));
        EXPECT_FALSE(covers(s, {70, 56}));
        // Winding stays positive where the two halves overlap.
        EXPECT_GT(winding_number(*s, {70, 50.5f}), 0);
    }
}

TEST(Stroke, ClosedSquareJoinsAtTheStartAndHasNoCaps) {
    PathBuilder b;
    b.move_to({10, 10}).line_to({90, 10}).line_to({90, 90}).line_to({10, 90});
    PathBuilder open = b;
    const Path closed = *b.close().finish();
    const Path open_path = *open.line_to({10, 10}).finish();
    const StrokeStyle style = style_of(10, LineJoin::kMiter, LineCap::kButt);
    const auto c = stroke_to_path(closed, style, 0.1f);
    const auto o = stroke_to_path(open_path, style, 0.1f);
    // Every corner of the closed square is mitered, the start corner included.
    for (const Point p : {Point{6, 6}, Point{94, 6}, Point{94, 94}, Point{6, 94}}) {
        EXPECT_TRUE(covers(c, p)) << p.x << ", " << p.y;
    }
    // The open one has butt caps at (10, 10) instead of a join.
    EXPECT_FALSE(covers(o, {6, 6}));
    EXPECT_TRUE(covers(o, {94, 6}));
    // The interior and the outside stay empty; interior corners are covered.
    EXPECT_FALSE(covers(c, {50, 50}));
    EXPECT_FALSE(covers(c, {4, 50}));
    EXPECT_TRUE(covers(c, {14, 14}));
    EXPECT_TRUE(covers(c, {86, 86}));
    EXPECT_FALSE(covers(c, {16, 16}));
}

TEST(Stroke, DashesAreAppliedFirst) {
    const Path line = *PathBuilder().move_to({0, 0}).line_to({100, 0}).finish();
    StrokeStyle style = style_of(4, LineJoin::kMiter, LineCap::kButt);
    style.dashes = {10, 10};
    const auto s = stroke_to_path(line, style, 0.1f);
    EXPECT_TRUE(covers(s, {5, 0}));
    EXPECT_FALSE(covers(s, {15, 0}));
    EXPECT_TRUE(covers(s, {25, 0}));
    // An odd array repeats: {10} is {10, 10}.
    StrokeStyle odd = style;
    odd.dashes = {10};
    EXPECT_EQ(stroke_to_path(line, odd, 0.1f), s);
    // A negative value means solid.
    StrokeStyle solid = style;
    solid.dashes = {10, -1};
    EXPECT_TRUE(covers(stroke_to_path(line, solid, 0.1f), {15, 0}));
    // Zero-length dashes with round caps draw dots.
    StrokeStyle dots = style_of(4, LineJoin::kMiter, LineCap::kRound);
    dots.dashes = {0, 20};
    const auto d = stroke_to_path(line, dots, 0.1f);
    EXPECT_TRUE(covers(d, {20, 1.5f}));
    EXPECT_TRUE(covers(d, {41.5f, 0}));
    EXPECT_FALSE(covers(d, {30, 0}));
}

TEST(Stroke, ZeroLengthDashSquaresFollowThePath) {
    // SVG 2 and Cairo orient a zero-length dash's square cap along the path where it lies;
    // only a zero-length subpath with no direction at all is axis-aligned.
    const Path diagonal = *PathBuilder().move_to({0, 0}).line_to({100, 100}).finish();
    StrokeStyle style = style_of(10, LineJoin::kMiter, LineCap::kSquare);
    style.dashes = {0, 20};
    const auto s = stroke_to_path(diagonal, style, 0.1f);
    const Point dot = Point{1, 1} * (20.0f / std::numbers::sqrt2_v<float>);  // at length 20
    // The square turned by 45° reaches 7.07 along the axes but only 5 along the diagonal.
    EXPECT_TRUE(covers(s, dot + Point{6.5f, 0}));
    EXPECT_TRUE(covers(s, dot + Point{0, -6.5f}));
    // Inside the axis-aligned square, outside the turned one (6.8 and 6.5 from the centre).
    EXPECT_FALSE(covers(s, dot + Point{4.8f, 4.8f}));
    EXPECT_FALSE(covers(s, dot + Point{-4.6f, 4.6f}));
}

TEST(Stroke, OutputIsLinearInTheFlattenedPointCount) {
    PathBuilder b;
    b.move_to({0, 0});
    std::mt19937 rng(3);
    for (int i = 0; i < 1000; ++i) b.line_to(random_point(rng));
    const Path path = *b.finish();
    for (const LineJoin join : {LineJoin::kMiter, LineJoin::kRound, LineJoin::kBevel}) {
        const auto s = stroke_to_path(path, style_of(3, join, LineCap::kRound), 0.1f);
        ASSERT_TRUE(s);
        // A rectangle (4 points) and a join (at most ~10 points at h = 1.5, tolerance 0.1)
        // per segment.
        EXPECT_LT(s->points().size(), 1000u * 16u);
    }
}

/// A random smooth open path: lines and circular arcs (each a cubic of at most 45°) that meet
/// tangentially, every arc's radius at least 2.2 h, the heading kept within ±40° of the x axis.
/// Such a path is the graph of a function with slope below 1 whose curvature radius exceeds
/// h, so no two of its normals of length h cross: the exact stroke covers each point once.
Path random_smooth_path(std::mt19937& rng, float h) {
    constexpr float kMaxHeading = 40.0f * std::numbers::pi_v<float> / 180.0f;
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    Point p{0.0f, 50.0f};
    float heading = (u(rng) - 0.5f) * 0.6f;
    PathBuilder b;
    b.move_to(p);
    const int pieces = 3 + static_cast<int>(rng() % 4);
    for (int i = 0; i < pieces; ++i) {
        const Point t{std::cos(heading), std::sin(heading)};
        if (rng() % 3 == 0) {
            p = p + t * (5.0f + 25.0f * u(rng));
            b.line_to(p);
            continue;
        }
        const float radius = 2.2f * h + 60.0f * u(rng);
        // A turn that keeps the heading within ±40°, at most 45° per cubic.
        const float lo = -kMaxHeading - heading;
        const float hi = kMaxHeading - heading;
        const float turn = std::clamp(lo + (hi - lo) * u(rng), -0.785f, 0.785f);
        if (std::abs(turn) < 0.05f) continue;
        const float side = turn > 0.0f ? 1.0f : -1.0f;  // centre left of the path for a left turn
        const Point centre = p + Point{-t.y, t.x} * (side * radius);
        const float end_heading = heading + turn;
        const Point t3{std::cos(end_heading), std::sin(end_heading)};
        const Point p3 = centre - Point{-t3.y, t3.x} * (side * radius);
        // The standard cubic arc: handles of (4/3) tan(θ/4) r along the end tangents.
        const float k = 4.0f / 3.0f * std::tan(std::abs(turn) / 4.0f) * radius;
        b.cubic_to(p + t * k, p3 - t3 * k, p3);
        p = p3;
        heading = end_heading;
    }
    if (b.current_point() == Point{0.0f, 50.0f}) b.line_to({20.0f, 50.0f});
    return *b.finish();
}

TEST(Stroke, SmoothStrokeWindsExactlyOnce) {
    // The analytic AA mask sums the winding over a pixel and clamps to 1, so winding 2 where
    // pieces overlap darkens the stroke's edge; a single outline must wind exactly once inside
    // a stroke that covers itself once. The union of per-chord pieces fails this on the inner
    // side of every flattened vertex, where neighbouring rectangles overlap.
    std::mt19937 rng(20261214);
    int checked = 0;
    for (int i = 0; i < 24; ++i) {
        const float h = std::uniform_real_distribution<float>(1.0f, 12.0f)(rng);
        const Path path = random_smooth_path(rng, h);
        SCOPED_TRACE(testing::Message() << "path " << i << " half width " << h);
        const auto stroke =
            stroke_to_path(path, style_of(2.0f * h, LineJoin::kRound, LineCap::kRound), kTolerance);
        ASSERT_TRUE(stroke);
        const DenseReference ref(path);
        const Rect area = path.control_bounds().outset(h + 2.0f);
        std::uniform_real_distribution<float> ux(area.left, area.right);
        std::uniform_real_distribution<float> uy(area.top, area.bottom);
        std::uniform_real_distribution<float> unit_interval(0.0f, 1.0f);
        int failures = 0;
        for (int k = 0; k < 300; ++k) {
            Point p{ux(rng), uy(rng)};
            if (k % 2 == 1) {
                // Half the samples inside the stroke near a path point, where overlaps live.
                const Point q =
                    ref.flat.points[static_cast<std::size_t>(rng() % ref.flat.points.size())];
                const float a = 6.2831853f * unit_interval(rng);
                p = q + Point{std::cos(a), std::sin(a)} * (h * unit_interval(rng));
            }
            const float d = ref.distance_to(p);
            // The outline's allowed error (the tolerance) plus float error of the reference.
            if (std::abs(d - h) < kTolerance + 1e-3f) continue;
            ++checked;
            const int w = winding_number(*stroke, p);
            if (w != (d < h ? 1 : 0) && ++failures <= 3) {
                ADD_FAILURE() << "point (" << p.x << ", " << p.y << ") distance " << d
                              << " winding " << w;
            }
        }
        EXPECT_EQ(failures, 0);
    }
    EXPECT_GT(checked, 24 * 200);  // the band must not swallow the samples
}

int contour_count(const Path& path) {
    return static_cast<int>(std::count(path.verbs().begin(), path.verbs().end(), Verb::kMove));
}

TEST(Stroke, OneOutlinePerSubpath) {
    const Path cubic =
        *PathBuilder().move_to({0, 0}).cubic_to({30, 40}, {70, -40}, {100, 0}).finish();
    for (const LineJoin join : {LineJoin::kMiter, LineJoin::kRound, LineJoin::kBevel}) {
        for (const LineCap cap : {LineCap::kButt, LineCap::kRound, LineCap::kSquare}) {
            const auto s = stroke_to_path(cubic, style_of(6, join, cap), kTolerance);
            ASSERT_TRUE(s);
            EXPECT_EQ(contour_count(*s), 1);
        }
    }
    // A closed circle: the outer loop and the inner loop, the hole empty.
    const Path circle = *PathBuilder().add_ellipse({50, 50}, {40, 40}).finish();
    const auto ring = stroke_to_path(circle, style_of(6, LineJoin::kMiter, LineCap::kButt), 0.1f);
    ASSERT_TRUE(ring);
    EXPECT_EQ(contour_count(*ring), 2);
    EXPECT_EQ(winding_number(*ring, {50, 50}), 0);
    EXPECT_EQ(winding_number(*ring, {50, 10}), 1);
    EXPECT_EQ(winding_number(*ring, {88, 50}), 1);
    EXPECT_EQ(winding_number(*ring, {94, 50}), 0);
    // Two subpaths: two outlines; a corner keeps one outline.
    const Path two = *PathBuilder()
                          .move_to({0, 0})
                          .line_to({50, 0})
                          .line_to({50, 50})
                          .move_to({0, 80})
                          .quad_to({50, 120}, {100, 80})
                          .finish();
    const auto s2 = stroke_to_path(two, style_of(4, LineJoin::kMiter, LineCap::kButt), 0.1f);
    ASSERT_TRUE(s2);
    EXPECT_EQ(contour_count(*s2), 2);
}

TEST(Stroke, CircleOutlineIsAboutTwiceTheFlattenedPoints) {
    // One offset point per flattened vertex and side, plus at most a few per curve end where
    // the chords are pulled onto the analytic tangents; the union of pieces used ~8×.
    const Path circle = *PathBuilder().add_ellipse({100, 100}, {80, 80}).finish();
    FlatPath flat;
    ApproximationOptions options;
    options.tolerance_px = 0.75f * kTolerance;  // the stroker's share for curves
    flatten(circle, Transform::identity(), options, flat);
    for (const float width : {2.0f, 10.0f}) {
        const auto s =
            stroke_to_path(circle, style_of(width, LineJoin::kMiter, LineCap::kButt), kTolerance);
        ASSERT_TRUE(s);
        EXPECT_LE(s->points().size(), 2 * flat.points.size() + 24) << width;
        EXPECT_GE(s->points().size(), 2 * flat.points.size()) << width;
    }
}
}  // namespace
}  // namespace vellum
