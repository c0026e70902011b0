// A small illustration drawn with the Canvas API and rendered by the Cairo reference:
// a sky, a hill, a sun, a house with joins and caps of every kind, a dashed path and a
// translucent cloud layer.
//
//   illustration [OUTPUT.png]      (default: illustration.png)

#include <cstdio>
#include <numbers>
#include <string>

#include "vellum/cairo_ref/cairo_renderer.h"
#include "vellum/image/png.h"
#include "vellum/scene/canvas.h"
#include "vellum/vector/path_builder.h"

using namespace vellum;

namespace {

SolidPaint rgb(int r, int g, int b) {
    return {Color::from_rgba8(static_cast<std::uint8_t>(r), static_cast<std::uint8_t>(g),
                              static_cast<std::uint8_t>(b))};
}

StrokeStyle pen(float width, LineJoin join, LineCap cap) {
    StrokeStyle s;
    s.width = width;
    s.join = join;
    s.cap = cap;
    return s;
}

}  // namespace

int main(int argc, char** argv) {
    const std::string output = argc > 1 ? argv[1] : "illustration.png";
    constexpr float kPi = std::numbers::pi_v<float>;
    Canvas canvas(320, 200);

    // Sky and a hill made of one cubic and one quadratic.
    canvas.fill(*PathBuilder().add_rect(Rect::from_xywh(0, 0, 320, 200)).finish(),
                rgb(150, 200, 240));
    auto hill = PathBuilder()
                    .move_to({0, 150})
                    .cubic_to({80, 90}, {160, 170}, {220, 130})
                    .quad_to({280, 95}, {320, 120})
                    .line_to({320, 200})
                    .line_to({0, 200})
                    .close()
                    .finish();
    canvas.fill(*hill, rgb(90, 160, 80));

    // The sun with round-capped rays, drawn in a rotated frame.
    canvas.save();
    canvas.translate(265, 45);
    canvas.fill(*PathBuilder().add_ellipse({0, 0}, {18, 18}).finish(), rgb(250, 200, 40));
    for (int i = 0; i < 8; ++i) {
        canvas.rotate(kPi / 4);
        canvas.stroke(*PathBuilder().move_to({24, 0}).line_to({34, 0}).finish(), rgb(250, 200, 40),
                      pen(3, LineJoin::kMiter, LineCap::kRound));
    }
    canvas.restore();

    // A house: miter-joined walls, a bevel-joined roof, a round-joined door.
    auto walls = PathBuilder().add_rect(Rect::from_xywh(60, 100, 70, 50)).finish();
    canvas.fill(*walls, rgb(230, 220, 200));
    canvas.stroke(*walls, rgb(80, 60, 50), pen(4, LineJoin::kMiter, LineCap::kButt));
    auto roof = PathBuilder().move_to({52, 104}).line_to({95, 70}).line_to({138, 104}).finish();
    canvas.stroke(*roof, rgb(170, 50, 40), pen(8, LineJoin::kBevel, LineCap::kSquare));
    auto door = PathBuilder()
                    .move_to({85, 150})
                    .line_to({85, 125})
                    .arc({95, 125}, 10, kPi, 2 * kPi)
                    .line_to({105, 150})
                    .finish();
    canvas.stroke(*door, rgb(80, 60, 50), pen(3, LineJoin::kRound, LineCap::kButt));

    // A dashed garden path winding down the hill.
    StrokeStyle dashed = pen(3, LineJoin::kRound, LineCap::kRound);
    dashed.dashes = {8, 6};
    dashed.dash_offset = 2;
    auto trail =
        PathBuilder().move_to({105, 152}).cubic_to({140, 170}, {170, 150}, {210, 190}).finish();
    canvas.stroke(*trail, rgb(120, 90, 60), dashed);

    // Clouds in one translucent layer: where the puffs overlap they do not darken.
    canvas.save_layer(0.7f);
    for (const Point c : {Point{150, 40}, Point{170, 32}, Point{190, 42}}) {
        canvas.fill(*PathBuilder().add_ellipse(c, {22, 13}).finish(), rgb(255, 255, 255));
    }
    canvas.restore();

    const Scene scene = canvas.finish();
    RenderOptions options;
    options.width_px = 640;
    options.height_px = 400;
    options.view = Transform::scale(2, 2);
    CairoRenderer renderer;
    Result<Pixmap> pixels = renderer.render(scene, options);
    if (!pixels) {
        std::fprintf(stderr, "illustration: %s\n", pixels.error().message.c_str());
        return 1;
    }
    if (Status s = write_png(*pixels, output); !s) {
        std::fprintf(stderr, "illustration: %s\n", s.error().message.c_str());
        return 1;
    }
    std::printf("wrote %s (cairo %s)\n", output.c_str(), cairo_version_string());
    return 0;
}
