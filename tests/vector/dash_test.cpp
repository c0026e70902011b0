// Dasher tests: normalisation, on-lengths adding up over random paths and patterns (a seeded
// property against an independent count of the pattern), offset wrapping, closed-subpath
// continuity, zero-length dashes and true curve lengths.

#include "vellum/vector/dash.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <vector>

#include "vellum/vector/flatten.h"
#include "vellum/vector/path_builder.h"

namespace vellum {
namespace {

/// The length of a path, flattened far below any tolerance used here (open contours are not
/// closed; closed ones count their closing segment).
double dense_length(const Path& path) {
    ApproximationOptions options;
    options.tolerance_px = 1e-4f;
    FlatPath flat;
    flatten(path, Transform::identity(), options, flat);
    double total = 0.0;
    for (const Contour& c : flat.contours) {
        for (std::uint32_t i = c.begin; i + 1 < c.end; ++i) {
            total += static_cast<double>(distance(flat.points[i], flat.points[i + 1]));
        }
        if (c.closed && c.end - c.begin > 1) {
            total += static_cast<double>(distance(flat.points[c.end - 1], flat.points[c.begin]));
        }
    }
    return total;
}

/// How much of [0, length] a normalised pattern starting `offset` into its period covers,
/// counted independently of the dasher: whole periods times the on-share, plus the rest.
double expected_on_length(const std::vector<float>& dashes, double offset, double length) {
    double period = 0.0;
    double on_per_period = 0.0;
    for (std::size_t i = 0; i < dashes.size(); ++i) {
        period += static_cast<double>(dashes[i]);
        if (i % 2 == 0) on_per_period += static_cast<double>(dashes[i]);
    }
    // The on-measure of the periodic pattern over [0, x) from the period's start.
    const auto on_until = [&](double x) {
        const double whole = std::floor(x / period);
        double rest = x - whole * period;
        double on = whole * on_per_period;
        for (std::size_t i = 0; i < dashes.size() && rest > 0.0; ++i) {
            const double d = std::min(rest, static_cast<double>(dashes[i]));
            if (i % 2 == 0) on += d;
            rest -= d;
        }
        return on;
    };
    return on_until(offset + length) - on_until(offset);
}

std::size_t count_verbs(const Path& p, Verb v) {
    std::size_t n = 0;
    for (const Verb x : p.verbs()) n += x == v ? 1 : 0;
    return n;
}

Point random_point(std::mt19937& rng) {
    std::uniform_real_distribution<float> u(0.0f, 100.0f);
    return {u(rng), u(rng)};
}

TEST(NormalizeDashes, SvgRules) {
    EXPECT_TRUE(normalize_dashes({}).empty());
    const std::vector<float> one = {5};
    EXPECT_EQ(normalize_dashes(one), (std::vector<float>{5, 5}));
    const std::vector<float> three = {1, 2, 3};
    EXPECT_EQ(normalize_dashes(three), (std::vector<float>{1, 2, 3, 1, 2, 3}));
    const std::vector<float> two = {1, 2};
    EXPECT_EQ(normalize_dashes(two), two);
    const std::vector<float> negative = {1, -1};
    EXPECT_TRUE(normalize_dashes(negative).empty());
    const std::vector<float> zeros = {0, 0, 0};
    EXPECT_TRUE(normalize_dashes(zeros).empty());
    const std::vector<float> nan = {1, std::nanf("")};
    EXPECT_TRUE(normalize_dashes(nan).empty());
    const std::vector<float> zero_on = {0, 4};
    EXPECT_EQ(normalize_dashes(zero_on), zero_on);
}

TEST(Dash, OnLengthsAddUpOnRandomPathsAndPatterns) {
    std::mt19937 rng(4242);
    std::uniform_real_distribution<float> dash_len(0.0f, 15.0f);
    for (int i = 0; i < 60; ++i) {
        PathBuilder b;
        b.move_to(random_point(rng));
        const int segments = 1 + static_cast<int>(rng() % 4);
        for (int k = 0; k < segments; ++k) {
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
        const Path path = *b.finish();
        std::vector<float> raw(1 + rng() % 4);
        for (float& d : raw) d = dash_len(rng);
        raw[0] += 0.5f;  // keep the period positive
        const std::vector<float> dashes = normalize_dashes(raw);
        ASSERT_FALSE(dashes.empty());
        const float offset = std::uniform_real_distribution<float>(-50.0f, 50.0f)(rng);
        double period = 0.0;
        for (const float d : dashes) period += static_cast<double>(d);
        double wrapped = std::fmod(static_cast<double>(offset), period);
        if (wrapped < 0.0) wrapped += period;

        const double total = dense_length(path);
        const double expected = expected_on_length(dashes, wrapped, total);
        const std::optional<Path> dashed = dash_path(path, dashes, offset, 0.01f);
        const double got = dashed ? dense_length(*dashed) : 0.0;
        // The arc-length cut points are accurate to ~1e-5 each; the dense flattening of both
        // sides loses ~1e-4 per curve. 1e-3 per dash plus 1e-4 of the length covers both.
        const double dashes_cut =
            std::ceil(total / period + 1.0) * static_cast<double>(dashes.size());
        EXPECT_NEAR(got, expected, 1e-3 * dashes_cut + 1e-4 * total)
            << "path " << i << " total " << total << " period " << period;
    }
}

TEST(Dash, OffsetsWrapIntoThePeriod) {
    const Path path = *PathBuilder()
                           .move_to({0, 0})
                           .line_to({60, 0})
                           .cubic_to({80, 0}, {90, 30}, {60, 50})
                           .finish();
    const std::vector<float> dashes = {6, 4};  // period 10
    const std::optional<Path> base = dash_path(path, dashes, 7.0f, 0.01f);
    ASSERT_TRUE(base);
    EXPECT_EQ(dash_path(path, dashes, -3.0f, 0.01f), base);
    EXPECT_EQ(dash_path(path, dashes, 17.0f, 0.01f), base);
    EXPECT_EQ(dash_path(path, dashes, 1007.0f, 0.01f), base);
    EXPECT_EQ(dash_path(path, dashes, -993.0f, 0.01f), base);
    EXPECT_NE(dash_path(path, dashes, 2.0f, 0.01f), base);
}

TEST(Dash, OffsetSkipsWholeDashes) {
    const Path line = *PathBuilder().move_to({0, 0}).line_to({100, 0}).finish();
    const std::vector<float> dashes = {5, 5};
    // An offset equal to the first dash starts with the gap: dashes at [5, 10], [15, 20], ...
    const std::optional<Path> d = dash_path(line, dashes, 5.0f, 0.01f);
    ASSERT_TRUE(d);
    EXPECT_EQ(count_verbs(*d, Verb::kMove), 10u);
    EXPECT_EQ(d->points()[0], (Point{5, 0}));
    EXPECT_EQ(d->points()[1], (Point{10, 0}));
    // Offset 2.5: first dash is [0, 2.5].
    const std::optional<Path> e = dash_path(line, dashes, 2.5f, 0.01f);
    ASSERT_TRUE(e);
    EXPECT_EQ(e->points()[0], (Point{0, 0}));
    EXPECT_EQ(e->points()[1], (Point{2.5f, 0}));
}

TEST(Dash, OddArraysRepeat) {
    const Path line = *PathBuilder().move_to({0, 0}).line_to({100, 0}).finish();
    const std::vector<float> odd = {4, 3, 3};  // means {4, 3, 3, 4, 3, 3}
    const std::vector<float> norm = normalize_dashes(odd);
    const std::optional<Path> d = dash_path(line, norm, 0.0f, 0.01f);
    ASSERT_TRUE(d);
    // On: [0,4], [7,10], [14,17], [20,24], ...: the gap after the second dash is the
    // repeated 4.
    EXPECT_EQ(d->points()[2], (Point{7, 0}));
    EXPECT_EQ(d->points()[3], (Point{10, 0}));
    EXPECT_EQ(d->points()[4], (Point{14, 0}));
    EXPECT_EQ(d->points()[5], (Point{17, 0}));
    EXPECT_EQ(d->points()[6], (Point{20, 0}));
    EXPECT_EQ(d->points()[7], (Point{24, 0}));
    // Un-normalised input is normalised rather than misread.
    EXPECT_EQ(dash_path(line, odd, 0.0f, 0.01f), d);
}

TEST(Dash, PatternRestartsAtEverySubpath) {
    const Path two =
        *PathBuilder().move_to({0, 0}).line_to({13, 0}).move_to({0, 10}).line_to({13, 10}).finish();
    const std::vector<float> dashes = {5, 5};
    const std::optional<Path> d = dash_path(two, dashes, 0.0f, 0.01f);
    ASSERT_TRUE(d);
    // Each subpath: [0, 5] and [10, 13].
    ASSERT_EQ(count_verbs(*d, Verb::kMove), 4u);
    EXPECT_EQ(d->points()[4], (Point{0, 10}));
    EXPECT_EQ(d->points()[5], (Point{5, 10}));
}

Path square(bool closed) {
    PathBuilder b;
    b.move_to({0, 0}).line_to({10, 0}).line_to({10, 10}).line_to({0, 10});
    if (closed) {
        b.close();
    } else {
        b.line_to({0, 0});
    }
    return *b.finish();
}

TEST(Dash, ClosedSubpathDashContinuesOverTheClosingCorner) {
    // Perimeter 40, pattern {12, 6}: on [0,12], [18,30], [36,48 → 40]. Closed, the last dash
    // runs over the start corner into the first: 2 subpaths; open, 3.
    const std::vector<float> dashes = {12, 6};
    const std::optional<Path> closed = dash_path(square(true), dashes, 0.0f, 0.01f);
    const std::optional<Path> open = dash_path(square(false), dashes, 0.0f, 0.01f);
    ASSERT_TRUE(closed && open);
    EXPECT_EQ(count_verbs(*closed, Verb::kMove), 2u);
    EXPECT_EQ(count_verbs(*open, Verb::kMove), 3u);
    EXPECT_EQ(count_verbs(*closed, Verb::kClose), 0u);
    // The merged dash goes from (0, 4) (position 36) through the start corner (0, 0), as an
    // interior vertex, on to (10, 2).
    bool passes_corner = false;
    const auto pts = closed->points();
    for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
        if (pts[i] == Point{0, 0} && pts[i - 1] == Point{0, 4} && pts[i + 1] == Point{10, 0}) {
            passes_corner = true;
        }
    }
    EXPECT_TRUE(passes_corner);
    EXPECT_NEAR(dense_length(*closed), 12.0 + 12.0 + 4.0, 1e-4);
}

TEST(Dash, ClosedSubpathThatIsOneDashStaysClosed) {
    const std::vector<float> dashes = {50, 10};
    const std::optional<Path> d = dash_path(square(true), dashes, 0.0f, 0.01f);
    ASSERT_TRUE(d);
    EXPECT_EQ(count_verbs(*d, Verb::kMove), 1u);
    EXPECT_EQ(count_verbs(*d, Verb::kClose), 1u);
    // Off at the start: no merge, and no closing.
    const std::optional<Path> off = dash_path(square(true), dashes, 55.0f, 0.01f);
    ASSERT_TRUE(off);
    EXPECT_EQ(count_verbs(*off, Verb::kClose), 0u);
    EXPECT_EQ(off->points()[0], (Point{5, 0}));
}

TEST(Dash, ZeroLengthDashesBecomeZeroLengthSubpaths) {
    const Path line = *PathBuilder().move_to({0, 0}).line_to({100, 0}).finish();
    const std::vector<float> dashes = {0, 10};
    const std::optional<Path> d = dash_path(line, dashes, 0.0f, 0.01f);
    ASSERT_TRUE(d);
    // Dots at 0, 10, ..., 100.
    EXPECT_EQ(count_verbs(*d, Verb::kMove), 11u);
    const auto pts = d->points();
    ASSERT_EQ(pts.size(), 22u);
    for (std::size_t i = 0; i < 11; ++i) {
        EXPECT_EQ(pts[2 * i], pts[2 * i + 1]);
        EXPECT_FLOAT_EQ(pts[2 * i].x, 10.0f * static_cast<float>(i));
    }
}

TEST(Dash, ZeroLengthSubpathKeepsItsDotWhenOn) {
    const Path dot = *PathBuilder().move_to({5, 5}).close().finish();
    const std::vector<float> dashes = {3, 3};
    EXPECT_TRUE(dash_path(dot, dashes, 0.0f, 0.01f));
    EXPECT_FALSE(dash_path(dot, dashes, 4.0f, 0.01f));
}

TEST(Dash, CurvesAreCutAtTheirTrueArcLength) {
    // A circle of radius 50 made of four cubics: the dashes follow 2πr (to the cubics' 2.7e-4
    // radial error, so 0.1 on the perimeter), not the control polygon.
    const float r = 50.0f;
    const Path circle = *PathBuilder().add_ellipse({100, 100}, {r, r}).finish();
    const std::vector<float> dashes = {10, 5};
    const std::optional<Path> d = dash_path(circle, dashes, 0.0f, 0.01f);
    ASSERT_TRUE(d);
    const double perimeter = 2.0 * std::numbers::pi * static_cast<double>(r);
    const double expected = expected_on_length(dashes, 0.0, perimeter);
    EXPECT_NEAR(dense_length(*d), expected, 0.1);
    // Against the cubics' own length the agreement is far tighter.
    EXPECT_NEAR(dense_length(*d), expected_on_length(dashes, 0.0, dense_length(circle)), 2e-3);
    // Dashes stay curves.
    EXPECT_GT(count_verbs(*d, Verb::kCubic), 0u);
    EXPECT_EQ(count_verbs(*d, Verb::kLine), 0u);

    // Half of a quadratic by arc length ends where half the dense length is reached.
    const Path quad = *PathBuilder().move_to({0, 0}).quad_to({100, 0}, {100, 100}).finish();
    const double half = 0.5 * dense_length(quad);
    const std::vector<float> one = {static_cast<float>(half), 1000.0f};
    const std::optional<Path> h = dash_path(quad, one, 0.0f, 0.01f);
    ASSERT_TRUE(h);
    EXPECT_NEAR(dense_length(*h), half, 1e-3);
    // By symmetry of this quad the midpoint by length is its middle (t = 0.5): (75, 25).
    EXPECT_NEAR(h->points().back().x, 75.0f, 1e-3f);
    EXPECT_NEAR(h->points().back().y, 25.0f, 1e-3f);
}

TEST(Dash, PatternsFarFinerThanThePathStaySolid) {
    // 1e7 dashes would be needed: past the 1e6 limit the path is returned undashed.
    const Path line = *PathBuilder().move_to({0, 0}).line_to({1e6f, 0}).finish();
    const std::vector<float> dashes = {0.1f, 0.1f};
    EXPECT_EQ(dash_path(line, dashes, 0.0f, 0.1f), line);
    // A coarser pattern on the same line is dashed.
    const std::vector<float> coarse = {100.0f, 100.0f};
    const std::optional<Path> d = dash_path(line, coarse, 0.0f, 0.1f);
    ASSERT_TRUE(d);
    EXPECT_EQ(count_verbs(*d, Verb::kMove), 5000u);
}

TEST(Dash, NothingOn) {
    const Path line = *PathBuilder().move_to({0, 0}).line_to({4, 0}).finish();
    const std::vector<float> dashes = {5, 5};
    EXPECT_FALSE(dash_path(line, dashes, 5.0f, 0.01f));  // [0, 4] is in the gap
    EXPECT_FALSE(dash_path(Path(), dashes, 0.0f, 0.01f));
}

}  // namespace
}  // namespace vellum
