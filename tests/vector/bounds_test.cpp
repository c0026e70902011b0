// Path bounds: tight bounds from curve extrema against dense sampling; control bounds hold them.

#include <gtest/gtest.h>

#include <random>

#include "vellum/vector/path_builder.h"

namespace vellum {
namespace {

Rect sampled_bounds(const Path& path) {
    Rect r = Rect::empty();
    path.for_each_segment([&](Verb v, std::span<const Point> pts) {
        double X[4] = {}, Y[4] = {};
        for (std::size_t k = 0; k < pts.size(); ++k) {
            X[k] = double{pts[k].x};
            Y[k] = double{pts[k].y};
        }
        constexpr int kSamples = 4096;
        for (int i = 0; i <= kSamples; ++i) {
            const double t = static_cast<double>(i) / kSamples, mt = 1 - t;
            double x = 0, y = 0;
            switch (v) {
                case Verb::kMove:
                case Verb::kClose:
                    x = X[0], y = Y[0];
                    break;
                case Verb::kLine:
                    x = mt * X[0] + t * X[1];
                    y = mt * Y[0] + t * Y[1];
                    break;
                case Verb::kQuad:
                    x = mt * mt * X[0] + 2 * mt * t * X[1] + t * t * X[2];
                    y = mt * mt * Y[0] + 2 * mt * t * Y[1] + t * t * Y[2];
                    break;
                case Verb::kCubic:
                    x = mt * mt * mt * X[0] + 3 * mt * mt * t * X[1] + 3 * mt * t * t * X[2] +
                        t * t * t * X[3];
                    y = mt * mt * mt * Y[0] + 3 * mt * mt * t * Y[1] + 3 * mt * t * t * Y[2] +
                        t * t * t * Y[3];
                    break;
            }
            r = r.joined(Point{static_cast<float>(x), static_cast<float>(y)});
        }
    });
    return r;
}

bool contains_rect(const Rect& outer, const Rect& inner, float eps) {
    return outer.left <= inner.left + eps && outer.top <= inner.top + eps &&
           outer.right >= inner.right - eps && outer.bottom >= inner.bottom - eps;
}

TEST(Bounds, EmptyPath) {
    EXPECT_TRUE(Path().control_bounds().is_empty());
    EXPECT_TRUE(Path().tight_bounds().is_empty());
}

TEST(Bounds, LoneMoveIsAPoint) {
    const auto path = PathBuilder().move_to({3, 4}).close().finish();
    ASSERT_TRUE(path);
    EXPECT_EQ(path->tight_bounds(), Rect::from_ltrb(3, 4, 3, 4));
    EXPECT_FALSE(path->tight_bounds().is_empty());
}

TEST(Bounds, CubicExtremaExample) {
    // Symmetric arch: control points reach y = 100 but the curve peaks at 75.
    const auto path =
        PathBuilder().move_to({0, 0}).cubic_to({0, 100}, {100, 100}, {100, 0}).finish();
    EXPECT_EQ(path->control_bounds(), Rect::from_ltrb(0, 0, 100, 100));
    const Rect t = path->tight_bounds();
    EXPECT_FLOAT_EQ(t.bottom, 75);
    EXPECT_FLOAT_EQ(t.right, 100);
    const auto quad = PathBuilder().move_to({0, 0}).quad_to({50, 100}, {100, 0}).finish();
    EXPECT_FLOAT_EQ(quad->tight_bounds().bottom, 50);
}

TEST(Bounds, TightBoundsMatchDenseSamplingOnRandomCurves) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> c(-100, 100);
    for (int i = 0; i < 1000; ++i) {
        PathBuilder b;
        b.move_to({c(rng), c(rng)});
        if (i % 3 == 0) {
            b.quad_to({c(rng), c(rng)}, {c(rng), c(rng)});
        } else {
            b.cubic_to({c(rng), c(rng)}, {c(rng), c(rng)}, {c(rng), c(rng)});
        }
        if (i % 5 == 0) b.line_to({c(rng), c(rng)});
        const Path path = *b.finish();
        const Rect tight = path.tight_bounds();
        const Rect sampled = sampled_bounds(path);
        // Sampled points lie on the curve, so inside the tight bounds (float slack)...
        EXPECT_TRUE(contains_rect(tight, sampled, 1e-3f)) << "case " << i;
        // ...and 4096 samples come within ~1e-3 of each extremum (the curve is flat there:
        // the gap shrinks with the square of the sample spacing).
        EXPECT_TRUE(contains_rect(sampled, tight, 1e-2f)) << "case " << i;
        EXPECT_TRUE(contains_rect(path.control_bounds(), tight, 0.0f)) << "case " << i;
    }
}

TEST(Bounds, TransformedMapsEveryPoint) {
    const auto path = PathBuilder().add_rect(Rect::from_xywh(0, 0, 10, 5)).finish();
    const Path moved = path->transformed(Transform::translate(1, 2) * Transform::scale(2, 2));
    EXPECT_EQ(moved.control_bounds(), Rect::from_ltrb(1, 2, 21, 12));
    EXPECT_EQ(moved.verbs().size(), path->verbs().size());
}

}  // namespace
}  // namespace vellum
