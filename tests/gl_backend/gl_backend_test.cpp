// The GL backend against the Cairo reference (same run, tolerance table below) and pixel probes
// that hold exactly in every AA mode, on both the OSMesa and the EGL (surfaceless) contexts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <numbers>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "gl_tolerance.h"
#include "vellum/cairo_ref/cairo_renderer.h"
#include "vellum/gl_backend/gl_renderer.h"
#include "vellum/image/diff.h"
#include "vellum/image/png.h"
#include "vellum/scene/canvas.h"
#include "vellum/vector/path_builder.h"

// Mesa's OSMesa keeps ~640 bytes of per-context framebuffer state past OSMesaDestroyContext
// (seen with Mesa 22.3 under LeakSanitizer); it is not ours, so the ASan build suppresses it.
// LeakSanitizer calls this hook when it exists; other builds ignore it.
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }

namespace vellum {
namespace {

using test::aa_name;
using test::Tolerance;
using test::tolerance_for;

// One renderer per context kind for the whole binary: contexts are slow to make on llvmpipe.
// Null when the kind cannot be made here (EGL without a display).
GlRenderer* renderer_for(GlContextKind kind) {
    static std::map<GlContextKind, std::unique_ptr<GlRenderer>> renderers;
    static std::map<GlContextKind, std::string> errors;
    auto it = renderers.find(kind);
    if (it != renderers.end()) return it->second.get();
    auto made = GlRenderer::create(kind);
    GlRenderer* raw = nullptr;
    if (made) {
        raw = made.value().get();
        renderers[kind] = std::move(made.value());
    } else {
        renderers[kind] = nullptr;
        errors[kind] = made.error().message;
    }
    return raw;
}

const char* kind_name(GlContextKind k) { return k == GlContextKind::kEgl ? "Egl" : "OsMesa"; }
std::string out_dir() {
    std::string dir = std::string(VELLUM_TEST_OUT_DIR) + "/gl_backend";
    std::filesystem::create_directories(dir);
    return dir;
}

// Where the largest channel difference is, for failure messages.
std::string worst_pixel(const Pixmap& ref, const Pixmap& out) {
    int best = -1, bx = 0, by = 0;
    for (int y = 0; y < std::min(ref.height(), out.height()); ++y) {
        for (int x = 0; x < std::min(ref.width(), out.width()); ++x) {
            const Rgba8 a = ref.at(x, y), b = out.at(x, y);
            const int d = std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b),
                                    std::abs(a.a - b.a)});
            if (d > best) {
                best = d;
                bx = x;
                by = y;
            }
        }
    }
    if (best < 0) return "none";
    const Rgba8 a = ref.at(bx, by), b = out.at(bx, by);
    // Built from a std::string, not "(" + string: GCC 12 warns falsely on that (-Wrestrict).
    return std::string("(") + std::to_string(bx) + "," + std::to_string(by) + ") ref " +
           std::to_string(a.r) + "/" + std::to_string(a.g) + "/" + std::to_string(a.b) + "/" +
           std::to_string(a.a) + " out " + std::to_string(b.r) + "/" + std::to_string(b.g) + "/" +
           std::to_string(b.b) + "/" + std::to_string(b.a);
}

class GlTest : public ::testing::TestWithParam<std::tuple<GlContextKind, Antialias>> {
  protected:
    void SetUp() override {
        renderer_ = renderer_for(kind());
        if (renderer_ == nullptr) {
            if (kind() == GlContextKind::kEgl) GTEST_SKIP() << "no EGL display here";
            FAIL() << "OSMesa context could not be made";
        }
    }
    GlContextKind kind() const { return std::get<0>(GetParam()); }
    Antialias aa() const { return std::get<1>(GetParam()); }

    RenderOptions options(int w, int h) const {
        RenderOptions o;
        o.width_px = w;
        o.height_px = h;
        o.antialias = aa();
        o.background = Color::white();
        return o;
    }

