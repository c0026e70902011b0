// Hatches and stipples in the GL backend (issue #4 items 4 and 7) against fill/hatch.h's CPU
// evaluation in the same run (hatch_pixel / stipple_pixel at each pixel centre: the definition
// the shader implements in float), against the Cairo reference (cairo_hatch.cpp: the lines and
// cells as explicit geometry, an independent rendering), banded output against one frame, and
// pixel probes of the line spacing in device pixels.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "gl_plan.h"
#include "gl_shaders.h"
#include "gl_test_util.h"
#include "gl_tolerance.h"
#include "vellum/cairo_ref/cairo_renderer.h"
#include "vellum/fill/hatch.h"
#include "vellum/gl_backend/gl_renderer.h"
#include "vellum/image/diff.h"
#include "vellum/image/png.h"
#include "vellum/scene/canvas.h"
#include "vellum/vector/path_builder.h"

// Mesa's OSMesa keeps ~640 bytes of per-context state past OSMesaDestroyContext (see
// gl_backend_test.cpp); not ours, so the ASan build suppresses it.
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }

namespace vellum {
namespace {

constexpr int kW = 72, kH = 56;

// GL vs the CPU reference: both evaluate the same definition, the shader in float from
// device-space constants, the reference in double; each is quantised to 8 bits once, so a
// channel may land one step away on each side: ±2/255.
constexpr int kReferenceThreshold = 2;
// Pixels that may exceed it: a stripe count on the kHatchMaxStripes boundary (float vs
// double decide sum or mean differently) or a stipple sample within float rounding of a cell
// edge (one sample is 1/16); a few isolated pixels, 0.3 % of a case's image.
constexpr double kBoundaryShare = 0.003;

GlRenderer* gl() { return test::osmesa_renderer(); }

std::string out_path(const std::string& name) { return test::out_dir("gl_hatch") + "/" + name; }

// Sized `w` × `h` with antialiasing `aa`, the rest RenderOptions' defaults.
RenderOptions options(int w, int h, Antialias aa = Antialias::kAnalytic) {
    RenderOptions o;
    o.width_px = w;
    o.height_px = h;
    o.antialias = aa;
    return o;
}

Pixmap render_gl(const Scene& scene, const RenderOptions& o) {
    auto result = gl()->render(scene, o);
    EXPECT_TRUE(result.ok()) << (result.ok() ? "" : result.error().message);
    return result.ok() ? std::move(result.value()) : Pixmap(o.width_px, o.height_px);
}

// Writes GL's and the reference's images and their difference under test-out/gl_hatch/.
void dump(const std::string& name, const Pixmap& ref, const Pixmap& out) {
    (void)write_png(out, out_path(name + "_gl.png"));
    (void)write_png(ref, out_path(name + "_ref.png"));
    (void)write_png(diff_image(ref, out), out_path(name + "_diff.png"));
}

// Compares and reports the measured error (VELLUM_TEST_STATS prints it for every case);
// images are written when a case fails or VELLUM_TEST_DUMP is set.
DiffStats compare(const std::string& name, const Pixmap& ref, const Pixmap& out, int threshold,
                  double max_share) {
    const DiffStats s = compare_images(ref, out, threshold);
    const double allowed = max_share * static_cast<double>(s.pixel_count);
    const bool ok = static_cast<double>(s.pixels_over_threshold) <= allowed;
    // Where the worst pixel is, for the failure message.
    int worst = -1, wx = 0, wy = 0;
    for (int y = 0; y < ref.height() && y < out.height(); ++y) {
        for (int x = 0; x < ref.width() && x < out.width(); ++x) {
            const Rgba8 a = ref.at(x, y), b = out.at(x, y);
            const int dmax = std::max({std::abs(a.r - b.r), std::abs(a.g - b.g),
                                       std::abs(a.b - b.b), std::abs(a.a - b.a)});
            if (dmax > worst) {
                worst = dmax;
                wx = x;
                wy = y;
            }
        }
    }
    EXPECT_TRUE(ok) << name << ": " << s.pixels_over_threshold << " pixels over " << threshold
                    << ", max " << s.max_channel_diff << " at (" << wx << ", " << wy << "), mean "
                    << s.mean_abs_diff;
    if (std::getenv("VELLUM_TEST_STATS") != nullptr) {
        std::cout << "STATS " << name << " max " << s.max_channel_diff << " mean "
                  << s.mean_abs_diff << " over " << s.pixels_over_threshold << "\n";
    }
    if (!ok || std::getenv("VELLUM_TEST_DUMP") != nullptr) dump(name, ref, out);
    return s;
}

using test::rect_path;

// A shape covering the whole output under `view` (its corners mapped back), painted with
// `paint` at `opacity`: every pixel is the paint's, under any AA mode.
Scene covering(const Paint& paint, const Transform& view, float opacity) {
    const Path device = rect_path(-3, -3, kW + 6, kH + 6);
    Canvas canvas(kW, kH);
    Shape shape;
    shape.path = std::make_shared<const Path>(device.transformed(*view.inverted()));
    shape.fill = FillStyle{paint, FillRule::kNonZero, opacity};
    canvas.draw(std::move(shape));
    return canvas.finish();
}

std::uint8_t unorm8(float v) {
    return static_cast<std::uint8_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f);
}

// The CPU reference of covering(paint, view, opacity): fill/hatch.h at every pixel centre
// under paint → device = view · paint.transform (user-space units), times the opacity.
template <typename P>
Pixmap reference(const P& paint, const Transform& view, float opacity) {
    Pixmap ref(kW, kH);
    const Transform to_device = view * paint.transform;
    for (int y = 0; y < kH; ++y) {
        for (int x = 0; x < kW; ++x) {
            const Point centre{static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f};
            PremulColor c;
            if constexpr (std::is_same_v<P, HatchPaint>) {
                c = hatch_pixel(paint, to_device, centre);
            } else {
                c = stipple_pixel(paint, to_device, centre);
            }
            ref.at(x, y) = Rgba8{unorm8(c.r * opacity), unorm8(c.g * opacity),
                                 unorm8(c.b * opacity), unorm8(c.a * opacity)};
        }
    }
    return ref;
}

HatchLines lines(float angle_deg, float spacing, float width, Color color, float offset = 0) {
    return HatchLines{.angle_deg = angle_deg,
                      .spacing = spacing,
                      .width = width,
                      .offset = offset,
                      .color = color};
}

HatchPaint hatch(std::vector<HatchLines> families, Color background = Color::transparent(),
                 Transform transform = {}) {
    HatchPaint p;
    p.families = std::move(families);
    p.background = background;
    p.transform = transform;
    return p;
}

const Color kInk{0.1f, 0.15f, 0.5f, 1};
const Color kRed{0.85f, 0.1f, 0.1f, 1};

struct HatchCase {
    std::string name;
    HatchPaint paint;
    Transform view;
};

std::vector<HatchCase> hatch_cases() {
    std::vector<HatchCase> v;
    for (float angle : {0.0f, 30.0f, 45.0f, 90.0f, 137.0f}) {
        v.push_back({"angle" + std::to_string(static_cast<int>(angle)),
                     hatch({lines(angle, 7.0f, 2.2f, kInk, 1.3f)}),
                     {}});
    }
    // Scaled and non-uniformly scaled paint transforms (and one through the view): the lines
    // scale and shear with paint space.
    v.push_back(
        {"scaled",
         hatch({lines(30, 3, 0.8f, kInk)}, Color::transparent(), Transform::scale(2.5, 2.5)),
         {}});
    v.push_back({"nonuniform",
                 hatch({lines(20, 4, 1.5f, kInk, 0.7f)}, Color::transparent(),
                       Transform::scale(3.0, 0.7) * Transform::rotate(0.4)),
                 {}});
    v.push_back({"view_rotated", hatch({lines(0, 5, 1.5f, kInk)}),
                 Transform::translate(30, -8) * Transform::rotate(0.7) * Transform::scale(1.6, 1)});
    v.push_back({"offset", hatch({lines(60, 6, 2, kInk, 2.75f)}), {}});
    // Width ≥ spacing: solid.
    v.push_back({"solid", hatch({lines(45, 3, 3.5f, kRed)}), {}});
    // Sub-pixel spacing: summed stripe by stripe (≤ kHatchMaxStripes in the footprint) and
    // past it the mean coverage.
    v.push_back({"subpixel_sum", hatch({lines(30, 0.6f, 0.2f, kInk)}), {}});
    v.push_back({"subpixel_mean", hatch({lines(30, 0.1f, 0.03f, kInk)}), {}});
    // Cross-hatching, translucent colours over a translucent background, and four families
    // (the last two read from the paint table in the shader).
    v.push_back({"cross", hatch({lines(45, 6, 1.5f, kInk), lines(-45, 6, 1.5f, kRed)}), {}});
    v.push_back({"translucent",
                 hatch({lines(10, 5, 2, Color{0.9f, 0.5f, 0.1f, 0.6f}),
                        lines(100, 7, 3, Color{0.1f, 0.6f, 0.3f, 0.45f})},
                       Color{0.2f, 0.3f, 0.9f, 0.35f}),
                 {}});
    v.push_back({"four_families",
                 hatch({lines(0, 9, 1.5f, kInk), lines(90, 9, 1.5f, kRed),
                        lines(45, 6, 1, Color{0.1f, 0.7f, 0.2f, 0.8f}),
                        lines(135, 11, 2.5f, Color{0.8f, 0.7f, 0.1f, 0.5f})},
                       Color{1, 1, 1, 0.5f}),
                 {}});
    // Far from the origin, in the paint transform and through the view (user space at 1e6):
    // the phase is reduced in double on the CPU, so float keeps sub-pixel positions.
    v.push_back({"far_paint",
                 hatch({lines(30, 5, 1.5f, kInk, 0.4f)}, Color::transparent(),
                       Transform::translate(1e6 + 0.37, -2e6 + 0.81)),
                 {}});
    v.push_back(
        {"far_view", hatch({lines(70, 4.5f, 1.2f, kInk)}), Transform::translate(-1e6, -1e6)});
    return v;
}

class GlHatch : public ::testing::TestWithParam<Antialias> {
  protected:
    void SetUp() override {
        if (gl() == nullptr) GTEST_FAIL() << "OSMesa context could not be made";
    }
};

TEST_P(GlHatch, HatchesMatchCpuReference) {
    for (const HatchCase& c : hatch_cases()) {
        SCOPED_TRACE(c.name);
        RenderOptions o = options(kW, kH, GetParam());
        o.view = c.view;
        const Pixmap out = render_gl(covering(c.paint, c.view, 0.9f), o);
        const Pixmap ref = reference(c.paint, c.view, 0.9f);
        compare(std::string("hatch_") + c.name + "_" + test::aa_name(GetParam()), ref, out,
                kReferenceThreshold, kBoundaryShare);
    }
}

StipplePaint stipple(Transform transform) {
    StipplePaint p;
    // Rows of varied bits, both halves of each word (the shader reads 16 at a time) and the
    // top and bottom bits set somewhere.
    for (std::size_t r = 0; r < p.rows.size(); ++r) {
        const auto k = static_cast<std::uint32_t>(r);
        p.rows[r] = (0x80000001u >> (k % 5)) ^ (0x0F0F3C3Cu << (k % 7)) ^ (k * 0x9E3779B9u >> 11);
    }
    p.color = Color{0.1f, 0.2f, 0.6f, 1};
    p.background = Color{1.0f, 0.9f, 0.3f, 0.5f};
    p.transform = transform;
    return p;
}

TEST_P(GlHatch, StipplesMatchCpuReference) {
    const std::pair<const char*, Transform> cases[] = {
        {"identity", {}},
        {"x3", Transform::scale(3, 3)},
        {"rotated30", Transform::rotate(30.0 * std::acos(-1.0) / 180.0)},
        {"scaled_rotated",
         Transform::translate(5, 3) * Transform::rotate(-1.1) * Transform::scale(2.3, 1.4)},
        // The mask repeats every 32 cells: reduced in double, far offsets keep their cells.
        {"far", Transform::translate(1e6 + 3, -7e5 + 11)},
    };
    for (const auto& [name, xf] : cases) {
        SCOPED_TRACE(name);
        const StipplePaint p = stipple(xf);
        const Pixmap out = render_gl(covering(p, {}, 0.85f), options(kW, kH, GetParam()));
        const Pixmap ref = reference(p, {}, 0.85f);
        const DiffStats s =
            compare(std::string("stipple_") + name + "_" + test::aa_name(GetParam()), ref, out,
                    kReferenceThreshold, kBoundaryShare);
        // On the cell grid (identity, integer scales, integer offsets) there is no sample near
        // a cell edge: exact but for 8-bit rounding.
        if (xf.is_scale_translate()) {
            EXPECT_LE(s.max_channel_diff, 1) << name;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(
    Aa, GlHatch, ::testing::Values(Antialias::kAnalytic, Antialias::kMsaa, Antialias::kNone),
    [](const auto& param_info) { return std::string(test::aa_name(param_info.param)); });

// Banded output (render_to_png) translates the device per band; each band's records take
// their own phase, so the stripes continue across band seams.
TEST(GlHatchBands, BandedOutputMatchesOneFrame) {
    ASSERT_NE(gl(), nullptr);
    constexpr int kBw = 64, kBh = 600;  // ≥ 512 rows: bands of 256
    Canvas canvas(kBw, kBh);
    canvas.fill(rect_path(0, 0, kBw, 300),
                hatch({lines(33, 4.3f, 1.4f, kInk, 0.2f), lines(-60, 7, 2, kRed)},
                      Color{1, 1, 1, 0.4f}, Transform::rotate(0.2) * Transform::scale(1.1, 0.8)));
    canvas.fill(rect_path(0, 300, kBw, 300), stipple(Transform::rotate(0.3)));
    const Scene scene = canvas.finish();
    const RenderOptions o = options(kBw, kBh);
    const Pixmap one = render_gl(scene, o);
    const std::string path = out_path("banded.png");
    ASSERT_TRUE(gl()->render_to_png(scene, o, path).ok());
    auto banded = read_png(path);
    ASSERT_TRUE(banded.ok());
    // The same maths at the same pixel centres; only float rounding of each band's own
    // constants differs: 1/255, but for a stipple sample that lands within that rounding of a
    // cell edge (1/16 of a pixel: the reference comparison's boundary budget).
    compare("banded", one, *banded, 1, kBoundaryShare);
}

// Device-pixel probes, independent of the reference: vertical lines (90°) of spacing 10 and
// width 2 centred on x = 10k cover the pixels [10k − 1, 10k + 1) exactly and leave the rest
// clear; a view scale of 2 doubles the spacing in device pixels; 0° lines through the shape's
// rotation by 90° turn vertical.
TEST(GlHatchProbe, SpacingInDevicePixels) {
    ASSERT_NE(gl(), nullptr);
    const HatchPaint p = hatch({lines(90, 10, 2, Color{0, 0, 0, 1})});
    const auto row_alpha = [](const Pixmap& img, int y) {
        std::vector<int> a;
        for (int x = 0; x < img.width(); ++x) a.push_back(img.at(x, y).a);
        return a;
    };
    const Pixmap one = render_gl(covering(p, {}, 1.0f), options(kW, kH));
    const std::vector<int> a = row_alpha(one, 20);
    for (int x = 0; x < kW; ++x) {
        const bool on = (x + 1) % 10 < 2;  // x = 10k − 1 or 10k
        EXPECT_EQ(a[static_cast<std::size_t>(x)], on ? 255 : 0) << "x " << x;
    }
    // Scale 2: lines of width 4 every 20 px, centred on x = 20k.
    RenderOptions o = options(kW, kH);
    o.view = Transform::scale(2, 2);
    const Pixmap two = render_gl(covering(p, o.view, 1.0f), o);
    const std::vector<int> b = row_alpha(two, 20);
    for (int x = 0; x < kW; ++x) {
        const bool on = (x + 2) % 20 < 4;
        EXPECT_EQ(b[static_cast<std::size_t>(x)], on ? 255 : 0) << "x " << x;
    }
    // 0° lines (horizontal, centres on y = 10k) in a group rotated by 90° about (36, 28).
    Canvas canvas(kW, kH);
    canvas.concat(Transform::translate(36, 28) * Transform::rotate(std::acos(-1.0) / 2) *
                  Transform::translate(-36, -28));
    canvas.fill(rect_path(-40, -40, 160, 160), hatch({lines(0, 10, 2, Color{0, 0, 0, 1})}));
    const Pixmap turned = render_gl(canvas.finish(), options(kW, kH));
    // Paint y = 10k maps to device x = 36 + 28 − 10k = 64 − 10k: lines at x ≡ 4 (mod 10).
    const std::vector<int> t = row_alpha(turned, 20);
    for (int x = 0; x < kW; ++x) {
        const bool on = (x + 7) % 10 < 2;  // x = 10k + 3 or 10k + 4
        EXPECT_EQ(t[static_cast<std::size_t>(x)], on ? 255 : 0) << "x " << x;
    }
}

// Hatches and stipples beside the other paint kinds in one frame: the shader compiled for the
// union of kinds takes each record's branch, so every rectangle comes out as it does alone.
TEST(GlHatchPlan, MixedKindsInOneFrameDrawAsAlone) {
    ASSERT_NE(gl(), nullptr);
    LinearGradient gradient;
    gradient.common.stops = {{0.0f, Color{1, 0, 0, 1}}, {1.0f, Color{0, 0, 1, 0.5f}}};
    gradient.end = {18, 10};
    auto image = std::make_shared<Pixmap>(2, 2);
    image->fill(Rgba8{20, 160, 90, 255});
    ImagePaint picture;
    picture.image = image;
    picture.extend = Extend::kRepeat;
    const Paint hatched = hatch({lines(45, 5, 1.5f, kInk), lines(-45, 5, 1.5f, kRed)});
    const Paint stippled = stipple(Transform::rotate(0.2));
    // Each set of kinds compiles its own shader: image without gradients, and gradients.
    const std::vector<std::vector<Paint>> frames = {{picture, hatched, stippled},
                                                    {gradient, stippled, hatched, picture}};
    for (const std::vector<Paint>& paints : frames) {
        Canvas all(kW, kH);
        const float w = static_cast<float>(kW) / static_cast<float>(paints.size());
        for (std::size_t i = 0; i < paints.size(); ++i) {
            all.fill(rect_path(w * static_cast<float>(i), 0, w, kH), paints[i]);
        }
        const Pixmap together = render_gl(all.finish(), options(kW, kH));
        for (std::size_t i = 0; i < paints.size(); ++i) {
            Canvas alone(kW, kH);
            alone.fill(rect_path(w * static_cast<float>(i), 0, w, kH), paints[i]);
            const Pixmap one = render_gl(alone.finish(), options(kW, kH));
            // Rectangle i's columns of both: the same record maths at the same pixels.
            const auto x0 = static_cast<int>(std::ceil(w * static_cast<float>(i)));
            const auto x1 = static_cast<int>(std::floor(w * static_cast<float>(i + 1)));
            Pixmap a(x1 - x0, kH), b(x1 - x0, kH);
            for (int y = 0; y < kH; ++y) {
                for (int x = x0; x < x1; ++x) {
                    a.at(x - x0, y) = one.at(x, y);
                    b.at(x - x0, y) = together.at(x, y);
                }
            }
            compare("mixed_" + std::to_string(paints.size()) + "_" + std::to_string(i), a, b, 0,
                    0.0);
        }
    }
}

// Hatch and stipple frames get their kind bits and compile only their paint code.
TEST(GlHatchPlan, KindBitsSpecialiseTheShader) {
    RenderOptions o = options(64, 64);
    gl::PlanConfig config;
    config.cpu_mask = true;
    Canvas hatched(64, 64);
    hatched.fill(*PathBuilder().add_ellipse({30, 30}, {20, 14}).finish(),
                 hatch({lines(45, 6, 1, kInk)}));
    gl::Plan plan;
    gl::build_plan(hatched.finish(), o, plan, config);
    EXPECT_NE(plan.modes & gl::kHatchBit, 0u);
    EXPECT_EQ(plan.modes & (gl::kStippleBit | gl::kLinearBit | gl::kImageBit), 0u);
    // Header, background, two family slots of three texels.
    EXPECT_EQ(plan.paints.texels.size(), std::size_t{4 * 8});
    std::string fs = gl::fragment_shader(plan.modes);
    EXPECT_NE(fs.find("#define PAINT_HATCH"), std::string::npos);
    EXPECT_EQ(fs.find("#define PAINT_STIPPLE"), std::string::npos);
    EXPECT_EQ(fs.find("#define PAINT_LINEAR"), std::string::npos);

    Canvas stippled(64, 64);
    stippled.fill(*PathBuilder().add_ellipse({30, 30}, {20, 14}).finish(), stipple({}));
    gl::build_plan(stippled.finish(), o, plan, config);
    EXPECT_NE(plan.modes & gl::kStippleBit, 0u);
    EXPECT_EQ(plan.modes & gl::kHatchBit, 0u);
    EXPECT_EQ(plan.paints.texels.size(), std::size_t{4 * 21});
    fs = gl::fragment_shader(plan.modes);
    EXPECT_NE(fs.find("#define PAINT_STIPPLE"), std::string::npos);
    EXPECT_EQ(fs.find("#define PAINT_HATCH"), std::string::npos);
}

// GL against Cairo's independent rendering (cairo_hatch.cpp: line rectangles and cell squares
// through Cairo's rasterizer, the shape as a mask) on white, for shapes with curved edges.
// The hatch and stipple entries of the tolerance table (docs/architecture.md §5), each with its
// reason.
struct CairoTolerance {
    int threshold;        // channel difference that counts a pixel as "over"
    double max_over_pct;  // pixels over it, % of all
    double max_mean;      // mean absolute channel difference, 0..255
};
// Exact stripe areas on both sides, but Cairo's scan converter resolves coverage in 1/15-pixel
// rows (its tor grid), so a line edge at a shallow angle is off by up to ~1/15 of the ink's
// contrast: the analytic AA class, 16/255, on any pixel a line edge crosses; the shape's rim
// adds the two rasterizers' edge difference (≤ 1 % of these images).
constexpr CairoTolerance kCairoHatch{16, 1.0, 0.5};
// Cells on the device grid (integer scale and offset): the same class as the hatch lines.
constexpr CairoTolerance kCairoStippleAligned{16, 1.0, 0.5};
// Rotated cells: GL's 4 × 4 samples put an edge pixel within 1/16 of its area per cell edge
// (fill/hatch.h), and a pixel can hold two edges: 2/16 of the contrast (~32/255) on edge pixels,
// which are most pixels of a 2-px cell mask; the mean stays near one level.
constexpr CairoTolerance kCairoStippleRotated{32, 1.0, 1.5};

// Geometry in fractions of the shape's bounding box (64 × 48 here): lines every 1/8 of it,
// sheared by the box's unequal sides.
HatchPaint bbox_hatch() {
    HatchPaint p = hatch({lines(45, 0.125f, 0.03f, kInk)});
    p.units = PaintUnits::kObjectBoundingBox;
    return p;
}

TEST(GlHatchCairo, MatchesCairoGeometry) {
    ASSERT_NE(gl(), nullptr);
    struct CairoCase {
        std::string name;
        Paint paint;
        CairoTolerance tolerance;
    };
    const CairoCase cases[] = {
        {"single30", hatch({lines(30, 6, 1.8f, kInk, 0.5f)}), kCairoHatch},
        {"cross",
         hatch({lines(45, 7, 1.5f, kInk), lines(-45, 7, 1.5f, kRed)}, Color{1, 0.95f, 0.8f, 1}),
         kCairoHatch},
        {"scaled",
         hatch({lines(100, 3, 1, kInk)}, Color::transparent(), Transform::scale(2.2, 1.3)),
         kCairoHatch},
        {"translucent",
         hatch({lines(15, 5, 2, Color{0.9f, 0.5f, 0.1f, 0.6f})}, Color{0.2f, 0.3f, 0.9f, 0.35f}),
         kCairoHatch},
        {"subpixel_mean", hatch({lines(30, 0.1f, 0.03f, kInk)}), kCairoHatch},
        {"bbox_units", bbox_hatch(), kCairoHatch},
        {"stipple_x3", stipple(Transform::scale(3, 3)), kCairoStippleAligned},
        {"stipple_rotated", stipple(Transform::rotate(0.5) * Transform::scale(2, 2)),
         kCairoStippleRotated},
    };
    CairoRenderer cairo;
    for (const CairoCase& c : cases) {
        SCOPED_TRACE(c.name);
        Canvas canvas(kW, kH);
        canvas.fill(*PathBuilder().add_ellipse({36, 28}, {32, 24}).finish(), c.paint);
        const Scene scene = canvas.finish();
        RenderOptions o = options(kW, kH);
        o.background = Color::white();
        const Pixmap out = render_gl(scene, o);
        auto ref = cairo.render(scene, o);
        ASSERT_TRUE(ref.ok()) << ref.error().message;
        const CairoTolerance& t = c.tolerance;
        const DiffStats s =
            compare("cairo_" + c.name, *ref, out, t.threshold, t.max_over_pct / 100.0);
        EXPECT_LE(s.mean_abs_diff, t.max_mean)
            << c.name << " (cairo " << cairo_version_string() << ")";
    }
}

// The GPU mask path (VELLUM_GL_MASK=gpu) covers through the painted nonzero and even-odd mask
// modes rather than the CPU atlas: a self-intersecting star both ways, hatched and stippled.
TEST(GlHatchCairo, GpuMaskModesMatchCairo) {
    setenv("VELLUM_GL_MASK", "gpu", 1);
    auto gpu = GlRenderer::create(GlContextKind::kOsMesa);
    unsetenv("VELLUM_GL_MASK");
    ASSERT_TRUE(gpu.ok());
    PathBuilder star;
    star.move_to({36, 2});
    for (int i = 1; i < 5; ++i) {
        const double a = -std::acos(0.0) + i * 0.8 * std::acos(-1.0);
        star.line_to(
            {static_cast<float>(36 + 27 * std::cos(a)), static_cast<float>(29 + 27 * std::sin(a))});
    }
    const Path pentagram = *star.close().finish();
    CairoRenderer cairo;
    for (FillRule rule : {FillRule::kEvenOdd, FillRule::kNonZero}) {
        const std::string name = rule == FillRule::kEvenOdd ? "gpu_evenodd" : "gpu_nonzero";
        Canvas canvas(kW, kH);
        canvas.fill(pentagram, hatch({lines(30, 5, 1.5f, kInk), lines(120, 5, 1.5f, kRed)}), rule);
        canvas.fill(rect_path(2, 40, 20, 14), stipple(Transform::scale(2, 2)), rule);
        const Scene scene = canvas.finish();
        RenderOptions o = options(kW, kH);
        o.background = Color::white();
        auto out = (*gpu)->render(scene, o);
        auto ref = cairo.render(scene, o);
        ASSERT_TRUE(out.ok() && ref.ok());
        const DiffStats s =
            compare(name, *ref, *out, kCairoHatch.threshold, kCairoHatch.max_over_pct / 100.0);
        EXPECT_LE(s.mean_abs_diff, kCairoHatch.max_mean) << name;
    }
}

// A sheet of hatched and stippled shapes, filled and stroked, on white: what README pictures
// show, compared as a whole (VELLUM_TEST_DUMP=1 writes both renderings to look at).
TEST(GlHatchCairo, SheetMatchesCairo) {
    ASSERT_NE(gl(), nullptr);
    constexpr int kSw = 240, kSh = 160;
    Canvas canvas(kSw, kSh);
    canvas.fill(*PathBuilder().add_ellipse({42, 42}, {36, 32}).finish(),
                hatch({lines(45, 6, 1.5f, kInk)}));
    canvas.fill(
        *PathBuilder().add_rect(Rect::from_xywh(88, 10, 64, 64)).finish(),
        hatch({lines(45, 7, 1.2f, kInk), lines(-45, 7, 1.2f, kRed)}, Color{1, 0.95f, 0.8f, 1}));
    canvas.fill(*PathBuilder().add_ellipse({198, 42}, {36, 32}).finish(),
                stipple(Transform::scale(2, 2)));
    StrokeStyle style;
    style.width = 9;
    canvas.stroke(*PathBuilder().add_ellipse({42, 118}, {30, 26}).finish(),
                  hatch({lines(0, 3, 1.2f, kRed)}, Color::transparent(), Transform::rotate(0.3)),
                  style);
    canvas.save();
    canvas.translate(120, 118);
    canvas.rotate(0.5f);
    canvas.fill(*PathBuilder().add_rect(Rect::from_xywh(-34, -26, 68, 52)).finish(),
                hatch({lines(90, 5, 2.5f, Color{0.1f, 0.5f, 0.2f, 0.8f}),
                       lines(0, 9, 1, Color{0.1f, 0.1f, 0.1f, 1})},
                      Color{0.8f, 0.9f, 1, 1}));
    canvas.restore();
    canvas.fill(*PathBuilder().add_ellipse({198, 118}, {36, 32}).finish(),
                stipple(Transform::rotate(0.4) * Transform::scale(3, 3)));
    const Scene scene = canvas.finish();
    RenderOptions o = options(kSw, kSh);
    o.background = Color::white();
    const Pixmap out = render_gl(scene, o);
    CairoRenderer cairo;
    auto ref = cairo.render(scene, o);
    ASSERT_TRUE(ref.ok()) << ref.error().message;
    // The rotated stipple's class bounds the sheet (the hatch parts are within kCairoHatch).
    const DiffStats s = compare("cairo_sheet", *ref, out, kCairoStippleRotated.threshold,
                                kCairoStippleRotated.max_over_pct / 100.0);
    EXPECT_LE(s.mean_abs_diff, kCairoStippleRotated.max_mean);
}

}  // namespace
}  // namespace vellum
