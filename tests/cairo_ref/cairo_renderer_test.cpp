// Pixel probes on the Cairo reference: semantics that hold under any antialiasing (this pixel
// is exactly the fill colour, that one exactly the background). Failures print the Cairo
// version (docs/architecture.md §4).

#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "vellum/cairo_ref/cairo_renderer.h"
#include "vellum/vector/path_builder.h"

namespace vellum {
namespace {

constexpr Rgba8 kWhite{255, 255, 255, 255};
constexpr Rgba8 kRed{255, 0, 0, 255};
constexpr Rgba8 kBlue{0, 0, 255, 255};

std::string cairo_note() { return std::string("cairo ") + cairo_version_string(); }

std::shared_ptr<const Path> share(std::optional<Path> p) {
    EXPECT_TRUE(p.has_value());
    return std::make_shared<const Path>(p.value_or(Path{}));
}

std::shared_ptr<const Path> rect_path(float x, float y, float w, float h) {
    return share(PathBuilder().add_rect(Rect::from_xywh(x, y, w, h)).finish());
}

Node fill_node(std::shared_ptr<const Path> path, Color color, FillRule rule = FillRule::kNonZero) {
    Shape shape;
    shape.path = std::move(path);
    shape.fill = FillStyle{SolidPaint{color}, rule, 1.0f};
    return Node{std::move(shape)};
}

Node stroke_node(std::shared_ptr<const Path> path, Color color, StrokeStyle style) {
    Shape shape;
    shape.path = std::move(path);
    shape.stroke = StrokeFill{SolidPaint{color}, std::move(style), 1.0f};
    return Node{std::move(shape)};
}

RenderOptions options(int w, int h, Color background = Color::white()) {
    RenderOptions o;
    o.width_px = w;
    o.height_px = h;
    o.background = background;
    return o;
}

Pixmap render(const Scene& scene, const RenderOptions& o) {
    CairoRenderer renderer;
    Result<Pixmap> result = renderer.render(scene, o);
    EXPECT_TRUE(result.ok()) << (result.ok() ? "" : result.error().message);
    if (!result.ok()) return Pixmap(o.width_px, o.height_px);
    return std::move(result).value();
}

Scene scene_of(float w, float h, std::vector<Node> nodes) {
    Scene scene;
    scene.width = w;
    scene.height = h;
    scene.root.children = std::move(nodes);
    return scene;
}

TEST(CairoRenderer, PixelAlignedRectIsExact) {
    // Pixel-aligned edges have exact coverage 0 or 1: no tolerance.
    std::vector<Node> nodes;
    nodes.push_back(fill_node(rect_path(5, 5, 10, 5), Color{1, 0, 0, 1}));
    const Pixmap out = render(scene_of(20, 20, std::move(nodes)), options(20, 20));
    ASSERT_EQ(out.width(), 20);
    for (int y = 0; y < 20; ++y) {
        for (int x = 0; x < 20; ++x) {
            const bool in = x >= 5 && x < 15 && y >= 5 && y < 10;
            ASSERT_EQ(out.at(x, y), in ? kRed : kWhite) << x << "," << y << " " << cairo_note();
        }
    }
}

TEST(CairoRenderer, ChannelOrderAndPremultiplication) {
    // Cairo's native BGRA words must come out as RGBA bytes; a half-transparent green over
    // a transparent background is premultiplied (0, 128, 0, 128) within ±1 (8-bit rounding).
    std::vector<Node> nodes;
    nodes.push_back(fill_node(rect_path(0, 0, 2, 2), Color{0.2f, 0.4f, 0.6f, 1}));
    nodes.push_back(fill_node(rect_path(2, 0, 2, 2), Color{0, 1, 0, 0.5f}));
    const Pixmap out =
        render(scene_of(4, 2, std::move(nodes)), options(4, 2, Color::transparent()));
    EXPECT_EQ(out.at(0, 0), (Rgba8{51, 102, 153, 255})) << cairo_note();
    const Rgba8 p = out.at(3, 1);
    EXPECT_EQ(p.r, 0);
    EXPECT_EQ(p.b, 0);
    EXPECT_NEAR(p.g, 128, 1);
    EXPECT_EQ(p.g, p.a);
}

TEST(CairoRenderer, BackgroundIsPaintedWithSource) {
    // A translucent background replaces (not blends over) the cleared surface: alpha 0.5
    // gives premultiplied alpha 128 ± 1 (8-bit rounding).
    const Pixmap out = render(scene_of(3, 3, {}), options(3, 3, Color{1, 0, 0, 0.5f}));
    EXPECT_NEAR(out.at(1, 1).a, 128, 1);
    EXPECT_EQ(out.at(1, 1).r, out.at(1, 1).a);
    const Pixmap clear = render(scene_of(3, 3, {}), options(3, 3, Color::transparent()));
    EXPECT_EQ(clear.at(2, 2), (Rgba8{0, 0, 0, 0}));
}

// A pentagram drawn as one self-crossing contour: its centre has winding number 2.
std::shared_ptr<const Path> star_path(Point c, float r) {
    PathBuilder b;
    for (int i = 0; i < 5; ++i) {
        const double angle = -std::numbers::pi / 2 + i * 4 * std::numbers::pi / 5;
        const Point p{c.x + r * static_cast<float>(std::cos(angle)),
                      c.y + r * static_cast<float>(std::sin(angle))};
        if (i == 0) {
            b.move_to(p);
        } else {
            b.line_to(p);
        }
    }
    b.close();
    return share(b.finish());
}

TEST(CairoRenderer, FillRuleDecidesTheStarCentre) {
    for (FillRule rule : {FillRule::kNonZero, FillRule::kEvenOdd}) {
        std::vector<Node> nodes;
        nodes.push_back(fill_node(star_path({50, 50}, 40), Color{1, 0, 0, 1}, rule));
        const Pixmap out = render(scene_of(100, 100, std::move(nodes)), options(100, 100));
        // The centre pixel is ~15 px inside the inner pentagon: coverage exactly 0 or 1.
        EXPECT_EQ(out.at(50, 50), rule == FillRule::kNonZero ? kRed : kWhite) << cairo_note();
        // A point of the star has winding 1: filled under both rules.
        EXPECT_EQ(out.at(50, 16), kRed) << cairo_note();
    }
}

// A 20° V with its vertex at (50, 50), stroked 10 wide. The miter ratio is 1/sin(10°) = 5.76:
// above SVG's default limit 4, below Cairo's default 10. The miter tip reaches y = 21.2; a
// bevel or a round join stops below y = 45.
Pixmap render_v(StrokeStyle style) {
    const float dx = 60.0f * std::tan(10.0f * std::numbers::pi_v<float> / 180.0f);
    auto path = share(
        PathBuilder().move_to({50 - dx, 110}).line_to({50, 50}).line_to({50 + dx, 110}).finish());
    style.width = 10;
    std::vector<Node> nodes;
    nodes.push_back(stroke_node(path, Color{0, 0, 1, 1}, style));
    return render(scene_of(100, 120, std::move(nodes)), options(100, 120));
}

TEST(CairoRenderer, MiterLimitTurnsTheTipIntoABevel) {
    // Probe (50, 30): 10 px below the miter tip, where the miter is 3.3 px wide: fully covered.
    StrokeStyle miter;
    miter.join = LineJoin::kMiter;
    miter.miter_limit = 10;
    EXPECT_EQ(render_v(miter).at(50, 30), kBlue) << cairo_note();

    // StrokeStyle's default limit is SVG's 4: must be bevelled (Cairo's own default, 10,
    // would draw the miter).
    StrokeStyle svg_default;
    EXPECT_EQ(render_v(svg_default).at(50, 30), kWhite) << cairo_note();

    StrokeStyle bevel;
    bevel.join = LineJoin::kBevel;
    bevel.miter_limit = 10;  // Ignored by bevel joins.
    EXPECT_EQ(render_v(bevel).at(50, 30), kWhite) << cairo_note();

    StrokeStyle round;
    round.join = LineJoin::kRound;
    const Pixmap r = render_v(round);
    EXPECT_EQ(r.at(50, 30), kWhite) << cairo_note();
    EXPECT_EQ(r.at(50, 47), kBlue) << cairo_note();  // Inside the round join's disc.
}

TEST(CairoRenderer, OpacityGroupIsIsolated) {
    // Red then blue, overlapping, in a group at opacity 0.5 over white. Isolated: the overlap
    // is blue at 0.5 over white = (127.5, 127.5, 255). Non-isolated (each shape at 0.5) would
    // give (127.5, 63.75, 191). ±1 for 8-bit rounding of the layer composite.
    Group group;
    group.opacity = 0.5f;
    group.children.push_back(fill_node(rect_path(0, 0, 6, 4), Color{1, 0, 0, 1}));
    group.children.push_back(fill_node(rect_path(3, 0, 6, 4), Color{0, 0, 1, 1}));
    std::vector<Node> nodes;
    nodes.push_back(Node{std::move(group)});
    const Pixmap out = render(scene_of(10, 4, std::move(nodes)), options(10, 4));
    const Rgba8 overlap = out.at(4, 2);
    EXPECT_NEAR(overlap.r, 128, 1) << cairo_note();
    EXPECT_NEAR(overlap.g, 128, 1) << cairo_note();
    EXPECT_EQ(overlap.b, 255) << cairo_note();
    const Rgba8 red_only = out.at(1, 2);
    EXPECT_EQ(red_only.r, 255);
    EXPECT_NEAR(red_only.g, 128, 1);
    EXPECT_EQ(out.at(9, 2), kWhite);
}

TEST(CairoRenderer, ZeroOpacityGroupDrawsNothing) {
    Group group;
    group.opacity = 0.0f;
    group.children.push_back(fill_node(rect_path(0, 0, 4, 4), Color{1, 0, 0, 1}));
    std::vector<Node> nodes;
    nodes.push_back(Node{std::move(group)});
    EXPECT_EQ(render(scene_of(4, 4, std::move(nodes)), options(4, 4)).at(2, 2), kWhite);
}

TEST(CairoRenderer, ViewTransformScales) {
    // Rect [2, 4]² in a 10-unit document, viewed at 3×: device [6, 12]², pixel-aligned.
    std::vector<Node> nodes;
    nodes.push_back(fill_node(rect_path(2, 2, 2, 2), Color{1, 0, 0, 1}));
    RenderOptions o = options(30, 30);
    o.view = Transform::scale(3, 3);
    const Pixmap out = render(scene_of(10, 10, std::move(nodes)), o);
    EXPECT_EQ(out.at(6, 6), kRed) << cairo_note();
    EXPECT_EQ(out.at(11, 11), kRed) << cairo_note();
    EXPECT_EQ(out.at(5, 8), kWhite) << cairo_note();
    EXPECT_EQ(out.at(12, 8), kWhite) << cairo_note();
    EXPECT_EQ(out.at(8, 12), kWhite) << cairo_note();
}

TEST(CairoRenderer, GroupTransformsCompose) {
    // view translate(0, 10) · parent translate(10, 0) · child scale(2): unit rect at (1, 1)
    // lands on device [12, 14] × [12, 14]. The wrong order (child · parent) would put it at
    // [22, 24] × [22, 24].
    Group child;
    child.transform = Transform::scale(2, 2);
    child.children.push_back(fill_node(rect_path(1, 1, 1, 1), Color{1, 0, 0, 1}));
    Group parent;
    parent.transform = Transform::translate(10, 0);
    parent.children.push_back(Node{std::move(child)});
    std::vector<Node> nodes;
    nodes.push_back(Node{std::move(parent)});
    RenderOptions o = options(30, 30);
    o.view = Transform::translate(0, 10);
    const Pixmap out = render(scene_of(30, 30, std::move(nodes)), o);
    EXPECT_EQ(out.at(12, 12), kRed) << cairo_note();
    EXPECT_EQ(out.at(13, 13), kRed) << cairo_note();
    EXPECT_EQ(out.at(11, 12), kWhite) << cairo_note();
    EXPECT_EQ(out.at(14, 12), kWhite) << cairo_note();
    EXPECT_EQ(out.at(22, 22), kWhite) << cairo_note();
}

TEST(CairoRenderer, SingularGroupDrawsNothingAndRenderingGoesOn) {
    Group flat;
    flat.transform = Transform::scale(0, 1);
    flat.children.push_back(fill_node(rect_path(0, 0, 4, 4), Color{0, 0, 1, 1}));
    std::vector<Node> nodes;
    nodes.push_back(Node{std::move(flat)});
    nodes.push_back(fill_node(rect_path(2, 0, 2, 4), Color{1, 0, 0, 1}));
    const Pixmap out = render(scene_of(4, 4, std::move(nodes)), options(4, 4));
    EXPECT_EQ(out.at(0, 0), kWhite) << cairo_note();
    EXPECT_EQ(out.at(3, 3), kRed) << cairo_note();
}

// A 2-wide horizontal line at y = 10 (rows 9 and 10 exactly) from x = 0 to 100, dashed.
Pixmap render_dash(std::vector<float> dashes, float offset) {
    StrokeStyle style;
    style.width = 2;
    style.cap = LineCap::kButt;
    style.dashes = std::move(dashes);
    style.dash_offset = offset;
    std::vector<Node> nodes;
    nodes.push_back(stroke_node(share(PathBuilder().move_to({0, 10}).line_to({100, 10}).finish()),
                                Color{1, 0, 0, 1}, style));
    return render(scene_of(100, 20, std::move(nodes)), options(100, 20));
}

TEST(CairoRenderer, DashPhase) {
    // Probes sit mid-dash, ≥ 2 px from each dash end: exact colours.
    const Pixmap plain = render_dash({10, 10}, 0);  // On [0, 10), off [10, 20), on [20, 30).
    EXPECT_EQ(plain.at(5, 10), kRed) << cairo_note();
    EXPECT_EQ(plain.at(15, 10), kWhite) << cairo_note();
    EXPECT_EQ(plain.at(25, 9), kRed) << cairo_note();
    EXPECT_EQ(plain.at(25, 11), kWhite) << cairo_note();  // Below the 2 px line.

    const Pixmap shifted = render_dash({10, 10}, 5);  // On [0, 5), off [5, 15), on [15, 25).
    EXPECT_EQ(shifted.at(2, 10), kRed) << cairo_note();
    EXPECT_EQ(shifted.at(10, 10), kWhite) << cairo_note();
    EXPECT_EQ(shifted.at(20, 10), kRed) << cairo_note();

    const Pixmap negative = render_dash({10, 10}, -5);  // ≡ 15: off [0, 5), on [5, 15).
    EXPECT_EQ(negative.at(2, 10), kWhite) << cairo_note();
    EXPECT_EQ(negative.at(10, 10), kRed) << cairo_note();

    const Pixmap odd = render_dash({4}, 0);  // Repeats to [4, 4]: on [0, 4), off [4, 8).
    EXPECT_EQ(odd.at(2, 10), kRed) << cairo_note();
    EXPECT_EQ(odd.at(6, 10), kWhite) << cairo_note();

    // Zero sum and negative values mean solid (and must not put Cairo into an error state).
    EXPECT_EQ(render_dash({0, 0}, 0).at(15, 10), kRed) << cairo_note();
    EXPECT_EQ(render_dash({5, -1}, 0).at(15, 10), kRed) << cairo_note();
}

TEST(CairoRenderer, StrokeUsesTheUserSpacePen) {
    // scale(4, 1): a 2-wide vertical line at x = 5 becomes 8 px wide (device [16, 24]); a
    // device-space pen would stay 2 px wide ([19, 21]).
    Group group;
    group.transform = Transform::scale(4, 1);
    StrokeStyle style;
    style.width = 2;
    group.children.push_back(stroke_node(
        share(PathBuilder().move_to({5, 0}).line_to({5, 20}).finish()), Color{1, 0, 0, 1}, style));
    std::vector<Node> nodes;
    nodes.push_back(Node{std::move(group)});
    const Pixmap out = render(scene_of(40, 20, std::move(nodes)), options(40, 20));
    EXPECT_EQ(out.at(17, 10), kRed) << cairo_note();
    EXPECT_EQ(out.at(23, 10), kRed) << cairo_note();
    EXPECT_EQ(out.at(15, 10), kWhite) << cairo_note();
    EXPECT_EQ(out.at(24, 10), kWhite) << cairo_note();
}

TEST(CairoRenderer, QuadraticsAreElevatedExactly) {
    // Quad (0, 0) – (50, 100) – (100, 0): its apex is at y = 50. Wrongly using the control
    // point for both cubic controls would put the apex at y = 75.
    std::vector<Node> nodes;
    nodes.push_back(fill_node(
        share(PathBuilder().move_to({0, 0}).quad_to({50, 100}, {100, 0}).close().finish()),
        Color{1, 0, 0, 1}));
    const Pixmap out = render(scene_of(100, 100, std::move(nodes)), options(100, 100));
    EXPECT_EQ(out.at(50, 47), kRed) << cairo_note();
    EXPECT_EQ(out.at(50, 52), kWhite) << cairo_note();
}

TEST(CairoRenderer, AntialiasNoneIsBinary) {
    // An edge at x = 5.5: analytic coverage gives the half-covered column alpha ≈ 128; kNone
    // gives only 0 or 255.
    std::vector<Node> nodes;
    nodes.push_back(fill_node(rect_path(0, 0, 5.5f, 4), Color{0, 0, 0, 1}));
    Scene scene = scene_of(10, 4, std::move(nodes));
    RenderOptions o = options(10, 4, Color::transparent());
    const Pixmap smooth = render(scene, o);
    EXPECT_NEAR(smooth.at(5, 2).a, 128, 2) << cairo_note();  // ±2: Cairo's 256×15 grid.
    o.antialias = Antialias::kNone;
    const Pixmap hard = render(scene, o);
    for (const Rgba8& p : hard.pixels()) EXPECT_TRUE(p.a == 0 || p.a == 255) << cairo_note();
    EXPECT_EQ(hard.at(4, 2).a, 255);
}

TEST(CairoRenderer, StrokePaintsOverFill) {
    Shape shape;
    shape.path = rect_path(4, 4, 12, 12);
    shape.fill = FillStyle{SolidPaint{Color{1, 0, 0, 1}}, FillRule::kNonZero, 1.0f};
    StrokeStyle style;
    style.width = 4;
    shape.stroke = StrokeFill{SolidPaint{Color{0, 0, 1, 1}}, style, 1.0f};
    std::vector<Node> nodes;
    nodes.push_back(Node{std::move(shape)});
    const Pixmap out = render(scene_of(20, 20, std::move(nodes)), options(20, 20));
    EXPECT_EQ(out.at(4, 10), kBlue) << cairo_note();   // On the edge: stroke on top.
    EXPECT_EQ(out.at(10, 10), kRed) << cairo_note();   // Interior.
    EXPECT_EQ(out.at(1, 10), kWhite) << cairo_note();  // Outside the stroke.
}

TEST(CairoRenderer, SizeErrors) {
    CairoRenderer renderer;
    const Scene scene = scene_of(10, 10, {});
    auto empty = renderer.render(scene, options(0, 10));
    ASSERT_FALSE(empty.ok());
    EXPECT_EQ(empty.error().code, ErrorCode::kInvalid);
    auto huge = renderer.render(scene, options(40000, 1));
    ASSERT_FALSE(huge.ok());
    EXPECT_EQ(huge.error().code, ErrorCode::kLimit);
}

TEST(CairoRenderer, ReportsItsVersion) {
    const std::string v = cairo_version_string();
    EXPECT_NE(v.find('.'), std::string::npos) << v;
}

}  // namespace
}  // namespace vellum
