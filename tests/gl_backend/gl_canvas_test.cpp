// Canvas (scene/canvas.h) end to end: every drawing call — clip, save_layer with opacity and
// masks, draw_text, draw_image, draw_scene, and paints and dashes through Canvas — rendered by
// the GL renderer (OSMesa, analytic AA) and the Cairo reference in the same run and compared
// with the analytic class of gl_tolerance.h, plus pixel probes of what each call means, on
// both renderers. Text needs DejaVu Sans (fonts-dejavu-core); those cases skip without it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "gl_test_util.h"
#include "gl_tolerance.h"
#include "vellum/cairo_ref/cairo_renderer.h"
#include "vellum/gl_backend/gl_renderer.h"
#include "vellum/image/diff.h"
#include "vellum/image/png.h"
#include "vellum/scene/canvas.h"
#include "vellum/svg/svg.h"

// OSMesa keeps per-context state past destruction (see gl_backend_test.cpp); not ours.
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }

namespace vellum {
namespace {

using test::rect_path;

constexpr int kSize = 100;
const std::filesystem::path kDejaVuSans = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

const SolidPaint kBlue{Color{0, 0, 1, 1}};
const SolidPaint kRed{Color{1, 0, 0, 1}};
constexpr Rgba8 kWhite8{255, 255, 255, 255};
constexpr Rgba8 kBlue8{0, 0, 255, 255};
constexpr Rgba8 kRed8{255, 0, 0, 255};

text::FontPtr dejavu() {
    static const text::FontPtr font = [] {
        auto f = text::Font::from_file(kDejaVuSans);
        return f.ok() ? f.value() : nullptr;
    }();
    return font;
}

Path ellipse(Point c, Point r) { return *PathBuilder().add_ellipse(c, r).finish(); }

Pixmap render_with(Renderer& r, const Scene& scene, const RenderOptions& o) {
    auto result = r.render(scene, o);
    EXPECT_TRUE(result.ok()) << (result.ok() ? "" : result.error().message);
    return result.ok() ? std::move(result.value()) : Pixmap(o.width_px, o.height_px);
}

RenderOptions options(Color background = Color::white(), TextMode text = TextMode::kOutline) {
    RenderOptions o;
    o.width_px = kSize;
    o.height_px = kSize;
    o.background = background;
    o.antialias = Antialias::kAnalytic;
    o.text_mode = text;
    o.dither_gradients = false;  // Comparisons: Cairo cannot dither.
    return o;
}

// Both renderers' pictures of one scene, GL first.
struct Pair {
    Pixmap gl;
    Pixmap cairo;
};

Pair render_both(const Scene& scene, const RenderOptions& o) {
    CairoRenderer cairo;
    return {render_with(*test::osmesa_renderer(), scene, o), render_with(cairo, scene, o)};
}

// The same scene under GL and Cairo within the analytic class; writes the three pictures
// on failure (or with VELLUM_TEST_DUMP set).
void expect_matches_cairo(const std::string& name, const Scene& scene, const RenderOptions& o) {
    const Pair p = render_both(scene, o);
    const test::Tolerance tol = test::tolerance_for(o.antialias);
    const DiffStats d = compare_images(p.cairo, p.gl, tol.threshold);
    const bool ok = test::within(d, tol);
    EXPECT_TRUE(ok) << name << ": interior over " << d.interior_pixels_over << ", edge over "
                    << test::edge_percent(d) << "%, mean " << d.mean_abs_diff << ", max "
                    << d.max_channel_diff << " (cairo " << cairo_version_string() << ")";
    if (std::getenv("VELLUM_TEST_STATS") != nullptr) {
        std::cout << "STATS " << name << " mean " << d.mean_abs_diff << " edge% "
                  << test::edge_percent(d) << " max " << d.max_channel_diff << "\n";
    }
    if (!ok || std::getenv("VELLUM_TEST_DUMP") != nullptr) {
        const std::string base = test::out_dir("gl_canvas") + "/" + name;
        (void)write_png(p.gl, base + "_out.png");
        (void)write_png(p.cairo, base + "_ref.png");
        (void)write_png(diff_image(p.cairo, p.gl), base + "_diff.png");
    }
}

void expect_near(Rgba8 got, Rgba8 want, int tolerance, const std::string& what) {
    const int d = std::max({std::abs(got.r - want.r), std::abs(got.g - want.g),
                            std::abs(got.b - want.b), std::abs(got.a - want.a)});
    EXPECT_LE(d, tolerance) << what << ": got " << int{got.r} << "/" << int{got.g} << "/"
                            << int{got.b} << "/" << int{got.a} << ", want " << int{want.r} << "/"
                            << int{want.g} << "/" << int{want.b} << "/" << int{want.a};
}

// Runs `probe` on both renderers' pictures, naming which one failed.
void probe_both(const Scene& scene, const RenderOptions& o,
                const std::function<void(const Pixmap&)>& probe) {
    const Pair p = render_both(scene, o);
    {
        SCOPED_TRACE("GL");
        probe(p.gl);
    }
    {
        SCOPED_TRACE("Cairo");
        probe(p.cairo);
    }
}

// --- Scenes -------------------------------------------------------------------------------

// Two pixel-aligned clips, [20, 80]² then (translated) [40, 100] × [0, 60], intersecting in
// [40, 80] × [20, 60]; blue over everything inside them, then after restore a red square at
// [0, 10]² that no clip touches.
Scene clip_rects() {
    Canvas c(kSize, kSize);
    c.save();
    c.clip(rect_path(20, 20, 60, 60));
    c.translate(40, 0);
    c.clip(rect_path(0, 0, 60, 60));
    c.fill(rect_path(-100, -100, 300, 300), kBlue);
    c.restore();
    c.fill(rect_path(0, 0, 10, 10), kRed);
    return c.finish();
}

// Antialiased clips under a rotation: an ellipse intersected with an even-odd ring, a
// gradient inside, and a stroke drawn after restore crossing the former clip.
Scene clip_rotated() {
    Canvas c(kSize, kSize);
    c.save();
    c.translate(50, 50);
    c.rotate(0.5f);
    c.clip(ellipse({0, 0}, {45, 28}));
    PathBuilder ring;
    ring.add_rect(Rect::from_xywh(-40, -40, 80, 80)).add_rect(Rect::from_xywh(-12, -12, 24, 24));
    c.clip(*ring.finish(), FillRule::kEvenOdd);
    LinearGradient g;
    g.start = {-45, 0};
    g.end = {45, 0};
    g.common.stops = {{0, Color{1, 0.5f, 0, 1}}, {1, Color{0, 0.3f, 1, 1}}};
    c.fill(rect_path(-60, -60, 120, 120), g);
    c.restore();
    StrokeStyle s;
    s.width = 3;
    c.stroke(ellipse({50, 50}, {30, 44}), SolidPaint{Color{0.1f, 0.6f, 0.2f, 1}}, s);
    return c.finish();
}

std::shared_ptr<const Mask> mask_from(Mask::Kind kind, Canvas& content) {
    auto m = std::make_shared<Mask>();
    m->kind = kind;
    m->content = std::make_shared<Group>(content.finish().root);
    return m;
}

// Layers: an isolated layer at 0.6 (two overlapping opaque circles: the overlap shows the top
// one only), and a rotated layer masked by a luminance gradient placed under the transform.
Scene layers() {
    Canvas c(kSize, kSize);
    c.save_layer(0.6f);
    c.fill(ellipse({30, 30}, {22, 22}), kRed);
    c.fill(ellipse({50, 30}, {22, 22}), kBlue);
    c.restore();
    Canvas mask(kSize, kSize);
    LinearGradient ramp;
    ramp.start = {-40, 0};
    ramp.end = {40, 0};
    ramp.common.stops = {{0, Color::white()}, {1, Color::black()}};
    mask.fill(rect_path(-40, -20, 80, 40), ramp);
    c.translate(55, 72);
    c.rotate(-0.3f);
    c.save_layer(LayerOptions{0.9f, mask_from(Mask::Kind::kLuminance, mask)});
    c.fill(rect_path(-45, -25, 90, 50), SolidPaint{Color{0.5f, 0, 0.7f, 1}});
    c.restore();
    return c.finish();
}

// Text under a scale and a rotation, kerned and with a feature list (oldstyle figures are
// absent from DejaVu: a feature the font lacks must change nothing).
Scene text_scene() {
    Canvas c(kSize, kSize);
    c.draw_text("AV fi", dejavu(), 30, {4, 34}, kBlue);
    c.translate(12, 50);
    c.rotate(0.35f);
    c.scale(1.4f, 1.0f);
    TextOptions o;
    o.features = {{"onum", 1}, {"liga", 0}};
    c.draw_text("Wave 42", dejavu(), 20, {0, 10}, SolidPaint{Color{0.8f, 0.1f, 0.1f, 1}}, o);
    return c.finish();
}

// A 4 × 4 image of distinct opaque colours.
std::shared_ptr<const Pixmap> four_by_four() {
    auto image = std::make_shared<Pixmap>(4, 4);
    for (int y = 0; y < 4; ++y) {
        for (int x = 0; x < 4; ++x) {
            image->at(x, y) = Rgba8{static_cast<std::uint8_t>(60 * x + 20),
                                    static_cast<std::uint8_t>(60 * y + 20),
                                    static_cast<std::uint8_t>(x == y ? 255 : 40), 255};
        }
    }
    return image;
}

// The same image nearest into [20, 80]² (15 px cells) and, bilinear and rotated, in a corner.
Scene image_scene(ImageFilter filter) {
    Canvas c(kSize, kSize);
    c.draw_image(four_by_four(), Rect::from_xywh(20, 20, 60, 60), filter);
    c.translate(82, 2);
    c.rotate(0.4f);
    c.draw_image(four_by_four(), Rect::from_xywh(0, 0, 14, 10), ImageFilter::kBilinear);
    return c.finish();
}

constexpr const char* kSvg = R"(<svg xmlns="http://www.w3.org/2000/svg" width="40" height="40">
  <rect width="10" height="10" fill="red"/>
  <circle cx="25" cy="25" r="12" fill="none" stroke="#0a0" stroke-width="4"/>
  <path d="M2 38 L20 14 L38 38 Z" fill="#00f" fill-opacity="0.5"/>
</svg>)";

// An SVG document drawn as a node three times: at 2× offset by (20, 20), rotated, and under a
// clip that cuts it in half.
Scene svg_scene() {
    auto doc = parse_svg(kSvg);
    EXPECT_TRUE(doc.ok()) << (doc.ok() ? "" : doc.error().message);
    const Scene svg = doc.ok() ? doc->scene : Scene{};
    Canvas c(kSize, kSize);
    c.save();
    c.translate(20, 20);
    c.scale(2, 2);
    c.draw_scene(svg);
    c.restore();
    c.save();
    c.translate(70, 0);
    c.rotate(0.3f);
    c.draw_scene(svg);
    c.restore();
    c.clip(rect_path(0, 60, 20, 40));
    c.translate(0, 60);
    c.draw_scene(svg);
    return c.finish();
}

// Paints as today through Canvas: radial gradient, scene pattern, hatch, dashed stroke.
Scene paints_scene() {
    Canvas c(kSize, kSize);
    RadialGradient radial;
    radial.center = {25, 25};
    radial.focal = {20, 20};
    radial.radius = 22;
    radial.common.stops = {{0, Color::white()}, {1, Color{0.2f, 0.2f, 0.8f, 1}}};
    c.fill(ellipse({25, 25}, {22, 22}), radial);

    auto tile = std::make_shared<Group>();
    Canvas tile_canvas(10, 10);
    tile_canvas.fill(ellipse({5, 5}, {3, 3}), kRed);
    *tile = tile_canvas.finish().root;
    ScenePattern pattern;
    pattern.content = tile;
    pattern.tile = Rect::from_xywh(0, 0, 10, 10);
    c.fill(rect_path(52, 2, 46, 46), pattern);

    HatchPaint hatch;
    HatchLines lines;
    lines.angle_deg = 30;
    lines.spacing = 6;
    lines.width = 2;
    lines.color = Color{0, 0.4f, 0, 1};
    hatch.families = {lines};
    c.fill(ellipse({25, 75}, {22, 20}), hatch);

    StrokeStyle dashed;
    dashed.width = 6;
    dashed.cap = LineCap::kRound;
    dashed.dashes = {10, 8};
    c.stroke(*PathBuilder().move_to({55, 60}).cubic_to({70, 100}, {85, 50}, {97, 95}).finish(),
             kBlue, dashed);
    return c.finish();
}

class GlCanvasTest : public ::testing::Test {
  protected:
    void SetUp() override {
        if (test::osmesa_renderer() == nullptr) FAIL() << "OSMesa context could not be made";
    }
};

// --- GL against Cairo ---------------------------------------------------------------------

TEST_F(GlCanvasTest, ClipMatchesCairo) {
    expect_matches_cairo("clip_rects", clip_rects(), options());
    expect_matches_cairo("clip_rotated", clip_rotated(), options());
}

TEST_F(GlCanvasTest, LayersMatchCairo) {
    expect_matches_cairo("layers", layers(), options());
    expect_matches_cairo("layers_transparent", layers(), options(Color::transparent()));
}

TEST_F(GlCanvasTest, TextMatchesCairo) {
    if (dejavu() == nullptr) GTEST_SKIP() << "install fonts-dejavu-core";
    expect_matches_cairo("text", text_scene(), options());
}

TEST_F(GlCanvasTest, ImagesMatchCairo) {
    expect_matches_cairo("image_nearest", image_scene(ImageFilter::kNearest), options());
    expect_matches_cairo("image_bilinear", image_scene(ImageFilter::kBilinear), options());
}

TEST_F(GlCanvasTest, SceneMatchesCairo) { expect_matches_cairo("svg", svg_scene(), options()); }

TEST_F(GlCanvasTest, PaintsMatchCairo) {
    expect_matches_cairo("paints", paints_scene(), options());
}

// --- What the calls mean ------------------------------------------------------------------

TEST_F(GlCanvasTest, ClipKeepsInsideAndRestoreRemovesIt) {
    probe_both(clip_rects(), options(), [](const Pixmap& px) {
        expect_near(px.at(50, 30), kBlue8, 0, "inside both clips");
        expect_near(px.at(40, 20), kBlue8, 0, "the intersection's first pixel");
        expect_near(px.at(79, 59), kBlue8, 0, "the intersection's last pixel");
        expect_near(px.at(30, 30), kWhite8, 0, "inside the first clip only");
        expect_near(px.at(90, 30), kWhite8, 0, "inside the second clip only");
        expect_near(px.at(50, 70), kWhite8, 0, "inside the first clip only, below");
        expect_near(px.at(80, 40), kWhite8, 0, "just right of the intersection");
        expect_near(px.at(5, 5), kRed8, 0, "drawn after restore: no clip");
    });
}

TEST_F(GlCanvasTest, MaskedLayerIsColourTimesMask) {
    // Transparent background, so a pixel is the premultiplied layer × mask itself. An alpha
    // mask: colour ignored, alpha 0.25; an isolated layer at opacity 0.5 whose two
    // overlapping squares composite together first; and a luminance mask (grey 128 on
    // [0, 40), white on [40, 80), nothing beyond) given in the canvas coordinates at
    // save_layer: translated by 10.
    Canvas c(kSize, kSize);
    Canvas alpha(kSize, kSize);
    alpha.fill(rect_path(0, 50, 50, 50), SolidPaint{Color{1, 0, 0, 0.25f}});
    c.save_layer(LayerOptions{1.0f, mask_from(Mask::Kind::kAlpha, alpha)});
    c.fill(rect_path(0, 50, 50, 50), kBlue);
    c.restore();
    c.save_layer(0.5f);
    c.fill(rect_path(60, 60, 30, 30), kBlue);
    c.fill(rect_path(70, 70, 30, 30), kBlue);
    c.restore();
    Canvas mask(kSize, kSize);
    const float grey = 128.0f / 255.0f;
    mask.fill(rect_path(0, 0, 40, 100), SolidPaint{Color{grey, grey, grey, 1}});
    mask.fill(rect_path(40, 0, 40, 100), SolidPaint{Color::white()});
    c.translate(10, 0);
    c.save_layer(LayerOptions{1.0f, mask_from(Mask::Kind::kLuminance, mask)});
    c.translate(-10, 0);
    c.fill(rect_path(0, 0, 100, 50), kBlue);
    c.restore();
    const Scene scene = c.finish();
    probe_both(scene, options(Color::transparent()), [](const Pixmap& px) {
        expect_near(px.at(5, 25), Rgba8{0, 0, 0, 0}, 0, "left of the moved mask");
        expect_near(px.at(30, 25), Rgba8{0, 0, 128, 128}, 1, "blue × grey luminance");
        expect_near(px.at(70, 25), kBlue8, 1, "blue × white");
        expect_near(px.at(95, 25), Rgba8{0, 0, 0, 0}, 0, "past the mask's content");
        expect_near(px.at(25, 75), Rgba8{0, 0, 64, 64}, 1, "blue × alpha 0.25");
        expect_near(px.at(65, 65), Rgba8{0, 0, 128, 128}, 1, "layer at 0.5");
        expect_near(px.at(80, 80), Rgba8{0, 0, 128, 128}, 1, "overlap: isolated, still 0.5");
    });
}

// Dark pixels (any channel under 128) inside and outside `box` (grown by `margin`).
struct InkCount {
    int inside = 0;
    int outside = 0;
};

InkCount count_ink(const Pixmap& px, const Rect& box, float margin) {
    InkCount n;
    const Rect grown = box.outset(margin);
    for (int y = 0; y < px.height(); ++y) {
        for (int x = 0; x < px.width(); ++x) {
            const Rgba8 p = px.at(x, y);
            if (std::min({p.r, p.g, p.b}) >= 128) continue;
            const Point centre{static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f};
            (grown.contains(centre) ? n.inside : n.outside)++;
        }
    }
    return n;
}

TEST_F(GlCanvasTest, TextInkLiesInTheAdvanceBox) {
    if (dejavu() == nullptr) GTEST_SKIP() << "install fonts-dejavu-core";
    const Point origin{8, 60};
    const TextMetrics m = Canvas::measure_text("Hamburg", dejavu(), 22);
    ASSERT_GT(m.advance, 40.0f);
    Rect box = m.logical_bounds;
    box = Rect::from_ltrb(box.left + origin.x, box.top + origin.y, box.right + origin.x,
                          box.bottom + origin.y);
    Canvas c(kSize, kSize);
    c.draw_text("Hamburg", dejavu(), 22, origin, SolidPaint{});
    const Scene scene = c.finish();
    for (TextMode mode : {TextMode::kOutline, TextMode::kAuto}) {
        probe_both(scene, options(Color::white(), mode), [&](const Pixmap& px) {
            const InkCount n = count_ink(px, box, 1.0f);
            EXPECT_GT(n.inside, 100);
            EXPECT_EQ(n.outside, 0);
        });
    }
}

// The rightmost column holding ink, -1 for none.
int right_ink_edge(const Pixmap& px) {
    int edge = -1;
    for (int y = 0; y < px.height(); ++y) {
        for (int x = 0; x < px.width(); ++x) {
            const Rgba8 p = px.at(x, y);
            if (std::min({p.r, p.g, p.b}) < 128) edge = std::max(edge, x);
        }
    }
    return edge;
}

TEST_F(GlCanvasTest, KerningPullsVTowardsA) {
    if (dejavu() == nullptr) GTEST_SKIP() << "install fonts-dejavu-core";
    // "AV" shaped together against "A" and "V" drawn apart at A's own advance.
    Canvas kerned(kSize, kSize);
    kerned.draw_text("AV", dejavu(), 40, {5, 60}, SolidPaint{});
    Canvas apart(kSize, kSize);
    apart.draw_text("A", dejavu(), 40, {5, 60}, SolidPaint{});
    const float a = Canvas::measure_text("A", dejavu(), 40).advance;
    apart.draw_text("V", dejavu(), 40, {5 + a, 60}, SolidPaint{});
    const Pair k = render_both(kerned.finish(), options());
    const Pair p = render_both(apart.finish(), options());
    // DejaVu kerns AV by about 0.07 em: 2.8 px at 40 px.
    EXPECT_LE(right_ink_edge(k.gl), right_ink_edge(p.gl) - 2);
    EXPECT_LE(right_ink_edge(k.cairo), right_ink_edge(p.cairo) - 2);
}

TEST_F(GlCanvasTest, ImagePixelsLandInTheirCells) {
    const std::shared_ptr<const Pixmap> image = four_by_four();
    for (ImageFilter f : {ImageFilter::kNearest, ImageFilter::kBilinear, ImageFilter::kSmooth}) {
        SCOPED_TRACE(static_cast<int>(f));
        // Filtered samples at a texel's centre come out up to 4 levels off in both renderers
        // (their interpolation weights are quantised); nearest is exact.
        const int tol = f == ImageFilter::kNearest ? 1 : 4;
        probe_both(image_scene(f), options(), [&](const Pixmap& px) {
            for (int j = 0; j < 4; ++j) {
                for (int i = 0; i < 4; ++i) {
                    // A cell's centre (15 px cells from 20): every filter gives the texel.
                    expect_near(px.at(20 + 15 * i + 7, 20 + 15 * j + 7), image->at(i, j), tol,
                                "cell " + std::to_string(i) + "," + std::to_string(j));
                }
            }
            // The edge pixels are padded, not faded into the background.
            expect_near(px.at(20, 27), image->at(0, 0), tol, "left edge");
            expect_near(px.at(79, 72), image->at(3, 3), tol, "right edge");
            expect_near(px.at(19, 50), kWhite8, 0, "left of the image");
            expect_near(px.at(50, 80), kWhite8, 0, "below the image");
        });
    }
    // Nearest keeps a cell's colour up to its edge; bilinear blends across it.
    const Pair nearest = render_both(image_scene(ImageFilter::kNearest), options());
    expect_near(nearest.gl.at(34, 27), image->at(0, 0), 0, "nearest at the cell's last pixel");
    const Pair bilinear = render_both(image_scene(ImageFilter::kBilinear), options());
    EXPECT_GT(std::abs(bilinear.gl.at(34, 27).r - image->at(0, 0).r), 10);
}

TEST_F(GlCanvasTest, ImageMinifiedSmoothlyAverages) {
    // A one-pixel checkerboard of 64 × 64 drawn into 16 × 16: kSmooth averages it to grey.
    auto board = std::make_shared<Pixmap>(64, 64);
    for (int y = 0; y < 64; ++y) {
        for (int x = 0; x < 64; ++x) {
            board->at(x, y) = (x + y) % 2 == 0 ? kWhite8 : Rgba8{0, 0, 0, 255};
        }
    }
    Canvas c(kSize, kSize);
    c.draw_image(board, Rect::from_xywh(40, 40, 16, 16), ImageFilter::kSmooth);
    probe_both(c.finish(), options(), [](const Pixmap& px) {
        for (int y = 42; y < 54; y += 3) {
            for (int x = 42; x < 54; x += 3) {
                EXPECT_NEAR(px.at(x, y).r, 128, 12) << x << "," << y;
            }
        }
    });
}

TEST_F(GlCanvasTest, SceneIsDrawnUnderTheTransformAndClip) {
    probe_both(svg_scene(), options(), [](const Pixmap& px) {
        // The SVG's red [0, 10]² at 2× from (20, 20): [20, 40]².
        expect_near(px.at(30, 30), kRed8, 0, "the scaled rect");
        expect_near(px.at(19, 30), kWhite8, 0, "left of it");
        // The third copy at (0, 60) is clipped to x < 20: its rect and the top left of its
        // ring (centre (25, 85), radii 10 to 14, clear of the triangle) are kept, the top of
        // the ring is cut.
        expect_near(px.at(5, 65), kRed8, 0, "the clipped copy's rect");
        expect_near(px.at(16, 76), Rgba8{0, 170, 0, 255}, 1, "the clipped copy's ring");
        expect_near(px.at(25, 73), kWhite8, 0, "the ring outside the clip");
    });
}

TEST_F(GlCanvasTest, DashesLeaveGapsThroughCanvas) {
    Canvas c(kSize, kSize);
    StrokeStyle dashed;
    dashed.width = 10;
    dashed.dashes = {20, 20};
    c.stroke(*PathBuilder().move_to({0, 50}).line_to({100, 50}).finish(), kBlue, dashed);
    probe_both(c.finish(), options(), [](const Pixmap& px) {
        expect_near(px.at(10, 50), kBlue8, 0, "first dash");
        expect_near(px.at(30, 50), kWhite8, 0, "first gap");
        expect_near(px.at(50, 47), kBlue8, 0, "second dash");
        expect_near(px.at(50, 56), kWhite8, 0, "beside the stroke");
    });
}

}  // namespace
}  // namespace vellum
