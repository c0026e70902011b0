// Text in the GL backend (issue #5): atlas text against Cairo's cairo_show_glyphs, outline text
// against cairo_glyph_path, atlas against outline of the same run, and "atlas full" in the
// middle of a frame, all in the same run with the text tolerance class below. Font: DejaVu
// Sans from fonts-dejavu-core (installed in CI; the tests skip without it).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>

#include "gl_plan.h"
#include "gl_text.h"
#include "vellum/cairo_ref/cairo_renderer.h"
#include "vellum/gl_backend/gl_renderer.h"
#include "vellum/image/diff.h"
#include "vellum/image/png.h"
#include "vellum/scene/scene.h"
#include "vellum/text/font.h"
#include "vellum/text/shape.h"
#include "vellum/vector/path_builder.h"

// OSMesa keeps per-context state past its destruction (see gl_backend_test.cpp).
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }

namespace vellum {
namespace {

const std::filesystem::path kDejaVuSans = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

#define REQUIRE_DEJAVU()                                                                        \
    do {                                                                                        \
        if (!std::filesystem::exists(kDejaVuSans)) GTEST_SKIP() << "install fonts-dejavu-core"; \
    } while (0)

// The text tolerance class (docs/architecture.md §5): a pixel is "over" past `threshold`; the mean
// and the share of over pixels are bounded. Each use states why its numbers hold.
struct TextTolerance {
    int threshold;
    double max_mean;
    double max_over_percent;
};

// Atlas vs outline: glyph origins differ by up to 1/8 px in x (quarter-px bins) and the atlas
// blends fractional y linearly between two rows, so edge pixels are off by a fraction of
// their coverage; interiors agree. 14 px text is mostly edge (measured: mean 1.8, 0.3 %).
constexpr TextTolerance kAtlasTolerance{64, 3.0, 1.5};
// Atlas vs cairo_show_glyphs: Cairo 1.16 rounds every glyph origin to a whole pixel in x and
// y (up to 1/2 px), so its edges move by up to half a pixel where ours move by 1/8 (measured:
// mean 4.4, 3.6 % over).
constexpr TextTolerance kShowGlyphsTolerance{64, 6.0, 5.0};
// Outline vs outline (Vellum's glyph paths through the GL mask, Cairo's cairo_glyph_path of the
// same FT_Face): the same unhinted outline, only FreeType's 26.6 rounding in Cairo's copy and
// the two exact-area rasterisers differ: the analytic AA class of gl_backend_test.cpp.
constexpr TextTolerance kOutlineTolerance{16, 0.5, 0.5};

std::string out_dir() {
    std::string dir = std::string(VELLUM_TEST_OUT_DIR) + "/gl_text";
    std::filesystem::create_directories(dir);
    return dir;
}

GlRenderer* shared_renderer() {
    static std::unique_ptr<GlRenderer> r = [] {
        auto made = GlRenderer::create(GlContextKind::kOsMesa);
        return made ? std::move(made.value()) : nullptr;
    }();
    return r.get();
}

// Renderers that draw atlas text as one textured quad per glyph (VELLUM_GL_MASK=gpu: the
// hardware-GL path; software GL composites glyphs on the CPU instead, gl_plan.cpp), with the
// normal glyph page and with a 64 px page that a few dozen 14 px glyphs fill, so a frame of
// more distinct glyphs clears it mid-frame (kFull: flush, upload and continue).
std::unique_ptr<GlRenderer> make_quad_renderer(const char* page) {
    setenv("VELLUM_GL_MASK", "gpu", 1);
    if (page != nullptr) setenv("VELLUM_GL_GLYPH_PAGE", page, 1);
    auto made = GlRenderer::create(GlContextKind::kOsMesa);
    unsetenv("VELLUM_GL_GLYPH_PAGE");
    unsetenv("VELLUM_GL_MASK");
    return made ? std::move(made.value()) : nullptr;
}
GlRenderer* quad_renderer() {
    static std::unique_ptr<GlRenderer> r = make_quad_renderer(nullptr);
    return r.get();
}
GlRenderer* small_page_renderer() {
    static std::unique_ptr<GlRenderer> r = make_quad_renderer("64");
    return r.get();
}
// Software GL's composition with each text run in a strip of its own (VELLUM_GL_TEXT_MERGE=0):
// the default merges consecutive runs of one opaque colour (gl_plan.cpp TextStrip).
GlRenderer* unmerged_renderer() {
    static std::unique_ptr<GlRenderer> r = [] {
        setenv("VELLUM_GL_TEXT_MERGE", "0", 1);
        auto made = GlRenderer::create(GlContextKind::kOsMesa);
        unsetenv("VELLUM_GL_TEXT_MERGE");
        return made ? std::move(made.value()) : nullptr;
    }();
    return r.get();
}

text::FontPtr dejavu() {
    static text::FontPtr font = [] {
        auto f = text::Font::from_file(kDejaVuSans);
        return f ? f.value() : nullptr;
    }();
    return font;
}

// Lines of `size_px` text in black, at fractional origins so every subpixel bin is used.
Scene text_scene(float size_px, int lines, float rotate_deg = 0.0f) {
    Scene scene;
    scene.width = 320;
    scene.height = 200;
    const char* kLines[] = {
        "The quick brown fox jumps over",        "the lazy dog. 0123456789 AVATAR",
        "fi fl ffi: kerning, ligatures & marks", "WAVE Type {[(glyphs)]} @#%&*!?",
        "Sphinx of black quartz, judge my vow",  "Pack my box with five dozen liquor jugs",
        "How vexingly quick daft zebras jump",   "ΑΒΓΔ αβγδ Жизнь ÅÉÎÕÜ çñß",
    };
    for (int i = 0; i < lines; ++i) {
        text::ShapeOptions options;
        options.size_px = size_px;
        const text::GlyphRun glyphs = text::shape(dejavu(), kLines[i % 8], options);
        TextRun run = make_text_run(glyphs, Point{4.3f + 0.37f * static_cast<float>(i),
                                                  size_px * 1.25f * static_cast<float>(i + 1) +
                                                      0.29f * static_cast<float>(i)});
        for (TextGlyph& g : run.glyphs) g.rotate_deg = rotate_deg;
        if (rotate_deg != 0.0f) run.update_outline();
        run.fill = FillStyle{SolidPaint{Color{0.1f, 0.2f, 0.6f, 1.0f}}, FillRule::kNonZero, 1.0f};
        scene.root.children.push_back(Node{std::move(run)});
    }
    return scene;
}

RenderOptions options(TextMode mode) {
    RenderOptions o;
    o.width_px = 320;
    o.height_px = 200;
    o.background = Color::white();
    o.text_mode = mode;
    return o;
}

void expect_within(const Pixmap& ref, const Pixmap& out, const TextTolerance& tol,
                   const std::string& name) {
    const DiffStats d = compare_images(ref, out, tol.threshold);
    const bool ok = d.mean_abs_diff <= tol.max_mean && d.percent_over() <= tol.max_over_percent;
    if (std::getenv("VELLUM_TEXT_TEST_VERBOSE") != nullptr) {
        std::printf("%s: mean %.3f over %.3f %% max %d\n", name.c_str(), d.mean_abs_diff,
                    d.percent_over(), d.max_channel_diff);
    }
    EXPECT_TRUE(ok) << name << ": mean " << d.mean_abs_diff << " (max " << tol.max_mean
                    << "), over " << d.percent_over() << " % (max " << tol.max_over_percent
                    << "), max diff " << d.max_channel_diff << "; cairo " << cairo_version_string()
                    << ", images in " << out_dir();
    if (!ok) {
        const std::string base = out_dir() + "/" + name;
        (void)write_png(out, base + "_out.png");
        (void)write_png(ref, base + "_ref.png");
        (void)write_png(diff_image(ref, out), base + "_diff.png");
    }
}

class GlText : public ::testing::Test {
  protected:
    void SetUp() override {
        REQUIRE_DEJAVU();
        ASSERT_NE(dejavu(), nullptr);
        gl_ = shared_renderer();
        ASSERT_NE(gl_, nullptr) << "OSMesa context could not be made";
    }
    GlRenderer* gl_ = nullptr;
};

TEST_F(GlText, AtlasMatchesCairoShowGlyphs) {
    const Scene scene = text_scene(14.0f, 8);
    auto out = gl_->render(scene, options(TextMode::kAtlas));
    auto ref = CairoRenderer().render(scene, options(TextMode::kAtlas));
    ASSERT_TRUE(out.ok() && ref.ok());
    // Something was drawn: a blank output would pass a loose tolerance against faint text.
    EXPECT_GT(compare_images(Pixmap(320, 200), *ref, 25).pixels_over_threshold, 2000);
    expect_within(*ref, *out, kShowGlyphsTolerance, "atlas_vs_show_glyphs");
    // The reason for the wider class: Cairo's own show_glyphs is further from its glyph
    // outlines than the atlas is.
    auto cairo_outline = CairoRenderer().render(scene, options(TextMode::kOutline));
    ASSERT_TRUE(cairo_outline.ok());
    EXPECT_LT(compare_images(*cairo_outline, *out).mean_abs_diff,
              compare_images(*cairo_outline, *ref).mean_abs_diff);
}

TEST_F(GlText, OutlineMatchesCairoGlyphPath) {
    // Rotated glyphs too: both draw them as outlines about their origins.
    for (float rotate : {0.0f, 20.0f}) {
        const Scene scene = text_scene(18.0f, 6, rotate);
        auto out = gl_->render(scene, options(TextMode::kOutline));
        auto ref = CairoRenderer().render(scene, options(TextMode::kOutline));
        ASSERT_TRUE(out.ok() && ref.ok());
        expect_within(*ref, *out, kOutlineTolerance,
                      "outline_vs_glyph_path_" + std::to_string(static_cast<int>(rotate)));
    }
}

TEST_F(GlText, AtlasMatchesOutlineOfTheSameRun) {
    const Scene scene = text_scene(14.0f, 8);
    auto atlas = gl_->render(scene, options(TextMode::kAtlas));
    auto outline = gl_->render(scene, options(TextMode::kOutline));
    ASSERT_TRUE(atlas.ok() && outline.ok());
    // The two really differ (a different path was taken), but only at edges.
    EXPECT_GT(compare_images(*outline, *atlas, 0).max_channel_diff, 0);
    expect_within(*outline, *atlas, kAtlasTolerance, "atlas_vs_outline");
}

TEST_F(GlText, AutoUsesTheAtlasForSmallTextOnly) {
    const Scene small = text_scene(14.0f, 2);
    auto auto_small = gl_->render(small, options(TextMode::kAuto));
    auto atlas_small = gl_->render(small, options(TextMode::kAtlas));
    ASSERT_TRUE(auto_small.ok() && atlas_small.ok());
    EXPECT_EQ(compare_images(*atlas_small, *auto_small, 0).max_channel_diff, 0);
    // Past kAtlasTextMaxSizePx, auto draws outlines.
    const Scene big = text_scene(40.0f, 2);
    auto auto_big = gl_->render(big, options(TextMode::kAuto));
    auto outline_big = gl_->render(big, options(TextMode::kOutline));
    ASSERT_TRUE(auto_big.ok() && outline_big.ok());
    EXPECT_EQ(compare_images(*outline_big, *auto_big, 0).max_channel_diff, 0);
}

TEST_F(GlText, GlyphQuadsMatchCpuComposition) {
    GlRenderer* quads = quad_renderer();
    ASSERT_NE(quads, nullptr);
    const Scene scene = text_scene(14.0f, 8);
    auto cpu = gl_->render(scene, options(TextMode::kAtlas));
    auto gpu = quads->render(scene, options(TextMode::kAtlas));
    ASSERT_TRUE(cpu.ok() && gpu.ok());
    // The same rasters and placement; the y blend is 8-bit on the CPU and float in the shader,
    // and overlapping glyphs combine as a + b − ab on the CPU, by blending on the GPU: a few
    // levels of rounding apart.
    const DiffStats d = compare_images(*cpu, *gpu, 4);
    EXPECT_LE(d.max_channel_diff, 8);
    EXPECT_LE(d.percent_over(), 0.5);
}

TEST_F(GlText, AtlasFullMidFrameRendersTheSame) {
    GlRenderer* small = small_page_renderer();
    ASSERT_NE(small, nullptr);
    ASSERT_NE(quad_renderer(), nullptr);
    const Scene scene = text_scene(14.0f, 8);
    auto ref = quad_renderer()->render(scene, options(TextMode::kAtlas));
    auto out = small->render(scene, options(TextMode::kAtlas));
    // Twice: the second frame starts with a page holding the first frame's last glyphs.
    auto again = small->render(scene, options(TextMode::kAtlas));
    ASSERT_TRUE(ref.ok() && out.ok() && again.ok());
    // Exact: the same rasters drawn at the same places; only the page they came from differs.
    EXPECT_EQ(compare_images(*ref, *out, 0).max_channel_diff, 0);
    EXPECT_EQ(compare_images(*ref, *again, 0).max_channel_diff, 0);
}

// Dense lines (12 px apart: 14 px line boxes overlap) in one colour, then a translucent run, a
// shape between two runs and a second colour: merged into strips or composed run by run, the
// frame is the same (source-over of one colour: coverage a then b equals their union once).
TEST_F(GlText, MergedRunsMatchRunsApart) {
    GlRenderer* apart = unmerged_renderer();
    ASSERT_NE(apart, nullptr);
    Scene scene;
    scene.width = 320;
    scene.height = 200;
    const auto add_line = [&](int i, const Color& c) {
        text::ShapeOptions o;
        o.size_px = 14.0f;
        TextRun run =
            make_text_run(text::shape(dejavu(), "Sphinx of black quartz, judge my vow", o),
                          Point{3.3f + 0.25f * static_cast<float>(i % 4),
                                14.0f + 12.0f * static_cast<float>(i) + 0.4f});
        run.fill = FillStyle{SolidPaint{c}, FillRule::kNonZero, 1.0f};
        scene.root.children.push_back(Node{std::move(run)});
    };
    const Color ink{0.1f, 0.1f, 0.2f, 1.0f};
    for (int i = 0; i < 6; ++i) add_line(i, ink);
    // Over lines 4 and 5 (drawn after them) and under lines 6 and 7 (drawn before them).
    PathBuilder box;
    box.add_rect(Rect::from_ltrb(40.0f, 50.0f, 200.0f, 92.0f));
    scene.root.children.push_back(
        Node{Shape{std::make_shared<const Path>(*box.finish()),
                   FillStyle{SolidPaint{Color{0.9f, 0.2f, 0.1f, 1.0f}}, FillRule::kNonZero, 1.0f},
                   {}}});
    for (int i = 6; i < 9; ++i) add_line(i, ink);
    add_line(9, Color{0.1f, 0.5f, 0.2f, 0.5f});  // translucent: a strip of its own
    add_line(10, Color{0.1f, 0.5f, 0.2f, 0.5f});
    for (int i = 11; i < 14; ++i) add_line(i, Color{0.6f, 0.1f, 0.5f, 1.0f});
    auto merged = gl_->render(scene, options(TextMode::kAtlas));
    auto ref = apart->render(scene, options(TextMode::kAtlas));
    ASSERT_TRUE(merged.ok() && ref.ok());
    // Something was drawn where the lines overlap.
    EXPECT_GT(compare_images(Pixmap(320, 200), *ref, 25).pixels_over_threshold, 4000);
    // One 8-bit rounding of the union against one per run (each blend into the 8-bit target
    // rounds): a couple of levels where boxes overlap. A run drawn on the wrong side of the
    // box or missing glyphs would differ by far more.
    const DiffStats d = compare_images(*ref, *merged, 3);
    if (std::getenv("VELLUM_TEXT_TEST_VERBOSE") != nullptr) {
        std::printf("merged_vs_apart: max %d, over %.3f %%\n", d.max_channel_diff,
                    d.percent_over());
    }
    EXPECT_LE(d.max_channel_diff, 3);
    if (d.max_channel_diff > 3) {
        (void)write_png(*merged, out_dir() + "/merged_out.png");
        (void)write_png(*ref, out_dir() + "/merged_ref.png");
    }
    // The same inside a layer (opacity) with a clip of its top half, half of the lines inside
    // it and half after it, on a transparent target: the strip ends at the layer's boundaries.
    Scene layered;
    layered.width = 320;
    layered.height = 200;
    Group group;
    group.opacity = 0.7f;
    auto clip = std::make_shared<Mask>();
    auto clip_content = std::make_shared<Group>();
    PathBuilder top;
    top.add_rect(Rect::from_ltrb(0.0f, 0.0f, 320.0f, 60.0f));
    clip_content->children.push_back(
        Node{Shape{std::make_shared<const Path>(*top.finish()),
                   FillStyle{SolidPaint{Color::black()}, FillRule::kNonZero, 1.0f},
                   {}}});
    clip->content = clip_content;
    group.clip = clip;
    const std::size_t half = scene.root.children.size() / 2;
    for (std::size_t i = 0; i < scene.root.children.size(); ++i) {
        (i < half ? group.children : layered.root.children).push_back(scene.root.children[i]);
    }
    layered.root.children.insert(layered.root.children.begin(), Node{std::move(group)});
    RenderOptions transparent = options(TextMode::kAtlas);
    transparent.background = Color::transparent();
    auto merged_layer = gl_->render(layered, transparent);
    auto ref_layer = apart->render(layered, transparent);
    ASSERT_TRUE(merged_layer.ok() && ref_layer.ok());
    EXPECT_GT(compare_images(Pixmap(320, 200), *ref_layer, 25).pixels_over_threshold, 2000);
    // As above: one rounding of the union against one per run, then the same layer steps.
    EXPECT_LE(compare_images(*ref_layer, *merged_layer, 3).max_channel_diff, 3);
}

TEST_F(GlText, StrokedAtlasTextStrokesTheOutline) {
    Scene scene = text_scene(14.0f, 1);
    TextRun& run = std::get<TextRun>(scene.root.children[0].item);
    StrokeFill stroke;
    stroke.paint = SolidPaint{Color{0.9f, 0.1f, 0.1f, 1.0f}};
    stroke.style.width = 1.0f;
    run.stroke = stroke;
    auto out = gl_->render(scene, options(TextMode::kAtlas));
    auto ref = CairoRenderer().render(scene, options(TextMode::kAtlas));
    ASSERT_TRUE(out.ok() && ref.ok());
    expect_within(*ref, *out, kShowGlyphsTolerance, "stroked_atlas");
}

TEST(GlTextPlan, AtlasDecision) {
    TextRun run;
    run.size_px = 14.0f;
    run.fill = FillStyle{SolidPaint{Color::black()}, FillRule::kNonZero, 1.0f};
    run.glyphs.push_back(TextGlyph{1, 0, {}, 0.0f});
    EXPECT_TRUE(gl::atlas_text_scale(run, Transform::scale(2, 2), TextMode::kAuto).has_value());
    // 14 × 3 = 42 px is past the auto threshold, not past kAtlas.
    EXPECT_FALSE(gl::atlas_text_scale(run, Transform::scale(3, 3), TextMode::kAuto).has_value());
    EXPECT_TRUE(gl::atlas_text_scale(run, Transform::scale(3, 3), TextMode::kAtlas).has_value());
    EXPECT_FALSE(gl::atlas_text_scale(run, Transform{}, TextMode::kOutline).has_value());
    // Non-uniform, mirrored and rotated transforms, and rotated glyphs, draw outlines.
    EXPECT_FALSE(gl::atlas_text_scale(run, Transform::scale(1, 2), TextMode::kAtlas).has_value());
    EXPECT_FALSE(gl::atlas_text_scale(run, Transform::scale(1, -1), TextMode::kAtlas).has_value());
    EXPECT_FALSE(gl::atlas_text_scale(run, Transform::rotate(0.1), TextMode::kAtlas).has_value());
    run.glyphs[0].rotate_deg = 5.0f;
    EXPECT_FALSE(gl::atlas_text_scale(run, Transform{}, TextMode::kAtlas).has_value());
    run.glyphs[0].rotate_deg = 0.0f;
    run.fill.reset();
    EXPECT_FALSE(gl::atlas_text_scale(run, Transform{}, TextMode::kAtlas).has_value());
}

TEST(GlTextPlan, FullPageFlushesClearsAndContinues) {
    REQUIRE_DEJAVU();
    ASSERT_NE(dejavu(), nullptr);
    gl::GlyphCache cache(64);
    int flushes = 0;
    const std::function<void()> flush = [&] {
        ++flushes;
        // What was planned is taken before the page is cleared.
        EXPECT_TRUE(cache.take_upload().has_value());
    };
    int quads = 0;
    for (std::uint32_t id = 36; id < 136; ++id) {  // 100 distinct glyphs: many 64 px pages
        gl::GlyphQuad q;
        const gl::GlyphCache::Placed placed =
            cache.place(*dejavu(), id, 14.0f, Point{10.25f, 20.5f}, flush, q);
        EXPECT_NE(placed, gl::GlyphCache::Placed::kOutline) << id;
        if (placed == gl::GlyphCache::Placed::kQuad) {
            ++quads;
            EXPECT_GT(q.x1, q.x0);
            // One row more than the raster, for the y blend.
            EXPECT_GT(q.y1 - q.y0, 1);
            EXPECT_FLOAT_EQ(q.frac_y, 0.5f);
        }
    }
    EXPECT_GT(quads, 90);  // a few ids may be empty glyphs
    EXPECT_GT(cache.clears(), 0);
    EXPECT_EQ(flushes, cache.clears());
    // A cleared page is fully dirty: its whole texture must be written again.
    const std::optional<gl::GlyphUpload> up = cache.take_upload();
    ASSERT_TRUE(up.has_value());
    EXPECT_EQ(up->width * up->height, static_cast<int>(up->pixels.size()));
    EXPECT_FALSE(cache.take_upload().has_value());
}

// The pixels that a plan's kAtlasCoverage quads shade (each quad is 6 vertices), and how many
// quads there are.
double cover_area(const gl::Plan& plan, int* quads) {
    double area = 0.0;
    *quads = 0;
    for (std::size_t i = 0; i + 6 <= plan.vertices.size(); i += 6) {
        const gl::Vertex& a = plan.vertices[i];
        if (a.mode != static_cast<float>(gl::Mode::kAtlasCoverage)) continue;
        float x0 = a.x, x1 = a.x, y0 = a.y, y1 = a.y;
        for (std::size_t k = i; k < i + 6; ++k) {
            x0 = std::min(x0, plan.vertices[k].x);
            x1 = std::max(x1, plan.vertices[k].x);
            y0 = std::min(y0, plan.vertices[k].y);
            y1 = std::max(y1, plan.vertices[k].y);
        }
        area += static_cast<double>((x1 - x0) * (y1 - y0));
        ++*quads;
    }
    return area;
}

// Consecutive runs of one opaque colour share a strip (gl_plan.cpp TextStrip): where their
// boxes overlap, pixels are shaded once, so 10 lines 12 px apart cover far less than 10 boxes
// of their own; runs of alternating colours cannot merge and cover what they did apart.
TEST(GlTextPlan, SameColourRunsShareAStrip) {
    REQUIRE_DEJAVU();
    ASSERT_NE(dejavu(), nullptr);
    const auto lines = [](bool alternate) {
        Scene scene;
        scene.width = 320;
        scene.height = 200;
        for (int i = 0; i < 10; ++i) {
            text::ShapeOptions o;
            o.size_px = 14.0f;
            TextRun run = make_text_run(text::shape(dejavu(), "Pack my box with five dozen", o),
                                        Point{4.0f, 14.0f + 12.0f * static_cast<float>(i)});
            const Color c =
                alternate && i % 2 == 1 ? Color{0.5f, 0.0f, 0.0f, 1.0f} : Color::black();
            run.fill = FillStyle{SolidPaint{c}, FillRule::kNonZero, 1.0f};
            scene.root.children.push_back(Node{std::move(run)});
        }
        return scene;
    };
    const auto area = [](const Scene& scene, bool merge) {
        gl::Plan plan;
        gl::PlanConfig config;
        config.cpu_mask = true;
        config.merge_text_runs = merge;
        gl::build_plan(scene, options(TextMode::kAtlas), plan, config);
        int quads = 0;
        return cover_area(plan, &quads);
    };
    const Scene same = lines(false);
    const double merged = area(same, true), apart = area(same, false);
    EXPECT_GT(merged, 0.0);
    // A 14 px line box is ~20 rows after rounding to the block grid, the pitch 12.
    EXPECT_LT(merged, 0.8 * apart);
    const Scene alternating = lines(true);
    EXPECT_DOUBLE_EQ(area(alternating, true), area(alternating, false));
}

// Software GL's composited text (gl_plan.cpp add_atlas_text_cpu) covers only the blocks its
// glyph boxes touch: two glyphs 280 px apart in one run must not cover the span between them
// (the full-width bands before this shaded it all, ~80% of text_bench's frame time).
TEST(GlTextPlan, CpuTextCoversOnlyTheGlyphs) {
    REQUIRE_DEJAVU();
    ASSERT_NE(dejavu(), nullptr);
    text::ShapeOptions o;
    o.size_px = 14.0f;
    text::GlyphRun glyphs = text::shape(dejavu(), "HH", o);
    ASSERT_EQ(glyphs.glyphs.size(), 2u);
    glyphs.glyphs[0].advance.x += 280.0f;  // the second H 280 px further right
    TextRun run = make_text_run(glyphs, Point{10.3f, 40.6f});
    run.fill = FillStyle{SolidPaint{Color::black()}, FillRule::kNonZero, 1.0f};
    Scene scene;
    scene.width = 320;
    scene.height = 200;
    scene.root.children.push_back(Node{std::move(run)});
    gl::Plan plan;
    gl::PlanConfig config;
    config.cpu_mask = true;
    gl::build_plan(scene, options(TextMode::kAtlas), plan, config);
    int quads = 0;
    const double area = cover_area(plan, &quads);
    EXPECT_GE(quads, 2);  // at least one per glyph
    // An H of 14 px is ~10 × 11 px: per glyph at most 2 bands of 16 rows × (10 + 2 × 4 px
    // block rounding + the 8 px joinable gap) — far below the 280 px between them.
    EXPECT_GT(area, 2.0 * 8.0 * 10.0);
    EXPECT_LE(area, 2.0 * 2.0 * 16.0 * 28.0);
}

TEST(TextRunScene, OutlineAndShape) {
    REQUIRE_DEJAVU();
    ASSERT_NE(dejavu(), nullptr);
    text::ShapeOptions o;
    o.size_px = 20.0f;
    TextRun run = make_text_run(text::shape(dejavu(), "Hi there", o), Point{5, 30});
    EXPECT_EQ(run.glyphs.size(), 8u);
    ASSERT_NE(run.outline, nullptr);
    const Rect b = run.outline->tight_bounds();
    EXPECT_GT(b.left, 5.0f);
    EXPECT_LT(b.top, 30.0f);
    EXPECT_FALSE(run.as_shape().has_value());  // no fill, no stroke
    run.fill = FillStyle{SolidPaint{Color::black()}, FillRule::kNonZero, 1.0f};
    ASSERT_TRUE(run.as_shape().has_value());
    EXPECT_EQ(run.as_shape()->path, run.outline);
    // "H" turned a quarter turn clockwise about its origin (y down): its up points right and
    // its advance down, so it lies right of and below the origin.
    run.glyphs.resize(1);
    run.glyphs[0].rotate_deg = 90.0f;
    run.update_outline();
    ASSERT_NE(run.outline, nullptr);
    const Rect r = run.outline->tight_bounds();
    EXPECT_GE(r.left, run.glyphs[0].position.x - 0.01f);
    EXPECT_GE(r.top, run.glyphs[0].position.y - 0.01f);
    EXPECT_GT(r.width(), 10.0f);
}

}  // namespace
}  // namespace vellum
