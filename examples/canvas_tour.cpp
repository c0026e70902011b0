// A tour of the Canvas API (issue #14): clips that intersect and restore, layers with opacity
// and a luminance mask, shaped and kerned text with OpenType features, images at three
// samplings, an SVG document drawn as a node, gradients, patterns, hatches and dashes — and
// hit testing, whose answers for a few points are printed and marked on the picture. The
// same scene is rendered by the GL renderer (OSMesa) and the Cairo reference, and the two
// are compared.
//
//   canvas_tour [OUTPUT_PREFIX]     (default: canvas_tour → canvas_tour_gl.png,
//                                    canvas_tour_cairo.png)

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>
#include <variant>
#include <vector>

#include "vellum/cairo_ref/cairo_renderer.h"
#include "vellum/gl_backend/gl_renderer.h"
#include "vellum/image/diff.h"
#include "vellum/image/png.h"
#include "vellum/scene/canvas.h"
#include "vellum/scene/hit_test.h"
#include "vellum/svg/svg.h"
#include "vellum/vector/path_builder.h"

using namespace vellum;

namespace {

constexpr float kPi = std::numbers::pi_v<float>;

Path rect(float x, float y, float w, float h) {
    return *PathBuilder().add_rect(Rect::from_xywh(x, y, w, h)).finish();
}

Path circle(float cx, float cy, float r) {
    return *PathBuilder().add_ellipse({cx, cy}, {r, r}).finish();
}

Path star(float cx, float cy, float outer, float inner) {
    PathBuilder b;
    for (int i = 0; i < 10; ++i) {
        const float a = -kPi / 2 + static_cast<float>(i) * kPi / 5;
        const float r = i % 2 == 0 ? outer : inner;
        const Point p{cx + r * std::cos(a), cy + r * std::sin(a)};
        if (i == 0) {
            b.move_to(p);
        } else {
            b.line_to(p);
        }
    }
    return *b.close().finish();
}

SolidPaint rgb(int r, int g, int b) {
    return {Color::from_rgba8(static_cast<std::uint8_t>(r), static_cast<std::uint8_t>(g),
                              static_cast<std::uint8_t>(b))};
}

// A small procedural picture: a hue wheel of 12 × 12 pixels with a dark frame.
std::shared_ptr<const Pixmap> wheel() {
    auto image = std::make_shared<Pixmap>(12, 12);
    for (int y = 0; y < 12; ++y) {
        for (int x = 0; x < 12; ++x) {
            const float a = std::atan2(static_cast<float>(y) - 5.5f, static_cast<float>(x) - 5.5f);
            const auto channel = [&](float phase) {
                return static_cast<std::uint8_t>(127.5f + 127.5f * std::cos(a + phase));
            };
            const bool frame = x == 0 || y == 0 || x == 11 || y == 11;
            image->at(x, y) = frame ? Rgba8{40, 40, 60, 255}
                                    : Rgba8{channel(0), channel(2.1f), channel(4.2f), 255};
        }
    }
    return image;
}

constexpr const char* kBadge = R"(<svg xmlns="http://www.w3.org/2000/svg" width="60" height="60">
  <circle cx="30" cy="30" r="26" fill="#264653"/>
  <path d="M14 32 L26 44 L47 18" fill="none" stroke="#e9c46a" stroke-width="7"
        stroke-linecap="round" stroke-linejoin="round"/>
</svg>)";

void label(Canvas& c, const text::FontPtr& font, const char* text, float x, float y) {
    if (font != nullptr) c.draw_text(text, font, 11, {x, y}, rgb(60, 60, 70));
}

}  // namespace