    Pixmap render(const Scene& scene, int w, int h) {
        auto result = renderer_->render(scene, options(w, h));
        EXPECT_TRUE(result.ok()) << (result.ok() ? "" : result.error().message);
        return result.ok() ? std::move(result.value()) : Pixmap(w, h);
    }

    // Renders with GL and Cairo and checks the tolerance; writes out/ref/diff PNGs on failure.
    void compare_with_cairo(const std::string& name, const Scene& scene, int w, int h) {
        const Pixmap out = render(scene, w, h);
        CairoRenderer cairo;
        auto ref = cairo.render(scene, options(w, h));
        ASSERT_TRUE(ref.ok()) << ref.error().message;
        const Tolerance tol = tolerance_for(aa());
        const DiffStats d = compare_images(*ref, out, tol.threshold);
        const double edge_percent =
            100.0 * static_cast<double>(d.edge_pixels_over) / static_cast<double>(d.pixel_count);
        const bool ok = d.interior_pixels_over == 0 && d.mean_abs_diff <= tol.max_mean &&
                        edge_percent <= tol.max_edge_percent;
        EXPECT_TRUE(ok) << name << ": interior over " << d.interior_pixels_over << ", edge over "
                        << edge_percent << "%, mean " << d.mean_abs_diff << ", max "
                        << d.max_channel_diff << " at " << worst_pixel(*ref, out) << " (cairo "
                        << cairo_version_string() << ", " << renderer_->description() << ")";
        RecordProperty("mean_abs_diff", std::to_string(d.mean_abs_diff));
        RecordProperty("max_channel_diff", std::to_string(d.max_channel_diff));
        RecordProperty("worst", worst_pixel(*ref, out));
        // VELLUM_TEST_DUMP=1 keeps the images of passing cases too, for looking.
        if (!ok || std::getenv("VELLUM_TEST_DUMP") != nullptr) {
            const std::string base =
                out_dir() + "/" + name + "_" + kind_name(kind()) + aa_name(aa());
            (void)write_png(out, base + "_out.png");
            (void)write_png(*ref, base + "_ref.png");
            (void)write_png(diff_image(*ref, out), base + "_diff.png");
        }
    }

    GlRenderer* renderer_ = nullptr;
};

Path rect(float x, float y, float w, float h) {
    return *PathBuilder().add_rect(Rect::from_xywh(x, y, w, h)).finish();
}

// A pentagram: its centre has winding 2 (filled under nonzero, a hole under even-odd).
Path pentagram(Point c, float r) {
    PathBuilder b;
    for (int i = 0; i < 5; ++i) {
        const double a =
            -std::numbers::pi / 2 + static_cast<double>(i) * 4.0 * std::numbers::pi / 5;
        const Point p{c.x + r * static_cast<float>(std::cos(a)),
                      c.y + r * static_cast<float>(std::sin(a))};
        if (i == 0) {
            b.move_to(p);
        } else {
            b.line_to(p);
        }
    }
    return *b.close().finish();
}

const Color kRed{1, 0, 0, 1};
const Color kBlue{0, 0, 1, 1};
constexpr Rgba8 kWhite8{255, 255, 255, 255};
constexpr Rgba8 kRed8{255, 0, 0, 255};

TEST_P(GlTest, DescriptionNamesTheRenderer) { EXPECT_FALSE(renderer_->description().empty()); }

TEST_P(GlTest, PixelAlignedRectEqualsCairoExactly) {
    Canvas canvas(64, 48);
    canvas.fill(rect(8, 4, 40, 30), SolidPaint{Color{0.2f, 0.4f, 0.6f, 1}});
    const Scene scene = canvas.finish();
    const Pixmap out = render(scene, 64, 48);
    CairoRenderer cairo;
    auto ref = cairo.render(scene, options(64, 48));
    ASSERT_TRUE(ref.ok());
    // Zero difference: a pixel-aligned opaque rect has no partial pixels in any AA mode.
    EXPECT_EQ(compare_images(*ref, out, 0).max_channel_diff, 0);
    EXPECT_EQ(out.at(8, 4), (Rgba8{51, 102, 153, 255}));
    EXPECT_EQ(out.at(7, 4), kWhite8);
    EXPECT_EQ(out.at(47, 33), (Rgba8{51, 102, 153, 255}));
    EXPECT_EQ(out.at(48, 33), kWhite8);
    EXPECT_EQ(out.at(47, 34), kWhite8);
}

