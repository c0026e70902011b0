// Transform: composition order, inversion, factories and scale measures.

#include "vellum/vector/transform.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace vellum {
namespace {

constexpr double kPi = std::numbers::pi;

void expect_near(Point a, Point b, float eps) {
    EXPECT_NEAR(a.x, b.x, eps);
    EXPECT_NEAR(a.y, b.y, eps);
}

Transform random_transform(std::mt19937& rng) {
    std::uniform_real_distribution<double> d(-3.0, 3.0);
    return {d(rng), d(rng), d(rng), d(rng), d(rng) * 10, d(rng) * 10};
}

TEST(Transform, DefaultIsIdentity) {
    const Transform t;
    EXPECT_TRUE(t.is_identity());
    EXPECT_EQ(t.map({3, 4}), (Point{3, 4}));
    EXPECT_FALSE(Transform::translate(1, 0).is_identity());
}

TEST(Transform, CompositionAppliesRightOperandFirst) {
    // SVG "translate(10) scale(2)": scale first, then translate.
    const Transform t = Transform::translate(10, 0) * Transform::scale(2, 2);
    EXPECT_EQ(t.map({1, 1}), (Point{12, 2}));
    const Transform u = Transform::scale(2, 2) * Transform::translate(10, 0);
    EXPECT_EQ(u.map({1, 1}), (Point{22, 2}));
    Transform v = Transform::translate(10, 0);
    v *= Transform::scale(2, 2);
    EXPECT_EQ(v, t);
}

TEST(Transform, RotateIsClockwiseOnScreen) {
    // rotate(90°) maps the x axis onto the y axis (down on screen), as SVG.
    expect_near(Transform::rotate(kPi / 2).map({1, 0}), {0, 1}, 1e-6f);
    expect_near(Transform::rotate(kPi / 2).map({0, 1}), {-1, 0}, 1e-6f);
    // About a centre: the centre stays, (cx + 1, cy) goes to (cx, cy + 1).
    const Transform r = Transform::rotate(kPi / 2, 5, 7);
    expect_near(r.map({5, 7}), {5, 7}, 1e-5f);
    expect_near(r.map({6, 7}), {5, 8}, 1e-5f);
}

TEST(Transform, Skews) {
    // skewX(45°): x' = x + y.
    expect_near(Transform::skew_x(kPi / 4).map({1, 2}), {3, 2}, 1e-6f);
    // skewY(45°): y' = y + x.
    expect_near(Transform::skew_y(kPi / 4).map({1, 2}), {1, 3}, 1e-6f);
    expect_near(Transform::skew_x(-kPi / 4).map({0, 1}), {-1, 1}, 1e-6f);
}

TEST(Transform, MapVectorIgnoresTranslation) {
    const Transform t = Transform::translate(100, 200) * Transform::scale(2, 3);
    EXPECT_EQ(t.map_vector({1, 1}), (Point{2, 3}));
}

TEST(Transform, MapRectBoundsTheCorners) {
    const Rect r = Rect::from_ltrb(0, 0, 10, 20);
    const Rect m = Transform::rotate(kPi / 2).map_rect(r);
    EXPECT_NEAR(m.left, -20, 1e-5f);
    EXPECT_NEAR(m.right, 0, 1e-5f);
    EXPECT_NEAR(m.top, 0, 1e-5f);
    EXPECT_NEAR(m.bottom, 10, 1e-5f);
    EXPECT_TRUE(Transform::scale(2, 2).map_rect(Rect::empty()).is_empty());
}

TEST(Transform, InverseOfRandomTransformsRoundTrips) {
    std::mt19937 rng(42);
    std::uniform_real_distribution<float> coord(-100, 100);
    int checked = 0;
    for (int i = 0; i < 1000; ++i) {
        const Transform t = random_transform(rng);
        // Nearly singular matrices amplify float rounding; skip them (a separate test covers
        // the singular case).
        if (std::abs(t.determinant()) < 0.1) continue;
        const auto inv = t.inverted();
        ASSERT_TRUE(inv.has_value());
        const Transform id1 = t * *inv;
        const Transform id2 = *inv * t;
        for (const Transform& id : {id1, id2}) {
            EXPECT_NEAR(id.a(), 1, 1e-9);
            EXPECT_NEAR(id.b(), 0, 1e-9);
            EXPECT_NEAR(id.c(), 0, 1e-9);
            EXPECT_NEAR(id.d(), 1, 1e-9);
            EXPECT_NEAR(id.e(), 0, 1e-8);
            EXPECT_NEAR(id.f(), 0, 1e-8);
        }
        const Point p{coord(rng), coord(rng)};
        // Float storage of the mapped point: relative error ~1e-7 of values up to ~1e3.
        expect_near(inv->map(t.map(p)), p, 2e-3f);
        ++checked;
    }
    EXPECT_GT(checked, 800);
}

TEST(Transform, CompositionIsAssociative) {
    std::mt19937 rng(7);
    for (int i = 0; i < 1000; ++i) {
        const Transform a = random_transform(rng), b = random_transform(rng),
                        c = random_transform(rng);
        const Transform l = (a * b) * c, r = a * (b * c);
        EXPECT_NEAR(l.a(), r.a(), 1e-9);
        EXPECT_NEAR(l.d(), r.d(), 1e-9);
        EXPECT_NEAR(l.e(), r.e(), 1e-8);
        EXPECT_NEAR(l.f(), r.f(), 1e-8);
    }
}

TEST(Transform, SingularOrNonFiniteHasNoInverse) {
    EXPECT_FALSE(Transform::scale(0, 1).inverted().has_value());
    EXPECT_FALSE(Transform(1, 2, 2, 4, 0, 0).inverted().has_value());  // rank 1
    EXPECT_FALSE(Transform(NAN, 0, 0, 1, 0, 0).inverted().has_value());
    EXPECT_FALSE(Transform(1, 0, 0, 1, INFINITY, 0).inverted().has_value());
    // A tiny determinant whose reciprocal overflows.
    EXPECT_FALSE(Transform(1e-200, 0, 0, 1e-200, 0, 0).inverted().has_value());
    EXPECT_FALSE(Transform(1, 0, 0, 1, NAN, 0).is_finite());
    EXPECT_TRUE(Transform::rotate(1.0).is_finite());
}

TEST(Transform, ScaleMeasures) {
    EXPECT_DOUBLE_EQ(Transform::scale(3, 2).max_scale(), 3);
    EXPECT_DOUBLE_EQ(Transform::scale(-3, 2).max_scale(), 3);
    EXPECT_DOUBLE_EQ(Transform::scale(3, 2).mean_scale(), std::sqrt(6.0));
    EXPECT_NEAR((Transform::rotate(0.7) * Transform::scale(5, 1)).max_scale(), 5, 1e-12);
    EXPECT_NEAR((Transform::scale(1, 4) * Transform::rotate(0.3)).max_scale(), 4, 1e-12);
    // Shear: the largest singular value of [1 1; 0 1] is the golden ratio.
    EXPECT_NEAR(Transform::skew_x(kPi / 4).max_scale(), std::numbers::phi, 1e-12);
    // max_scale is a bound: no unit vector stretches further, and some vector reaches it.
    std::mt19937 rng(3);
    for (int i = 0; i < 200; ++i) {
        const Transform t = random_transform(rng);
        double longest = 0;
        for (int k = 0; k < 720; ++k) {
            const double a = k * kPi / 360;
            const Point v =
                t.map_vector({static_cast<float>(std::cos(a)), static_cast<float>(std::sin(a))});
            longest = std::max(longest, double{length(v)});
        }
        EXPECT_LE(longest, t.max_scale() * (1 + 1e-5));
        EXPECT_GE(longest, t.max_scale() * (1 - 1e-4));  // 0.25° sampling
    }
}

}  // namespace
}  // namespace vellum
