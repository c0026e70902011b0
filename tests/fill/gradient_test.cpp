// The ramp maths: SVG's stop rules, the spread functions and the two-point conical cases. The
// expected values are worked out by hand from the definitions in the comments, not from the
// code's output.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "vellum/fill/gradient.h"

namespace vellum {
namespace {

// Float maths on small exact inputs: 1e-5 absorbs float rounding, far below a visible step.
constexpr float kEps = 1e-5f;

constexpr Color kRed{1, 0, 0, 1};
constexpr Color kGreen{0, 1, 0, 1};
constexpr Color kBlue{0, 0, 1, 1};

void expect_premul(PremulColor got, PremulColor want) {
    EXPECT_NEAR(got.r, want.r, kEps);
    EXPECT_NEAR(got.g, want.g, kEps);
    EXPECT_NEAR(got.b, want.b, kEps);
    EXPECT_NEAR(got.a, want.a, kEps);
}

TEST(NormalizeStops, ClampsAndNeverDecreases) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    std::vector<ColorStop> in{
        {0.5f, kRed}, {0.2f, kGreen}, {nan, kBlue}, {1.5f, kRed}, {-1.0f, kGreen}};
    std::vector<ColorStop> out = normalize_stops(in);
    ASSERT_EQ(out.size(), 5u);
    // 0.5; 0.2 raised to 0.5; NaN → 0 then raised to 0.5; 1.5 clamped to 1; −1 → 0 raised to 1.
    EXPECT_EQ(out[0].offset, 0.5f);
    EXPECT_EQ(out[1].offset, 0.5f);
    EXPECT_EQ(out[2].offset, 0.5f);
    EXPECT_EQ(out[3].offset, 1.0f);
    EXPECT_EQ(out[4].offset, 1.0f);
    // Order is kept (colours follow their stops).
    EXPECT_EQ(out[1].color, kGreen);
    EXPECT_EQ(out[2].color, kBlue);
}

TEST(NormalizeStops, ClampsColoursAndKeepsEmpty) {
    EXPECT_TRUE(normalize_stops({}).empty());
    std::vector<ColorStop> in{{0.0f, Color{1.5f, -0.5f, 0.25f, 2.0f}}};
    std::vector<ColorStop> out = normalize_stops(in);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0].color, (Color{1.0f, 0.0f, 0.25f, 1.0f}));
}

constexpr ColorInterpolation kPremul = ColorInterpolation::kPremultiplied;
constexpr ColorInterpolation kStraight = ColorInterpolation::kStraight;

TEST(SampleRamp, InterpolatesPremultiplied) {
    // Opaque red to fully transparent blue: premultiplied, the midpoint is red at half alpha
    // (0.5, 0, 0, 0.5); a straight interpolation would tint it purple (0.25, 0, 0.25, 0.5).
    std::vector<ColorStop> stops{{0.0f, kRed}, {1.0f, Color{0, 0, 1, 0}}};
    expect_premul(sample_ramp(stops, 0.5f, kPremul), {0.5f, 0.0f, 0.0f, 0.5f});
    expect_premul(sample_ramp(stops, 0.25f, kPremul), {0.75f, 0.0f, 0.0f, 0.75f});
}

TEST(SampleRamp, InterpolatesStraight) {
    // Transparent white (1, 1, 1, 0) → opaque black at t = 0.5. Straight: the mix of the
    // straight colours is (0.5, 0.5, 0.5, 0.5), premultiplied (0.25, 0.25, 0.25, 0.5): grey,
    // as browsers draw SVG's masks. Premultiplied: (0, 0, 0, 0) and (0, 0, 0, 1) mix to
    // (0, 0, 0, 0.5), black at half alpha.
    std::vector<ColorStop> stops{{0.0f, Color{1, 1, 1, 0}}, {1.0f, Color{0, 0, 0, 1}}};
    expect_premul(sample_ramp(stops, 0.5f, kStraight), {0.25f, 0.25f, 0.25f, 0.5f});
    expect_premul(sample_ramp(stops, 0.5f, kPremul), {0.0f, 0.0f, 0.0f, 0.5f});
    // t = 0.25: straight (0.75, 0.75, 0.75, 0.25) → premultiplied 0.1875 a channel.
    expect_premul(sample_ramp(stops, 0.25f, kStraight), {0.1875f, 0.1875f, 0.1875f, 0.25f});
    // The ends are the stops themselves under both rules.
    expect_premul(sample_ramp(stops, 0.0f, kStraight), {0, 0, 0, 0});
    expect_premul(sample_ramp(stops, 1.0f, kStraight), {0, 0, 0, 1});
    // Equal alphas: the two rules agree (red → green at half alpha, midpoint (0.25, 0.25, 0,
    // 0.5) premultiplied).
    std::vector<ColorStop> half{{0.0f, Color{1, 0, 0, 0.5f}}, {1.0f, Color{0, 1, 0, 0.5f}}};
    expect_premul(sample_ramp(half, 0.5f, kStraight), {0.25f, 0.25f, 0.0f, 0.5f});
    expect_premul(sample_ramp(half, 0.5f, kPremul), {0.25f, 0.25f, 0.0f, 0.5f});
}