TEST_P(GlTest, YPointsDownAndRowZeroIsTheTop) {
    Canvas canvas(16, 16);
    canvas.fill(rect(0, 0, 16, 2), SolidPaint{kRed});
    const Pixmap out = render(canvas.finish(), 16, 16);
    EXPECT_EQ(out.at(5, 0), kRed8);
    EXPECT_EQ(out.at(5, 1), kRed8);
    EXPECT_EQ(out.at(5, 2), kWhite8);
    EXPECT_EQ(out.at(5, 15), kWhite8);
}

TEST_P(GlTest, FillRulesDecideTheStarCentre) {
    for (FillRule rule : {FillRule::kNonZero, FillRule::kEvenOdd}) {
        Canvas canvas(100, 100);
        canvas.fill(pentagram({50, 50}, 45), SolidPaint{kRed}, rule);
        const Pixmap out = render(canvas.finish(), 100, 100);
        // The centre pixel is ~14 px from every edge: exact in every AA mode.
        EXPECT_EQ(out.at(50, 50), rule == FillRule::kNonZero ? kRed8 : kWhite8);
        // Inside a tip (winding 1) both rules fill.
        EXPECT_EQ(out.at(50, 15), kRed8);
        EXPECT_EQ(out.at(2, 2), kWhite8);
    }
}

TEST_P(GlTest, CoincidentContoursBeyondTheStencilLimitStillFill) {
    // 128 and 256 windings read as 0 modulo 128 in a 7-bit stencil; they must still fill.
    for (int count : {128, 255, 256}) {
        PathBuilder b;
        for (int i = 0; i < count; ++i) b.add_rect(Rect::from_xywh(4, 4, 24, 24));
        const Path path = *b.finish();
        for (FillRule rule : {FillRule::kNonZero, FillRule::kEvenOdd}) {
            Canvas canvas(32, 32);
            canvas.fill(path, SolidPaint{kRed}, rule);
            const Pixmap out = render(canvas.finish(), 32, 32);
            const bool filled = rule == FillRule::kNonZero || count % 2 == 1;
            EXPECT_EQ(out.at(16, 16), filled ? kRed8 : kWhite8) << count << " contours";
            EXPECT_EQ(out.at(2, 2), kWhite8);
        }
    }
}

TEST_P(GlTest, JoinsShapeTheOuterCorner) {
    // Right-angle corner at (100, 100), width 20: the outer corner square is [100,110]².
    const Path path =
        *PathBuilder().move_to({40, 100}).line_to({100, 100}).line_to({100, 40}).finish();
    for (LineJoin join : {LineJoin::kMiter, LineJoin::kRound, LineJoin::kBevel}) {
        Canvas canvas(128, 128);
        StrokeStyle style;
        style.width = 20;
        style.join = join;
        canvas.stroke(path, SolidPaint{kRed}, style);
        const Pixmap out = render(canvas.finish(), 128, 128);
        // Pixel (106,106) lies wholly inside the round join's disc and wholly outside the
        // bevel's x + y = 210 cut; (108,108) is wholly outside the disc.
        EXPECT_EQ(out.at(106, 106), join == LineJoin::kBevel ? kWhite8 : kRed8);
        EXPECT_EQ(out.at(108, 108), join == LineJoin::kMiter ? kRed8 : kWhite8);
        EXPECT_EQ(out.at(95, 95), kRed8);
    }
}