int main(int argc, char** argv) {
    const std::string prefix = argc > 1 ? argv[1] : "canvas_tour";
    Result<text::FontPtr> font_result = text::Font::from_family("DejaVu Sans");
    const text::FontPtr font = font_result ? *font_result : nullptr;
    if (font == nullptr) std::fprintf(stderr, "canvas_tour: no font; text is left out\n");

    Canvas c(480, 300);
    c.fill(rect(0, 0, 480, 300), rgb(248, 246, 240));

    // Title: kerned text ("AV", "To") with tabular figures and no ligatures, by features.
    if (font != nullptr) {
        TextOptions title;
        title.features = {{"tnum", 1}, {"liga", 0}};
        c.draw_text("AVATAR Tour of Vellum's Canvas, 2026", font, 20, {16, 30}, rgb(38, 70, 83),
                    title);
        const TextMetrics m = Canvas::measure_text("AVATAR", font, 20, title);
        // Underline exactly the measured advance of the first word.
        c.fill(rect(16, 34, m.advance, 2), rgb(231, 111, 81));
    }

    // 1. Clips: a star intersected with a circle, under a rotation; the gradient shows only
    // where both hold. restore() removes both: the outline after it is not clipped.
    c.save();
    c.translate(70, 110);
    c.rotate(kPi / 12);
    c.clip(star(0, 0, 50, 22));
    c.clip(circle(12, 0, 38));
    RadialGradient sun;
    sun.center = {0, 0};
    sun.focal = {-10, -10};
    sun.radius = 50;
    sun.common.stops = {{0, Color::from_rgba8(255, 230, 120)}, {1, Color::from_rgba8(230, 80, 40)}};
    c.fill(rect(-60, -60, 120, 120), sun);
    c.restore();
    StrokeStyle thin;
    thin.width = 1;
    c.stroke(circle(70, 110, 50), rgb(120, 120, 120), thin);
    StrokeStyle dotted = thin;
    dotted.dashes = {2, 3};
    c.save();
    c.translate(70, 110);
    c.rotate(kPi / 12);
    c.stroke(star(0, 0, 50, 22), rgb(150, 150, 150), dotted);
    c.restore();
    label(c, font, "clip ∩ clip", 38, 180);

    // 2. A layer with opacity and a luminance mask (a white-to-black ramp): two overlapping
    // discs composited together first, then faded left to right.
    Canvas ramp(480, 300);
    LinearGradient fade;
    fade.start = {150, 0};
    fade.end = {250, 0};
    fade.common.stops = {{0, Color::white()}, {1, Color::black()}};
    ramp.fill(rect(140, 60, 120, 110), fade);
    auto mask = std::make_shared<Mask>();
    mask->kind = Mask::Kind::kLuminance;
    mask->content = std::make_shared<Group>(ramp.finish().root);
    c.save_layer(LayerOptions{0.9f, mask});
    c.fill(circle(180, 110, 36), rgb(42, 157, 143));
    c.fill(circle(215, 110, 36), rgb(38, 70, 83));
    c.restore();
    label(c, font, "layer + mask", 160, 180);

    // 3. Images: nearest, bilinear and smooth (mipmapped when minified).
    const std::shared_ptr<const Pixmap> image = wheel();
    c.draw_image(image, Rect::from_xywh(280, 62, 48, 48), ImageFilter::kNearest);
    c.draw_image(image, Rect::from_xywh(336, 62, 48, 48), ImageFilter::kBilinear);
    c.draw_image(image, Rect::from_xywh(392, 70, 8, 8), ImageFilter::kSmooth);
    c.save();
    c.translate(430, 86);
    c.rotate(0.3f);
    c.draw_image(image, Rect::from_xywh(-20, -20, 40, 40), ImageFilter::kBilinear);
    c.restore();
    label(c, font, "nearest  bilinear  smooth", 280, 126);

    // 4. An SVG document drawn as a node, three times at different transforms.
    if (auto doc = parse_svg(kBadge); doc) {
        c.save();
        c.translate(290, 140);
        c.draw_scene(doc->scene);
        c.translate(80, 10);
        c.scale(0.7f, 0.7f);
        c.rotate(-0.4f);
        c.draw_scene(doc->scene);
        c.restore();
    }
    label(c, font, "draw_scene", 300, 215);

    // 5. Paints as before, through the canvas: a hatch, a scene pattern, a dashed stroke.
    HatchPaint hatch;
    HatchLines lines;
    lines.angle_deg = 45;
    lines.spacing = 6;
    lines.width = 1.5f;
    lines.color = Color::from_rgba8(38, 70, 83);
    HatchLines cross = lines;
    cross.angle_deg = -45;
    hatch.families = {lines, cross};
    c.fill(circle(50, 250, 30), hatch);
    Canvas tile(12, 12);
    tile.fill(circle(6, 6, 3.5f), rgb(231, 111, 81));
    ScenePattern dots;
    dots.content = std::make_shared<Group>(tile.finish().root);
    dots.tile = Rect::from_xywh(0, 0, 12, 12);
    c.fill(*PathBuilder().add_round_rect(Rect::from_xywh(95, 220, 80, 60), {10, 10}).finish(),
           dots);
    StrokeStyle dashed;
    dashed.width = 5;
    dashed.cap = LineCap::kRound;
    dashed.dashes = {12, 9};
    c.stroke(
        *PathBuilder().move_to({190, 270}).cubic_to({220, 200}, {250, 300}, {275, 230}).finish(),
        rgb(42, 157, 143), dashed);
    label(c, font, "hatch  pattern  dashes", 30, 294);

    Scene scene = c.finish();

    // Hit testing: which node is under each probe point? Hits get a green ring, misses red.
    // In order: the clipped gradient, the unclipped outline, a point of the star outside the
    // circle (clipped: the background), the masked layer, the hatch, the empty background.
    const Point probes[] = {{70, 110}, {120, 110}, {81, 66}, {200, 110}, {52, 250}, {400, 250}};
    Canvas marks(480, 300);
    for (const Point p : probes) {
        const std::optional<HitResult> hit = hit_test(scene, p);
        std::printf("hit_test(%.0f, %.0f):", static_cast<double>(p.x), static_cast<double>(p.y));
        if (hit) {
            std::printf(" %s of a %s, path", hit->part == HitPart::kStroke ? "stroke" : "fill",
                        std::holds_alternative<TextRun>(hit->node->item) ? "text run" : "shape");
            for (const std::size_t i : hit->path) std::printf(" %zu", i);
        } else {
            std::printf(" nothing");
        }
        std::printf("\n");
        // The background rectangle is node 0: a hit on it counts as a miss.
        const bool on_something = hit && hit->path != std::vector<std::size_t>{0};
        StrokeStyle ring;
        ring.width = 2;
        marks.stroke(circle(p.x, p.y, 5), on_something ? rgb(20, 160, 60) : rgb(220, 40, 40), ring);
    }
    scene.root.children.push_back(Node{marks.finish().root});

    RenderOptions options;
    options.width_px = 480;
    options.height_px = 300;
    CairoRenderer cairo;
    Result<Pixmap> reference = cairo.render(scene, options);
    if (!reference) {
        std::fprintf(stderr, "canvas_tour: %s\n", reference.error().message.c_str());
        return 1;
    }
    Result<std::unique_ptr<GlRenderer>> gl = GlRenderer::create();
    if (!gl) {
        std::fprintf(stderr, "canvas_tour: %s\n", gl.error().message.c_str());
        return 1;
    }
    Result<Pixmap> pixels = (*gl)->render(scene, options);
    if (!pixels) {
        std::fprintf(stderr, "canvas_tour: %s\n", pixels.error().message.c_str());
        return 1;
    }
    const auto write = [&](const Pixmap& pixmap, const std::string& name) {
        if (Status s = write_png(pixmap, name); !s) {
            std::fprintf(stderr, "canvas_tour: %s\n", s.error().message.c_str());
            return false;
        }
        std::printf("wrote %s\n", name.c_str());
        return true;
    };
    if (!write(*pixels, prefix + "_gl.png") || !write(*reference, prefix + "_cairo.png")) return 1;
    const DiffStats d = compare_images(*reference, *pixels, 16);
    std::printf("GL against Cairo: mean %.3f, %.3f %% of pixels over 16/255, max %d\n",
                d.mean_abs_diff, d.percent_over(), d.max_channel_diff);
    return 0;
}