TEST(SampleRamp, EndsAndClamping) {
    std::vector<ColorStop> stops{{0.2f, kRed}, {0.8f, kGreen}};
    for (ColorInterpolation ci : {kPremul, kStraight}) {
        expect_premul(sample_ramp(stops, 0.1f, ci), {1, 0, 0, 1});  // before the first stop
        expect_premul(sample_ramp(stops, 0.9f, ci), {0, 1, 0, 1});  // after the last
        expect_premul(sample_ramp(stops, 0.5f, ci), {0.5f, 0.5f, 0, 1});
        expect_premul(sample_ramp(stops, -3.0f, ci), {1, 0, 0, 1});  // padded
        expect_premul(sample_ramp(stops, 7.0f, ci), {0, 1, 0, 1});
        expect_premul(sample_ramp(stops, std::numeric_limits<float>::quiet_NaN(), ci),
                      {1, 0, 0, 1});
        expect_premul(sample_ramp({}, 0.5f, ci), {0, 0, 0, 0});
    }
}

TEST(SampleRamp, EqualOffsetsMakeAHardStep) {
    std::vector<ColorStop> stops{{0.0f, kRed}, {0.5f, kRed}, {0.5f, kBlue}, {1.0f, kBlue}};
    expect_premul(sample_ramp(stops, 0.49f, kPremul), {1, 0, 0, 1});
    // At the shared offset the last stop there (the right-hand side) wins.
    expect_premul(sample_ramp(stops, 0.5f, kPremul), {0, 0, 1, 1});
    expect_premul(sample_ramp(stops, 0.51f, kPremul), {0, 0, 1, 1});
    // Three stops at 0: t = 0 takes the last of them.
    std::vector<ColorStop> front{{0.0f, kRed}, {0.0f, kGreen}, {0.0f, kBlue}, {1.0f, kBlue}};
    expect_premul(sample_ramp(front, 0.0f, kPremul), {0, 0, 1, 1});
}

TEST(SampleRamp, PadBeforeEqualOffsetsTakesTheFirst) {
    // Before the first offset the first stop continues, even when several share offset 0 (the
    // GL shader, Cairo and resvg agree); t = 0 itself is the shared offset: the last of them.
    std::vector<ColorStop> front{{0.0f, kRed}, {0.0f, kGreen}, {1.0f, kBlue}};
    expect_premul(sample_ramp(front, apply_spread(-0.25f, Spread::kPad), kPremul), {1, 0, 0, 1});
    expect_premul(sample_ramp(front, -1e-6f, kStraight), {1, 0, 0, 1});
    expect_premul(sample_ramp(front, 0.0f, kPremul), {0, 1, 0, 1});
    // Past the last offset, the last of several sharing offset 1.
    std::vector<ColorStop> back{{0.0f, kRed}, {1.0f, kGreen}, {1.0f, kBlue}};
    expect_premul(sample_ramp(back, apply_spread(1.5f, Spread::kPad), kPremul), {0, 0, 1, 1});
    expect_premul(sample_ramp(back, 1.0f, kPremul), {0, 0, 1, 1});
    // An infinite t pads under repeat too: −∞ runs to the first stop.
    const float inf = std::numeric_limits<float>::infinity();
    expect_premul(sample_ramp(front, apply_spread(-inf, Spread::kRepeat), kPremul), {1, 0, 0, 1});
}

struct SpreadCase {
    float t, pad, repeat, reflect;
};

TEST(ApplySpread, PadRepeatReflect) {
    // pad: t itself (sample_ramp pads); repeat: t − ⌊t⌋; reflect: 1 − |t mod 2 − 1| (a
    // triangle wave, 0 at even t).
    const SpreadCase cases[] = {
        {-1.25f, -1.25f, 0.75f, 0.75f}, {-0.5f, -0.5f, 0.5f, 0.5f}, {0.0f, 0.0f, 0.0f, 0.0f},
        {0.3f, 0.3f, 0.3f, 0.3f},       {1.0f, 1.0f, 0.0f, 1.0f},   {1.7f, 1.7f, 0.7f, 0.3f},
        {2.5f, 2.5f, 0.5f, 0.5f},
    };
    for (const SpreadCase& c : cases) {
        SCOPED_TRACE(c.t);
        EXPECT_NEAR(apply_spread(c.t, Spread::kPad), c.pad, kEps);
        EXPECT_NEAR(apply_spread(c.t, Spread::kRepeat), c.repeat, kEps);
        EXPECT_NEAR(apply_spread(c.t, Spread::kReflect), c.reflect, kEps);
    }
}