TEST_P(GlTest, DashPhaseFollowsTheOffset) {
    Canvas canvas(220, 100);
    StrokeStyle style;
    style.width = 10;
    style.dashes = {20, 10};
    style.dash_offset = 5;
    canvas.stroke(*PathBuilder().move_to({10, 50}).line_to({200, 50}).finish(), SolidPaint{kRed},
                  style);
    const Pixmap out = render(canvas.finish(), 220, 100);
    // On 10–25, off 25–35, on 35–55, off 55–65: probes ≥ 2 px from every dash end.
    EXPECT_EQ(out.at(17, 50), kRed8);
    EXPECT_EQ(out.at(29, 50), kWhite8);
    EXPECT_EQ(out.at(44, 50), kRed8);
    EXPECT_EQ(out.at(59, 50), kWhite8);
}

TEST_P(GlTest, TranslucentStrokeBlendsOnceWhereItCrossesItself) {
    Canvas canvas(100, 100);
    StrokeStyle style;
    style.width = 10;
    canvas.stroke(*PathBuilder()
                       .move_to({10, 50})
                       .line_to({90, 50})
                       .move_to({50, 10})
                       .line_to({50, 90})
                       .finish(),
                  SolidPaint{Color{0, 0, 0, 0.5f}}, style);
    const Pixmap out = render(canvas.finish(), 100, 100);
    // Crossing and arm: the same single blend of 50 % black over white.
    EXPECT_EQ(out.at(50, 50), out.at(30, 50));
    EXPECT_NEAR(out.at(50, 50).r, 128, 1);
}

TEST_P(GlTest, OpacityGroupIsIsolated) {
    Canvas canvas(100, 100);
    canvas.save_layer(0.5f);
    canvas.fill(rect(10, 10, 50, 50), SolidPaint{kRed});
    canvas.fill(rect(40, 40, 50, 50), SolidPaint{kRed});
    canvas.restore();
    const Pixmap out = render(canvas.finish(), 100, 100);
    // Overlap and single coverage look the same: the children blended before the opacity.
    EXPECT_EQ(out.at(50, 50), out.at(20, 20));
    EXPECT_NEAR(out.at(50, 50).g, 128, 1);
    EXPECT_EQ(out.at(5, 5), kWhite8);
}

// Regression (masking helper, fuzzing round): a rect under scale(1e30) crashed the coverage
// accumulation (out-of-range float → int), and a circle under it took minutes (the flattener's
// checked search at the segment cap; the convex fan of 262,144 target-wide triangles). Cairo is
// no reference here: its 24.8 fixed point overflows, so the expected pixels are exact probes.
TEST_P(GlTest, AbsurdCoordinatesRenderExactlyWhereTheyAreVisible) {
    const auto shape_under = [](Path path, Transform t) {
        Scene scene;
        scene.width = 100;
        scene.height = 100;
        Shape shape;
        shape.path = std::make_shared<const Path>(std::move(path));
        shape.fill = FillStyle{SolidPaint{kRed}};
        Group g;
        g.transform = t;
        g.children.push_back(Node{std::move(shape)});
        scene.root.children.push_back(Node{std::move(g)});
        return scene;
    };
    // The whole target lies inside the rect and inside the circle (centre 1e30, radius 1e31).
    for (const Scene& scene : {shape_under(rect(0, 0, 10, 10), Transform::scale(1e30, 1e30)),
                               shape_under(*PathBuilder().add_ellipse({1, 1}, {10, 10}).finish(),
                                           Transform::scale(1e30, 1e30))}) {
        const Pixmap out = render(scene, 100, 100);
        EXPECT_EQ(out.at(0, 0), kRed8);
        EXPECT_EQ(out.at(50, 50), kRed8);
        EXPECT_EQ(out.at(99, 99), kRed8);
    }
    // A half plane whose far corners are 1e31 px away: its visible edge stays at x = 50.
    const Scene half =
        shape_under(*PathBuilder().add_rect(Rect::from_ltrb(-1e31f, -1e31f, 50.0f, 1e31f)).finish(),
                    Transform());
    const Pixmap out = render(half, 100, 100);
    EXPECT_EQ(out.at(49, 50), kRed8);
    EXPECT_EQ(out.at(50, 50), kWhite8);
    EXPECT_EQ(out.at(0, 99), kRed8);
}

TEST_P(GlTest, RejectsAnEmptySize) {
    RenderOptions o = options(0, 10);
    EXPECT_FALSE(renderer_->render(Scene{}, o).ok());
}

