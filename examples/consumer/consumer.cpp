// A program outside Vellum's tree, built against an installed Vellum (CMake's find_package,
// pkg-config) or a FetchContent copy: it draws a small scene through Canvas, renders it with
// the Cairo reference and, where Vellum was built with GL, with the GL renderer on OSMesa,
// and checks the two agree within the analytic tolerance of Vellum's own golden tests
// (threshold 16, mean ≤ 0.5: 8-bit rounding and 0.1 px flattening differences only).
//
//   vellum_consumer [OUT_DIR]     exit 0 when both renders agree

#include <cstdint>
#include <cstdio>
#include <string>

#include "vellum/cairo_ref/cairo_renderer.h"
#include "vellum/image/diff.h"
#include "vellum/image/png.h"
#include "vellum/scene/canvas.h"
#include "vellum/vector/path_builder.h"
#include "vellum/version.h"
#ifdef VELLUM_CONSUMER_WITH_GL
#include "vellum/gl_backend/gl_renderer.h"
#endif

namespace {

// 8-bit colours: a float colour such as 0.95 lands on 242 in GL and 243 in Cairo (which
// quantises through 16 bits), a difference of the input, not of the renderers.
vellum::SolidPaint rgb(int r, int g, int b) {
    return {vellum::Color::from_rgba8(static_cast<std::uint8_t>(r), static_cast<std::uint8_t>(g),
                                      static_cast<std::uint8_t>(b))};
}

vellum::Scene draw() {
    using namespace vellum;
    Canvas canvas(120, 80);
    canvas.fill(*PathBuilder().add_rect(Rect::from_xywh(0, 0, 120, 80)).finish(),
                rgb(243, 238, 225));
    canvas.fill(*PathBuilder().add_ellipse({40, 40}, {28, 22}).finish(), rgb(217, 77, 51));
    StrokeStyle pen;
    pen.width = 5;
    pen.join = LineJoin::kRound;
    canvas.save_layer(0.6f);
    canvas.stroke(*PathBuilder().move_to({60, 70}).cubic_to({80, 0}, {100, 80}, {115, 10}).finish(),
                  rgb(26, 77, 179), pen);
    canvas.restore();
    return canvas.finish();
}

}  // namespace

int main(int argc, char** argv) {
    using namespace vellum;
    const std::string dir = argc > 1 ? std::string(argv[1]) + "/" : std::string();
    const Scene scene = draw();
    RenderOptions options;
    options.width_px = 240;
    options.height_px = 160;
    options.view = Transform::scale(2, 2);
    Result<Pixmap> cairo = CairoRenderer().render(scene, options);
    if (!cairo) {
        std::fprintf(stderr, "consumer: cairo: %s\n", cairo.error().message.c_str());
        return 1;
    }
    if (Status s = write_png(*cairo, dir + "consumer-cairo.png"); !s) {
        std::fprintf(stderr, "consumer: %s\n", s.error().message.c_str());
        return 1;
    }
    std::printf("vellum %s: cairo rendered %dx%d\n", VELLUM_VERSION_STRING, cairo->width(),
                cairo->height());
#ifdef VELLUM_CONSUMER_WITH_GL
    Result<std::unique_ptr<GlRenderer>> gl = GlRenderer::create(GlContextKind::kOsMesa);
    if (!gl) {
        std::fprintf(stderr, "consumer: GL: %s\n", gl.error().message.c_str());
        return 1;
    }
    Result<Pixmap> frame = gl.value()->render(scene, options);
    if (!frame) {
        std::fprintf(stderr, "consumer: GL: %s\n", frame.error().message.c_str());
        return 1;
    }
    if (Status s = write_png(*frame, dir + "consumer-gl.png"); !s) return 1;
    const DiffStats d = compare_images(*cairo, *frame, 16);
    std::printf("gl vs cairo: max %d, mean %.3f, %lld pixels over 16\n", d.max_channel_diff,
                d.mean_abs_diff, static_cast<long long>(d.pixels_over_threshold));
    if (d.mean_abs_diff > 0.5 || d.interior_pixels_over > 0) {
        std::fprintf(stderr, "consumer: GL and Cairo disagree\n");
        return 1;
    }
#endif
    return 0;
}