TEST(ApplySpread, NanAndInfinity) {
    EXPECT_TRUE(std::isnan(apply_spread(std::nanf(""), Spread::kRepeat)));
    const float inf = std::numeric_limits<float>::infinity();
    // No repeat phase at infinity: kept, for sample_ramp to pad towards that end.
    EXPECT_EQ(apply_spread(inf, Spread::kRepeat), inf);
    EXPECT_EQ(apply_spread(-inf, Spread::kReflect), -inf);
}

TEST(LinearT, Projection) {
    LinearGradient g;
    g.start = {0, 0};
    g.end = {10, 0};
    EXPECT_NEAR(*gradient_t(g, {5, 3}), 0.5f, kEps);
    EXPECT_NEAR(*gradient_t(g, {-5, 0}), -0.5f, kEps);
    g.end = {10, 10};
    EXPECT_NEAR(*gradient_t(g, {10, 0}), 0.5f, kEps);  // (10,0)·(10,10) / 200
    g.end = g.start;                                   // zero length: the last stop (t = 1)
    EXPECT_EQ(*gradient_t(g, {3, 4}), 1.0f);
}

RadialGradient radial(Point c, float r, Point f, float fr) {
    RadialGradient g;
    g.center = c;
    g.radius = r;
    g.focal = f;
    g.focal_radius = fr;
    return g;
}

TEST(RadialT, FocalAtCentre) {
    RadialGradient g = radial({0, 0}, 10, {0, 0}, 0);
    EXPECT_NEAR(*gradient_t(g, {5, 0}), 0.5f, kEps);
    EXPECT_NEAR(*gradient_t(g, {0, -20}), 2.0f, kEps);
    EXPECT_NEAR(*gradient_t(g, {0, 0}), 0.0f, kEps);
}

TEST(RadialT, FocalInside) {
    // Circle t: centre (5 − 5t, 0), radius 10t: leftmost point 5 − 15t, rightmost 5 + 5t.
    RadialGradient g = radial({0, 0}, 10, {5, 0}, 0);
    EXPECT_NEAR(*gradient_t(g, {5, 0}), 0.0f, kEps);
    EXPECT_NEAR(*gradient_t(g, {-2.5f, 0}), 0.5f, kEps);
    EXPECT_NEAR(*gradient_t(g, {7.5f, 0}), 0.5f, kEps);
    EXPECT_NEAR(*gradient_t(g, {-10, 0}), 1.0f, kEps);
    EXPECT_NEAR(*gradient_t(g, {0, 10}), 1.0f, kEps);  // on the end circle
}

TEST(RadialT, FocalOnTheEndCircle) {
    // Circle t: centre (10 − 10t, 0), radius 10t; all touch at (10, 0), so the half-plane
    // x > 10 is reached by none (SVG 2 keeps the focal point there; nothing is drawn).
    RadialGradient g = radial({0, 0}, 10, {10, 0}, 0);
    EXPECT_NEAR(*gradient_t(g, {0, 0}), 0.5f, kEps);
    EXPECT_NEAR(*gradient_t(g, {-10, 0}), 1.0f, kEps);
    EXPECT_NEAR(*gradient_t(g, {-30, 0}), 2.0f, kEps);
    EXPECT_FALSE(gradient_t(g, {15, 0}).has_value());
    EXPECT_FALSE(gradient_t(g, {12, 5}).has_value());
}

TEST(RadialT, FocalOutsideIsACone) {
    // Circle t: centre (20 − 20t, 0), radius 10t: a cone with its apex at (20, 0) and half
    // angle asin(10/20) = 30°, opening towards −x.
    RadialGradient g = radial({0, 0}, 10, {20, 0}, 0);
    // (0,0): |20 − 20t| = 10t at t = 2/3 and t = 2; the larger wins.
    EXPECT_NEAR(*gradient_t(g, {0, 0}), 2.0f, kEps);
    // (−10,0): |20t − 30| = 10t at t = 1 and t = 3.
    EXPECT_NEAR(*gradient_t(g, {-10, 0}), 3.0f, kEps);
    // (0,5): 300t² − 800t + 425 = 0, t = (800 + √130000) / 600.
    EXPECT_NEAR(*gradient_t(g, {0, 5}), (800.0f + std::sqrt(130000.0f)) / 600.0f, 1e-4f);
    // Outside the cone: (0,15) is 36.9° off the axis seen from the apex; (30,0) is behind it.
    EXPECT_FALSE(gradient_t(g, {0, 15}).has_value());
    EXPECT_FALSE(gradient_t(g, {30, 0}).has_value());
}