// Golden scenes against Cairo.
TEST_P(GlTest, GoldenShapes) {
    Canvas canvas(160, 120);
    canvas.fill(rect(10.3f, 10.6f, 50.5f, 30.2f), SolidPaint{Color{0.1f, 0.5f, 0.2f, 1}});
    canvas.fill(*PathBuilder().add_ellipse({110, 40}, {35, 25}).finish(),
                SolidPaint{Color{0.8f, 0.2f, 0.1f, 1}});
    canvas.fill(pentagram({40, 85}, 30), SolidPaint{kBlue}, FillRule::kNonZero);
    canvas.fill(pentagram({110, 85}, 30), SolidPaint{kBlue}, FillRule::kEvenOdd);
    compare_with_cairo("shapes", canvas.finish(), 160, 120);
}

TEST_P(GlTest, GoldenTranslucentOverlaps) {
    Canvas canvas(120, 120);
    canvas.fill(*PathBuilder().add_ellipse({45, 45}, {35, 35}).finish(),
                SolidPaint{Color{1, 0, 0, 0.6f}});
    canvas.fill(*PathBuilder().add_ellipse({75, 45}, {35, 35}).finish(),
                SolidPaint{Color{0, 1, 0, 0.6f}});
    canvas.fill(*PathBuilder().add_ellipse({60, 75}, {35, 35}).finish(),
                SolidPaint{Color{0, 0, 1, 0.6f}});
    canvas.fill(
        *PathBuilder().move_to({5, 110}).line_to({60, 60}).line_to({115, 115}).close().finish(),
        SolidPaint{Color{0.5f, 0, 0.5f, 0.5f}});
    compare_with_cairo("translucent", canvas.finish(), 120, 120);
}

TEST_P(GlTest, GoldenStrokesEveryJoinAndCap) {
    Canvas canvas(200, 180);
    const LineJoin joins[] = {LineJoin::kMiter, LineJoin::kRound, LineJoin::kBevel};
    const LineCap caps[] = {LineCap::kButt, LineCap::kRound, LineCap::kSquare};
    for (int j = 0; j < 3; ++j) {
        for (int c = 0; c < 3; ++c) {
            const float x = 15.0f + 62.0f * static_cast<float>(c);
            const float y = 15.0f + 55.0f * static_cast<float>(j);
            StrokeStyle style;
            style.width = 7;
            style.join = joins[j];
            style.cap = caps[c];
            canvas.stroke(*PathBuilder()
                               .move_to({x, y + 30})
                               .line_to({x + 20, y})
                               .cubic_to({x + 30, y + 40}, {x + 40, y - 5}, {x + 45, y + 30})
                               .finish(),
                          SolidPaint{Color{0.1f, 0.1f, 0.5f, 0.8f}}, style);
        }
    }
    compare_with_cairo("strokes", canvas.finish(), 200, 180);
}

TEST_P(GlTest, GoldenDashes) {
    Canvas canvas(160, 100);
    StrokeStyle style;
    style.width = 4;
    style.cap = LineCap::kRound;
    style.dashes = {12, 6, 2, 6};
    style.dash_offset = 3;
    canvas.stroke(*PathBuilder().add_ellipse({80, 50}, {60, 35}).finish(),
                  SolidPaint{Color{0, 0, 0, 1}}, style);
    compare_with_cairo("dashes", canvas.finish(), 160, 100);
}

TEST_P(GlTest, GoldenGroupsAndTransforms) {
    Canvas canvas(140, 140);
    canvas.save_layer(0.6f);
    canvas.fill(rect(10, 10, 70, 70), SolidPaint{kRed});
    canvas.save_layer(0.5f);
    canvas.fill(*PathBuilder().add_ellipse({70, 70}, {40, 30}).finish(), SolidPaint{kBlue});
    canvas.restore();
    canvas.restore();
    canvas.save();
    canvas.translate(100, 100);
    canvas.rotate(0.5f);
    canvas.scale(1.5f, 0.75f);
    canvas.fill(rect(-15, -15, 30, 30), SolidPaint{Color{0, 0.6f, 0.2f, 0.9f}});
    canvas.restore();
    compare_with_cairo("groups", canvas.finish(), 140, 140);
}

