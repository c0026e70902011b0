// Pixel probes for the Cairo reference's paints (cairo_paint.cpp): spread modes, radial and
// focal cases, sweep quadrants, image extend modes and filters, pattern tiles. Expected values
// come from the definitions (worked out in the comments), or, for whole-image checks, from the
// CPU reference in fill/gradient.h, which Cairo's pixman does not share.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>
#include <utility>

#include "cairo_paint.h"
#include "vellum/cairo_ref/cairo_renderer.h"
#include "vellum/fill/gradient.h"
#include "vellum/vector/path_builder.h"

namespace vellum {
namespace {

std::string cairo_note() { return std::string("cairo ") + cairo_version_string(); }

std::shared_ptr<const Path> rect_path(float x, float y, float w, float h) {
    std::optional<Path> p = PathBuilder().add_rect(Rect::from_xywh(x, y, w, h)).finish();
    EXPECT_TRUE(p.has_value());
    return std::make_shared<const Path>(p.value_or(Path{}));
}

Scene filled(float w, float h, Paint paint, float opacity = 1.0f) {
    Scene scene;
    scene.width = w;
    scene.height = h;
    Shape shape;
    shape.path = rect_path(0, 0, w, h);
    shape.fill = FillStyle{std::move(paint), FillRule::kNonZero, opacity};
    scene.root.children.push_back(Node{std::move(shape)});
    return scene;
}

Pixmap render(const Scene& scene, int w, int h, Color background = Color::white(),
              const Transform& view = Transform()) {
    RenderOptions o;
    o.width_px = w;
    o.height_px = h;
    o.background = background;
    o.view = view;
    CairoRenderer renderer;
    Result<Pixmap> result = renderer.render(scene, o);
    EXPECT_TRUE(result.ok()) << (result.ok() ? "" : result.error().message);
    if (!result.ok()) return Pixmap(w, h);
    return std::move(result).value();
}

std::vector<ColorStop> black_to_white() { return {{0.0f, Color::black()}, {1.0f, Color::white()}}; }

LinearGradient linear(Point a, Point b, Spread spread) {
    LinearGradient g;
    g.common.stops = black_to_white();
    g.common.spread = spread;
    g.start = a;
    g.end = b;
    return g;
}

// The grey level 255·t of a black-to-white ramp.
int grey(double t) { return static_cast<int>(std::lround(255.0 * t)); }

// Pixman evaluates ramps in 16.16 fixed point and 8-bit channels: ±2 levels covers both.
constexpr int kRampTolerance = 2;

void expect_grey(const Pixmap& px, int x, int y, int want, int tolerance = kRampTolerance) {
    const Rgba8 c = px.at(x, y);
    EXPECT_NEAR(c.r, want, tolerance) << "at " << x << "," << y << " " << cairo_note();
    EXPECT_NEAR(c.g, want, tolerance) << "at " << x << "," << y;
    EXPECT_NEAR(c.b, want, tolerance) << "at " << x << "," << y;
    EXPECT_EQ(c.a, 255) << "at " << x << "," << y;
}

TEST(CairoPaint, LinearSpreadModes) {
    // Pixel centres at x + 0.5; t = (x + 0.5 − 25) / 50 for a ramp from x = 25 to 75.
    const Pixmap pad = render(filled(100, 4, linear({25, 0}, {75, 0}, Spread::kPad)), 100, 4);
    expect_grey(pad, 10, 1, 0);  // before the start: the first stop
    expect_grey(pad, 50, 1, grey(0.51));
    expect_grey(pad, 90, 1, 255);  // past the end: the last stop
    // Repeat, ramp 0 → 50: x = 60 has t = 1.21 → 0.21, the same as x = 10.
    const Pixmap rep = render(filled(100, 4, linear({0, 0}, {50, 0}, Spread::kRepeat)), 100, 4);
    expect_grey(rep, 10, 1, grey(0.21));
    expect_grey(rep, 60, 1, grey(0.21));
    // Reflect: t = 1.21 runs back to 0.79.
    const Pixmap ref = render(filled(100, 4, linear({0, 0}, {50, 0}, Spread::kReflect)), 100, 4);
    expect_grey(ref, 10, 1, grey(0.21));
    expect_grey(ref, 60, 1, grey(0.79));
}

TEST(CairoPaint, GradientTransformAndBoundingBoxUnits) {
    // objectBoundingBox: (0,0)–(1,0) spans the rect's width; rotate(90°) about the centre
    // turns the ramp vertical (top black, bottom white).
    LinearGradient g = linear({0, 0}, {1, 0}, Spread::kPad);
    g.common.units = PaintUnits::kObjectBoundingBox;
    g.common.transform = Transform::rotate(std::acos(-1.0) / 2.0, 0.5, 0.5);
    const Pixmap px = render(filled(40, 40, g), 40, 40);
    // Rotated clockwise, bbox (1,0) maps to (1,1): t grows downwards, t = (y + 0.5) / 40.
    expect_grey(px, 20, 2, grey(2.5 / 40));
    expect_grey(px, 5, 30, grey(30.5 / 40));
}

RadialGradient radial(Point c, float r, Point f, float fr) {
    RadialGradient g;
    g.common.stops = black_to_white();
    g.center = c;
    g.radius = r;
    g.focal = f;
    g.focal_radius = fr;
    return g;
}

TEST(CairoPaint, RadialCentreAndEdge) {
    const Pixmap px = render(filled(100, 100, radial({50, 50}, 40, {50, 50}, 0)), 100, 100);
    // t = distance / 40 from the pixel centre.
    expect_grey(px, 50, 50, grey(std::hypot(0.5, 0.5) / 40));
    expect_grey(px, 80, 50, grey(std::hypot(30.5, 0.5) / 40));
    expect_grey(px, 97, 50, 255);  // outside the end circle: pad
}

// Compares every pixel with the CPU reference (gradient_t → apply_spread → sample_ramp) over
// a white background; pixels the gradient leaves undefined must stay white.
void expect_matches_reference(const Pixmap& px, const RadialGradient& g) {
    const std::vector<ColorStop> stops = normalize_stops(g.common.stops);
    int bad = 0;
    for (int y = 0; y < px.height(); ++y) {
        for (int x = 0; x < px.width(); ++x) {
            const Point p{static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f};
            const std::optional<float> t = gradient_t(g, p);
            int want = 255;
            if (t) {
                const PremulColor c =
                    sample_ramp(stops, apply_spread(*t, g.common.spread), g.common.interpolation);
                want = static_cast<int>(std::lround((c.r + (1.0f - c.a)) * 255.0f));
            }
            // Pixels at the cone's edge are partly covered in pixman's evaluation (it samples
            // the centre too, but rounds t differently near the edge): allow a few.
            if (std::abs(px.at(x, y).r - want) > kRampTolerance) ++bad;
        }
    }
    // The cone's two edge lines cross at most ~2 px per row: 2 % of a 100 × 100 image.
    EXPECT_LE(bad, px.width() * px.height() / 50) << cairo_note();
}

TEST(CairoPaint, FocalInsideOnAndOutsideTheEndCircle) {
    for (const RadialGradient& g : {radial({50, 50}, 40, {30, 50}, 0),  // inside
                                    radial({50, 50}, 40, {90, 50}, 0),  // on the circle
                                    radial({50, 50}, 20, {90, 50}, 0),  // outside: a cone
                                    radial({50, 50}, 40, {45, 50}, 10)}) {
        SCOPED_TRACE(g.focal.x);
        expect_matches_reference(render(filled(100, 100, g), 100, 100), g);
    }
    // The cone of a focal point outside: behind the focal point nothing is drawn.
    const Pixmap cone = render(filled(100, 100, radial({50, 50}, 20, {90, 50}, 0)), 100, 100);
    EXPECT_EQ(cone.at(95, 50), (Rgba8{255, 255, 255, 255}));
    // In the cone near the focal point, (80.5, 50.5): 1200t² − 760t + 90.5 = 0, largest root
    // t = (760 + √143200) / 2400 ≈ 0.4743.
    expect_grey(cone, 80, 50, grey((760.0 + std::sqrt(143200.0)) / 2400.0));
}

TEST(CairoPaint, SweepQuadrants) {
    SweepGradient g;
    g.common.stops = black_to_white();
    g.center = {50, 50};
    const Pixmap px = render(filled(100, 100, g), 100, 100);
    const auto t_at = [](double dx, double dy) {
        double deg = std::atan2(dy, dx) * 180.0 / std::acos(-1.0);
        if (deg < 0) deg += 360.0;
        return deg / 360.0;
    };
    // Clockwise on screen from +x: right, below, left, above (pixel centres at +0.5).
    expect_grey(px, 80, 55, grey(t_at(30.5, 5.5)), 1);
    expect_grey(px, 50, 80, grey(t_at(0.5, 30.5)), 1);
    expect_grey(px, 20, 50, grey(t_at(-29.5, 0.5)), 1);
    expect_grey(px, 50, 20, grey(t_at(0.5, -29.5)), 1);
}

std::shared_ptr<const Pixmap> checker_2x2() {
    auto img = std::make_shared<Pixmap>(2, 2);
    img->at(0, 0) = {255, 0, 0, 255};
    img->at(1, 0) = {0, 255, 0, 255};
    img->at(0, 1) = {0, 0, 255, 255};
    img->at(1, 1) = {0, 0, 0, 255};
    return img;
}

TEST(CairoPaint, ImageExtendModes) {
    // The 2 × 2 image scaled ×10 covers [0, 20]²; x = 25 is image x 2.5.
    ImagePaint ip;
    ip.image = checker_2x2();
    ip.transform = Transform::scale(10, 10);
    ip.filter = ImageFilter::kNearest;
    const Rgba8 red{255, 0, 0, 255}, green{0, 255, 0, 255}, blue{0, 0, 255, 255};
    const Rgba8 white{255, 255, 255, 255};
    ip.extend = Extend::kNone;
    Pixmap px = render(filled(40, 40, ip), 40, 40);
    EXPECT_EQ(px.at(5, 5), red);
    EXPECT_EQ(px.at(15, 5), green);
    EXPECT_EQ(px.at(5, 15), blue);
    EXPECT_EQ(px.at(25, 5), white) << cairo_note();  // outside: transparent over white
    ip.extend = Extend::kPad;
    EXPECT_EQ(render(filled(40, 40, ip), 40, 40).at(25, 5), green);  // the edge column
    ip.extend = Extend::kRepeat;
    EXPECT_EQ(render(filled(40, 40, ip), 40, 40).at(25, 5), red);  // 2.5 → 0.5
    ip.extend = Extend::kReflect;
    EXPECT_EQ(render(filled(40, 40, ip), 40, 40).at(25, 5), green);  // 2.5 → 1.5
}

TEST(CairoPaint, NearestVersusBilinear) {
    // Black | white, ×10, padded: pixel 10's centre is image x 1.05, 0.55 of the way from the
    // black pixel's centre (0.5) to the white one's (1.5).
    auto img = std::make_shared<Pixmap>(2, 1);
    img->at(0, 0) = {0, 0, 0, 255};
    img->at(1, 0) = {255, 255, 255, 255};
    ImagePaint ip;
    ip.image = img;
    ip.transform = Transform::scale(10, 10);
    ip.extend = Extend::kPad;
    ip.filter = ImageFilter::kNearest;
    Pixmap px = render(filled(20, 4, ip), 20, 4);
    EXPECT_EQ(px.at(9, 1).r, 0);
    EXPECT_EQ(px.at(10, 1).r, 255);
    ip.filter = ImageFilter::kBilinear;
    px = render(filled(20, 4, ip), 20, 4);
    // Pixman's bilinear weights are 7-bit: ±2 levels.
    EXPECT_NEAR(px.at(9, 1).r, grey(0.45), 2) << cairo_note();
    EXPECT_NEAR(px.at(10, 1).r, grey(0.55), 2);
}

ScenePattern red_corner_pattern() {
    // A 10 × 10 tile with a red 5 × 5 square in its top-left corner.
    auto content = std::make_shared<Group>();
    Shape sq;
    sq.path = rect_path(0, 0, 5, 5);
    sq.fill = FillStyle{SolidPaint{Color{1, 0, 0, 1}}, FillRule::kNonZero, 1.0f};
    content->children.push_back(Node{std::move(sq)});
    ScenePattern p;
    p.content = std::move(content);
    p.tile = Rect::from_xywh(0, 0, 10, 10);
    return p;
}

TEST(CairoPaint, PatternTileRepeats) {
    const Rgba8 red{255, 0, 0, 255}, white{255, 255, 255, 255};
    const Pixmap px = render(filled(40, 40, red_corner_pattern()), 40, 40);
    EXPECT_EQ(px.at(2, 2), red);
    EXPECT_EQ(px.at(7, 7), white);
    EXPECT_EQ(px.at(12, 12), red);
    EXPECT_EQ(px.at(17, 2), white);
    EXPECT_EQ(px.at(32, 22), red);
    // Zoomed ×2 the tile is drawn at 20 device px, still sharp: the square's edge stays on
    // a pixel boundary.
    const Pixmap zoom = render(filled(40, 40, red_corner_pattern()), 80, 80, Color::white(),
                               Transform::scale(2, 2));
    EXPECT_EQ(zoom.at(9, 9), red);
    EXPECT_EQ(zoom.at(10, 10), white);
    EXPECT_EQ(zoom.at(29, 29), red);
    EXPECT_EQ(zoom.at(30, 29), white);
}

TEST(CairoPaint, OpacityMultipliesEveryPaint) {
    // Half opacity over white: 255 − 0.5·255 in the channels the red lacks.
    const Pixmap pat = render(filled(40, 40, red_corner_pattern(), 0.5f), 40, 40);
    EXPECT_NEAR(pat.at(2, 2).g, 128, 1);
    EXPECT_EQ(pat.at(2, 2).r, 255);
    LinearGradient g = linear({0, 0}, {10, 0}, Spread::kPad);
    g.common.stops = {{0.0f, Color{1, 0, 0, 1}}, {1.0f, Color{1, 0, 0, 1}}};
    const Pixmap lin = render(filled(40, 4, g, 0.5f), 40, 4);
    EXPECT_NEAR(lin.at(20, 1).g, 128, 1);
}

TEST(CairoPaint, RampsInterpolatePremultiplied) {
    // Opaque red to transparent blue over white. Premultiplied, the middle is red at half
    // alpha: (255, 128, 128); straight interpolation would give purple (191, 128, 191).
    LinearGradient g = linear({0, 0}, {100, 0}, Spread::kPad);
    g.common.stops = {{0.0f, Color{1, 0, 0, 1}}, {1.0f, Color{0, 0, 1, 0}}};
    const Pixmap px = render(filled(100, 4, g), 100, 4);
    const Rgba8 mid = px.at(50, 1);  // t = 0.505
    EXPECT_EQ(mid.r, 255) << cairo_note();
    EXPECT_NEAR(mid.g, 126, 3);
    EXPECT_NEAR(mid.b, 126, 3);
}

TEST(CairoPaint, RampsInterpolateStraightWhenAsked) {
    // The same ramp with kStraight (SVG's rule): pixman's own straight interpolation. At
    // t = 0.505 the straight mix is (0.495, 0, 0.505, 0.495), premultiplied (0.245, 0, 0.250,
    // 0.495); over white (191, 129, 193): purple, not the premultiplied (255, 126, 126).
    LinearGradient g = linear({0, 0}, {100, 0}, Spread::kPad);
    g.common.stops = {{0.0f, Color{1, 0, 0, 1}}, {1.0f, Color{0, 0, 1, 0}}};
    g.common.interpolation = ColorInterpolation::kStraight;
    const Pixmap px = render(filled(100, 4, g), 100, 4);
    const std::vector<ColorStop> stops = normalize_stops(g.common.stops);
    const auto over_white = [](float v, float a) {
        return static_cast<int>(std::lround((v + 1.0f - a) * 255.0f));
    };
    for (int x : {10, 50, 90}) {
        const PremulColor c =
            sample_ramp(stops, (static_cast<float>(x) + 0.5f) / 100.0f, g.common.interpolation);
        const Rgba8 got = px.at(x, 1);
        SCOPED_TRACE(x);
        // kRampTolerance: pixman's fixed-point t and 8-bit channels.
        EXPECT_NEAR(got.r, over_white(c.r, c.a), kRampTolerance) << cairo_note();
        EXPECT_NEAR(got.g, over_white(c.g, c.a), kRampTolerance);
        EXPECT_NEAR(got.b, over_white(c.b, c.a), kRampTolerance);
    }
    EXPECT_NEAR(px.at(50, 1).r, 191, kRampTolerance);
    EXPECT_NEAR(px.at(50, 1).b, 193, kRampTolerance);
}

TEST(CairoPaint, PadBeforeEqualOffsetsTakesTheFirstStop) {
    // Red and green share offset 0: before the ramp starts (x < 50) pixman pads with the first
    // stop, red, as sample_ramp and the GL shader do; inside, the ramp runs green → blue.
    LinearGradient g = linear({50, 0}, {100, 0}, Spread::kPad);
    g.common.stops = {
        {0.0f, Color{1, 0, 0, 1}}, {0.0f, Color{0, 1, 0, 1}}, {1.0f, Color{0, 0, 1, 1}}};
    for (ColorInterpolation ci :
         {ColorInterpolation::kPremultiplied, ColorInterpolation::kStraight}) {
        g.common.interpolation = ci;
        const Pixmap px = render(filled(100, 4, g), 100, 4);
        EXPECT_EQ(px.at(20, 1), (Rgba8{255, 0, 0, 255})) << cairo_note();
        const Rgba8 in = px.at(75, 1);  // t = 0.51: green → blue
        EXPECT_EQ(in.r, 0);
        EXPECT_NEAR(in.g, 125, kRampTolerance);
        EXPECT_NEAR(in.b, 130, kRampTolerance);
    }
}

TEST(CairoPaint, EmulatedStopsFollowThePremultipliedRamp) {
    // pixman interpolates straight colour between the stops it is given; between the emulated
    // stops that must stay within 1/255 of the premultiplied ramp (cairo_paint.h).
    const std::vector<ColorStop> stops{
        {0.0f, Color{1, 0.2f, 0, 1}}, {0.4f, Color{0, 0, 1, 0.1f}}, {1.0f, Color{0, 1, 0, 0}}};
    const std::vector<ColorStop> emulated = cairo_detail::cairo_emulated_stops(stops, 1.0f);
    ASSERT_GT(emulated.size(), stops.size());
    for (int i = 0; i <= 1000; ++i) {
        const float t = static_cast<float>(i) / 1000.0f;
        auto hi = std::upper_bound(emulated.begin(), emulated.end(), t,
                                   [](float v, const ColorStop& s) { return v < s.offset; });
        Color straight = hi == emulated.end() ? emulated.back().color : hi->color;
        if (hi != emulated.begin() && hi != emulated.end()) {
            const ColorStop& lo = *(hi - 1);
            const float f = (t - lo.offset) / (hi->offset - lo.offset);
            const auto mix = [&](float a, float b) { return a + (b - a) * f; };
            straight = {mix(lo.color.r, hi->color.r), mix(lo.color.g, hi->color.g),
                        mix(lo.color.b, hi->color.b), mix(lo.color.a, hi->color.a)};
        }
        const PremulColor got = straight.premultiplied();
        const PremulColor want = sample_ramp(stops, t, ColorInterpolation::kPremultiplied);
        SCOPED_TRACE(t);
        EXPECT_NEAR(got.r, want.r, 1.0f / 255.0f);
        EXPECT_NEAR(got.g, want.g, 1.0f / 255.0f);
        EXPECT_NEAR(got.b, want.b, 1.0f / 255.0f);
        EXPECT_NEAR(got.a, want.a, 1.0f / 255.0f);
    }
}

}  // namespace
}  // namespace vellum