TEST(RadialT, FocalRadius) {
    // Concentric, focal radius 5: R(t) = 5 + 5t, so t = (d − 5) / 5, down to t = −1 at the
    // centre where R = 0 (Canvas allows t < 0 while R ≥ 0).
    RadialGradient g = radial({0, 0}, 10, {0, 0}, 5);
    EXPECT_NEAR(*gradient_t(g, {7.5f, 0}), 0.5f, kEps);
    EXPECT_NEAR(*gradient_t(g, {0, 2.5f}), -0.5f, kEps);
    EXPECT_NEAR(*gradient_t(g, {0, 0}), -1.0f, kEps);
    EXPECT_NEAR(*gradient_t(g, {0, 10}), 1.0f, kEps);
    // Offset focal circle: centre (2 − 2t, 0), radius 2 + 8t: rightmost 4 + 6t, leftmost −10t.
    RadialGradient h = radial({0, 0}, 10, {2, 0}, 2);
    EXPECT_NEAR(*gradient_t(h, {10, 0}), 1.0f, kEps);
    EXPECT_NEAR(*gradient_t(h, {-5, 0}), 0.5f, kEps);
    EXPECT_NEAR(*gradient_t(h, {7, 0}), 0.5f, kEps);
}

TEST(RadialT, ZeroRadiusIsTheLastStop) {
    RadialGradient g = radial({0, 0}, 0, {0, 0}, 0);
    EXPECT_EQ(*gradient_t(g, {3, 3}), 1.0f);
}

SweepGradient sweep(float start, float end) {
    SweepGradient g;
    g.center = {0, 0};
    g.start_angle_deg = start;
    g.end_angle_deg = end;
    return g;
}

TEST(SweepT, QuadrantsClockwiseOnScreen) {
    SweepGradient g = sweep(0, 360);
    EXPECT_NEAR(*gradient_t(g, {1, 0}), 0.0f, kEps);
    EXPECT_NEAR(*gradient_t(g, {0, 1}), 0.25f, kEps);  // y down: +y is 90° clockwise
    EXPECT_NEAR(*gradient_t(g, {-1, 0}), 0.5f, kEps);
    EXPECT_NEAR(*gradient_t(g, {0, -1}), 0.75f, kEps);
    EXPECT_NEAR(*gradient_t(g, {1, 1}), 0.125f, kEps);
}

TEST(SweepT, PartialRange) {
    SweepGradient g = sweep(90, 180);
    EXPECT_NEAR(*gradient_t(g, {0, 1}), 0.0f, kEps);
    EXPECT_NEAR(*gradient_t(g, {-1, 1}), 0.5f, kEps);
    EXPECT_NEAR(*gradient_t(g, {-1, 0}), 1.0f, kEps);
    EXPECT_NEAR(*gradient_t(g, {1, 0}), -1.0f, kEps);     // 0°: (0 − 90) / 90
    EXPECT_NEAR(*gradient_t(g, {0, -1}), 2.0f, kEps);     // 270°
    EXPECT_EQ(*gradient_t(sweep(90, 90), {1, 0}), 1.0f);  // empty range: the last stop
}

TEST(RampDither, BayerOffsetsAverageZeroWithinHalfALevel) {
    float sum = 0.0f;
    float lo = 1.0f, hi = -1.0f;
    for (int y = 0; y < 4; ++y) {
        for (int x = 0; x < 4; ++x) {
            const float v = ramp_dither(x, y);
            sum += v;
            lo = std::min(lo, v);
            hi = std::max(hi, v);
            EXPECT_EQ(v, ramp_dither(x + 4, y - 8));  // period 4, negatives wrap
        }
    }
    EXPECT_NEAR(sum, 0.0f, 1e-7f);
    // Entries 0 and 15: ±(15/32) / 255.
    EXPECT_NEAR(lo, -15.0f / 32.0f / 255.0f, 1e-9f);
    EXPECT_NEAR(hi, 15.0f / 32.0f / 255.0f, 1e-9f);
    EXPECT_NE(ramp_dither(0, 0), ramp_dither(1, 0));
}

}  // namespace
}  // namespace vellum