INSTANTIATE_TEST_SUITE_P(
    Contexts, GlTest,
    ::testing::Combine(::testing::Values(GlContextKind::kOsMesa, GlContextKind::kEgl),
                       ::testing::Values(Antialias::kAnalytic, Antialias::kMsaa, Antialias::kNone)),
    [](const ::testing::TestParamInfo<GlTest::ParamType>& p) {
        return std::string(kind_name(std::get<0>(p.param))) + aa_name(std::get<1>(p.param));
    });

TEST(GlGpuMask, FanFootprintMaskMatchesCairo) {
    // The GPU fan-footprint mask (the default on hardware GL; llvmpipe picks the CPU mask), forced
    // through VELLUM_GL_MASK so both mask paths are tested here.
    setenv("VELLUM_GL_MASK", "gpu", 1);
    auto made = GlRenderer::create(GlContextKind::kOsMesa);
    unsetenv("VELLUM_GL_MASK");
    ASSERT_TRUE(made.ok()) << made.error().message;
    Canvas canvas(160, 120);
    canvas.fill(*PathBuilder().add_ellipse({50, 40}, {35, 25}).finish(),
                SolidPaint{Color{0.8f, 0.2f, 0.1f, 0.7f}});
    canvas.fill(pentagram({40, 85}, 30), SolidPaint{kBlue}, FillRule::kNonZero);
    canvas.fill(pentagram({110, 85}, 30), SolidPaint{kBlue}, FillRule::kEvenOdd);
    StrokeStyle style;
    style.width = 6;
    style.join = LineJoin::kRound;
    canvas.stroke(
        *PathBuilder().move_to({100, 10}).cubic_to({160, 20}, {90, 60}, {150, 50}).finish(),
        SolidPaint{Color{0, 0.5f, 0, 0.8f}}, style);
    const Scene scene = canvas.finish();
    RenderOptions o;
    o.width_px = 160;
    o.height_px = 120;
    o.background = Color::white();
    auto out = (*made)->render(scene, o);
    ASSERT_TRUE(out.ok()) << out.error().message;
    CairoRenderer cairo;
    auto ref = cairo.render(scene, o);
    ASSERT_TRUE(ref.ok());
    const Tolerance tol = tolerance_for(Antialias::kAnalytic);
    const DiffStats d = compare_images(*ref, *out, tol.threshold);
    EXPECT_EQ(d.interior_pixels_over, 0);
    EXPECT_LE(d.mean_abs_diff, tol.max_mean) << worst_pixel(*ref, *out);
    // Same probes as the fill-rule test: exact away from edges.
    EXPECT_EQ(out->at(40, 85), (Rgba8{0, 0, 255, 255}));
    EXPECT_EQ(out->at(110, 85), kWhite8);
}

TEST(GlRenderToPng, TilesBeyondTheFramebufferLimit) {
    GlRenderer* renderer = renderer_for(GlContextKind::kOsMesa);
    ASSERT_NE(renderer, nullptr);
    // 20000 px is past llvmpipe's 16384 limit: render() refuses, render_to_png tiles (8192 px
    // tiles, so x = 8192 and 16384 are tile seams).
    Canvas canvas(20000, 8);
    canvas.fill(rect(8180, 2, 24, 4), SolidPaint{kRed});
    canvas.fill(rect(16380.5f, 0, 8, 8), SolidPaint{kBlue});
    const Scene scene = canvas.finish();
    RenderOptions o;
    o.width_px = 20000;
    o.height_px = 8;
    o.background = Color::white();
    auto direct = renderer->render(scene, o);
    ASSERT_FALSE(direct.ok());
    EXPECT_EQ(direct.error().code, ErrorCode::kLimit);
    const std::string path = out_dir() + "/tiled.png";
    ASSERT_TRUE(renderer->render_to_png(scene, o, path).ok());
    auto back = read_png(path);
    ASSERT_TRUE(back.ok()) << back.error().message;
    ASSERT_EQ(back->width(), 20000);
    ASSERT_EQ(back->height(), 8);
    for (int x : {8180, 8191, 8192, 8203}) EXPECT_EQ(back->at(x, 3), kRed8) << x;
    EXPECT_EQ(back->at(8179, 3), kWhite8);
    EXPECT_EQ(back->at(8204, 3), kWhite8);
    // Half-covered column at the seam-side edge, full blue after it.
    EXPECT_EQ(back->at(16381, 0), (Rgba8{0, 0, 255, 255}));
    EXPECT_EQ(back->at(16387, 7), (Rgba8{0, 0, 255, 255}));
    EXPECT_NEAR(back->at(16380, 4).r, 128, 2);
    EXPECT_EQ(back->at(19999, 7), kWhite8);
}

TEST(GlRenderToPng, ProgressIsMonotoneAndEndsAtOne) {
    // Both paths of render_to_png: tiles across the width (20000 px, past the framebuffer
    // limit) and full-width bands encoded while the next renders (1200 rows: four bands).
    GlRenderer* renderer = renderer_for(GlContextKind::kOsMesa);
    ASSERT_NE(renderer, nullptr);
    for (const auto& [w, h] : {std::pair{20000, 8}, std::pair{64, 1200}}) {
        Canvas canvas(static_cast<float>(w), static_cast<float>(h));
        canvas.fill(rect(1, 1, static_cast<float>(w) - 2, static_cast<float>(h) - 2),
                    SolidPaint{kRed});
        const Scene scene = canvas.finish();
        RenderOptions o;
        o.width_px = w;
        o.height_px = h;
        std::vector<double> seen;
        o.progress = [&seen](double f) { seen.push_back(f); };
        ASSERT_TRUE(renderer->render_to_png(scene, o, out_dir() + "/progress.png").ok());
        ASSERT_GE(seen.size(), 3u) << w << "x" << h << ": one call per tile and the end";
        for (std::size_t i = 0; i < seen.size(); ++i) {
            EXPECT_GE(seen[i], 0.0);
            EXPECT_LE(seen[i], 1.0);
            if (i > 0) {
                EXPECT_GE(seen[i], seen[i - 1]) << i;
            }
            // 1 means complete, so it comes only last.
            if (i + 1 < seen.size()) {
                EXPECT_LT(seen[i], 1.0) << i;
            }
        }
        EXPECT_EQ(seen.back(), 1.0);
        // A frame rendered whole (render) does not report.
        seen.clear();
        o.width_px = o.height_px = 16;
        ASSERT_TRUE(renderer->render(scene, o).ok());
        EXPECT_TRUE(seen.empty());
    }
}

TEST(GlRenderToPng, FailedRenderNeverReportsDone) {
    GlRenderer* renderer = renderer_for(GlContextKind::kOsMesa);
    ASSERT_NE(renderer, nullptr);
    Canvas canvas(64, 64);
    canvas.fill(rect(1, 1, 60, 60), SolidPaint{kRed});
    const Scene scene = canvas.finish();
    RenderOptions o;
    o.width_px = o.height_px = 64;
    double last = -1.0;
    o.progress = [&last](double f) { last = f; };
    // A directory that does not exist: the writer fails, and progress must not claim 1.
    EXPECT_FALSE(renderer->render_to_png(scene, o, out_dir() + "/no/such/dir/x.png").ok());
    EXPECT_LT(last, 1.0);
}

TEST(GlRendererCreate, MissingEglDisplayIsAnErrorNotACrash) {
    // With no usable platform EGL must fail cleanly; where it works, it must describe itself.
    auto r = GlRenderer::create(GlContextKind::kEgl);
    if (r.ok()) {
        EXPECT_FALSE((*r)->description().empty());
    } else {
        EXPECT_EQ(r.error().code, ErrorCode::kGl);
    }
}

}  // namespace
}  // namespace vellum
