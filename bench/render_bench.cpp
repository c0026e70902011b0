// Renders the perf workloads (same shapes as ../shared/perf/gen_scenes.py: 1024×1024, fixed
// seeds, plus gradient and pattern fills of issue #4) through the GL backend (analytic, msaa) and
// Cairo in one run, so ratios hold on a noisy machine. Each iteration is a whole frame: planning,
// GL work and readback into a Pixmap, against Cairo's render into a Pixmap.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "bench_gl.h"
#include "vellum/cairo_ref/cairo_renderer.h"
#include "vellum/gl_backend/gl_renderer.h"
#include "vellum/scene/canvas.h"
#include "vellum/vector/path_builder.h"

namespace vellum {
namespace {

constexpr int kSize = 1024;

Color random_color(std::mt19937& rng) {
    std::uniform_int_distribution<int> byte(0, 255);
    return Color::from_rgba8(static_cast<std::uint8_t>(byte(rng)),
                             static_cast<std::uint8_t>(byte(rng)),
                             static_cast<std::uint8_t>(byte(rng)));
}

float uniform(std::mt19937& rng, float lo, float hi) {
    return std::uniform_real_distribution<float>(lo, hi)(rng);
}

// 10,000 small translucent triangles, ~32 px.
Scene polygons10k() {
    std::mt19937 rng(1);
    Canvas canvas(kSize, kSize);
    for (int i = 0; i < 10000; ++i) {
        const float x = uniform(rng, 0, 1000), y = uniform(rng, 0, 1000);
        PathBuilder b;
        for (int k = 0; k < 3; ++k) {
            const Point p{x + uniform(rng, 0, 32), y + uniform(rng, 0, 32)};
            if (k == 0) {
                b.move_to(p);
            } else {
                b.line_to(p);
            }
        }
        Shape shape;
        shape.path = std::make_shared<const Path>(*b.close().finish());
        shape.fill = FillStyle{SolidPaint{random_color(rng)}, FillRule::kNonZero, 0.8f};
        canvas.draw(std::move(shape));
    }
    return canvas.finish();
}

// A closed path of four random cubics inside a 100 px box.
Path cubic_path(std::mt19937& rng) {
    const float size = 100;
    const float x = uniform(rng, 0, kSize - size), y = uniform(rng, 0, kSize - size);
    const auto p = [&] { return Point{x + uniform(rng, 0, size), y + uniform(rng, 0, size)}; };
    PathBuilder b;
    b.move_to(p());
    for (int i = 0; i < 4; ++i) {
        const Point c1 = p(), c2 = p(), e = p();
        b.cubic_to(c1, c2, e);
    }
    return *b.close().finish();
}

// 2,000 random closed 4-cubic paths, fill-opacity 0.7.
Scene cubics2k() {
    std::mt19937 rng(2);
    Canvas canvas(kSize, kSize);
    for (int i = 0; i < 2000; ++i) {
        Shape shape;
        shape.path = std::make_shared<const Path>(cubic_path(rng));
        shape.fill = FillStyle{SolidPaint{random_color(rng)}, FillRule::kNonZero, 0.7f};
        canvas.draw(std::move(shape));
    }
    return canvas.finish();
}

// 2,000 stroked 4-cubic paths, width 6, with `join`.
Scene strokes2k(LineJoin join) {
    std::mt19937 rng(3);
    Canvas canvas(kSize, kSize);
    StrokeStyle style;
    style.width = 6;
    style.join = join;
    for (int i = 0; i < 2000; ++i) {
        const Path path = cubic_path(rng);
        canvas.stroke(path, SolidPaint{random_color(rng)}, style);
    }
    return canvas.finish();
}

// One 10,000-vertex star polygon, even-odd.
Scene star10k() {
    Canvas canvas(kSize, kSize);
    PathBuilder b;
    for (int i = 0; i < 10000; ++i) {
        const double a = 2.0 * std::numbers::pi * static_cast<double>(i) * 0.4137;
        const Point p{static_cast<float>(512 + 500 * std::cos(a)),
                      static_cast<float>(512 + 500 * std::sin(a))};
        if (i == 0) {
            b.move_to(p);
        } else {
            b.line_to(p);
        }
    }
    canvas.fill(*b.close().finish(), SolidPaint{Color::from_rgba8(0x33, 0x66, 0xaa)},
                FillRule::kEvenOdd);
    return canvas.finish();
}

// 1,000 random closed 4-cubic paths filled with gradients: linear and radial (with a focal
// point) alternating, three stops each, spreads mixed, fill-opacity 0.9 (issue #4).
Scene gradients1k() {
    std::mt19937 rng(5);
    Canvas canvas(kSize, kSize);
    const Spread spreads[] = {Spread::kPad, Spread::kRepeat, Spread::kReflect};
    for (int i = 0; i < 1000; ++i) {
        const Path path = cubic_path(rng);
        const Rect b = path.control_bounds();
        GradientCommon common;
        common.stops = {
            {0.0f, random_color(rng)}, {0.5f, random_color(rng)}, {1.0f, random_color(rng)}};
        common.spread = spreads[i % 3];
        const Point c{0.5f * (b.left + b.right), 0.5f * (b.top + b.bottom)};
        Paint paint;
        if (i % 2 == 0) {
            LinearGradient g;
            g.common = std::move(common);
            g.start = {b.left, b.top};
            g.end = {c.x, c.y + uniform(rng, 0, 30)};
            paint = std::move(g);
        } else {
            RadialGradient g;
            g.common = std::move(common);
            g.center = c;
            g.radius = uniform(rng, 20, 50);
            g.focal = {c.x + uniform(rng, -10, 10), c.y + uniform(rng, -10, 10)};
            paint = std::move(g);
        }
        Shape shape;
        shape.path = std::make_shared<const Path>(path);
        shape.fill = FillStyle{std::move(paint), FillRule::kNonZero, 0.9f};
        canvas.draw(std::move(shape));
    }
    return canvas.finish();
}

// 1,000 random closed 4-cubic paths filled with scene patterns: four tiles (stripes, dots,
// checks, a cross), user space units, so each tile renders once a frame (issue #4).
Scene patterns1k() {
    std::mt19937 rng(6);
    std::vector<ScenePattern> patterns;
    for (int k = 0; k < 4; ++k) {
        Canvas tile(12, 12);
        const Color ink = random_color(rng);
        switch (k) {
            case 0:
                tile.fill(*PathBuilder().add_rect(Rect::from_xywh(0, 0, 5, 12)).finish(),
                          SolidPaint{ink});
                break;
            case 1:
                tile.fill(*PathBuilder().add_ellipse({6, 6}, {3.5f, 3.5f}).finish(),
                          SolidPaint{ink});
                break;
            case 2:
                tile.fill(*PathBuilder()
                               .add_rect(Rect::from_xywh(0, 0, 6, 6))
                               .add_rect(Rect::from_xywh(6, 6, 6, 6))
                               .finish(),
                          SolidPaint{ink});
                break;
            default:
                tile.fill(*PathBuilder()
                               .add_rect(Rect::from_xywh(5, 0, 2, 12))
                               .add_rect(Rect::from_xywh(0, 5, 12, 2))
                               .finish(),
                          SolidPaint{ink});
                break;
        }
        ScenePattern p;
        p.content = std::make_shared<const Group>(tile.finish().root);
        p.tile = Rect::from_xywh(0, 0, 12, 12);
        p.transform = Transform::rotate(0.25 * k);
        patterns.push_back(std::move(p));
    }
    Canvas canvas(kSize, kSize);
    for (int i = 0; i < 1000; ++i) {
        Shape shape;
        shape.path = std::make_shared<const Path>(cubic_path(rng));
        shape.fill = FillStyle{patterns[static_cast<std::size_t>(i % 4)], FillRule::kNonZero, 0.9f};
        canvas.draw(std::move(shape));
    }
    return canvas.finish();
}

// 1,000 random closed 4-cubic paths filled with hatches: single families and cross-hatching
// alternating, random angles, spacing 3–9, width 0.8–2.5, a translucent background on every
// third, fill-opacity 0.9 (issue #4; Cairo draws the lines as geometry, cairo_hatch.cpp).
Scene hatches1k() {
    std::mt19937 rng(7);
    Canvas canvas(kSize, kSize);
    for (int i = 0; i < 1000; ++i) {
        HatchPaint paint;
        const int families = i % 2 == 0 ? 1 : 2;
        const float angle = uniform(rng, 0, 180);
        for (int k = 0; k < families; ++k) {
            // Drawn in this order, so the scene does not depend on argument evaluation order.
            const float spacing = uniform(rng, 3, 9);
            const float width = uniform(rng, 0.8f, 2.5f);
            const float offset = uniform(rng, 0, 5);
            paint.families.push_back({.angle_deg = angle + 90.0f * static_cast<float>(k),
                                      .spacing = spacing,
                                      .width = width,
                                      .offset = offset,
                                      .color = random_color(rng)});
        }
        if (i % 3 == 0) paint.background = random_color(rng).with_opacity(0.3f);
        Shape shape;
        shape.path = std::make_shared<const Path>(cubic_path(rng));
        shape.fill = FillStyle{paint, FillRule::kNonZero, 0.9f};
        canvas.draw(std::move(shape));
    }
    return canvas.finish();
}

struct Workload {
    const char* name;
    Scene scene;
};

std::vector<Workload>& workloads() {
    static std::vector<Workload> w = [] {
        std::vector<Workload> v;
        v.push_back({"polygons10k", polygons10k()});
        v.push_back({"cubics2k", cubics2k()});
        v.push_back({"strokes2k_round", strokes2k(LineJoin::kRound)});
        v.push_back({"strokes2k_miter", strokes2k(LineJoin::kMiter)});
        v.push_back({"star10k", star10k()});
        v.push_back({"gradients1k", gradients1k()});
        v.push_back({"patterns1k", patterns1k()});
        v.push_back({"hatches1k", hatches1k()});
        return v;
    }();
    return w;
}

RenderOptions options(Antialias aa) {
    RenderOptions o;
    o.width_px = kSize;
    o.height_px = kSize;
    o.antialias = aa;
    o.background = Color::white();
    return o;
}

void run(benchmark::State& state, Renderer* renderer, const Scene* scene, Antialias aa) {
    const RenderOptions o = options(aa);
    // One untimed frame first: the first allocates targets, textures and planner memory.
    if (auto warm = renderer->render(*scene, o); !warm.ok()) {
        state.SkipWithError(warm.error().message.c_str());
        return;
    }
    for (auto _ : state) {
        auto result = renderer->render(*scene, o);
        if (!result.ok()) {
            state.SkipWithError(result.error().message.c_str());
            break;
        }
        benchmark::DoNotOptimize(result.value().data());
    }
}

}  // namespace
}  // namespace vellum

int main(int argc, char** argv) {
    using namespace vellum;
    auto gl = GlRenderer::create(bench::context_kind());
    if (!gl.ok()) {
        std::fprintf(stderr, "render_bench: %s\n", gl.error().message.c_str());
        return 1;
    }
    std::fprintf(stderr, "GL: %s; cairo %s\n", (*gl)->description().c_str(),
                 cairo_version_string());
    static CairoRenderer cairo;
    GlRenderer* gl_renderer = gl.value().get();
    for (const Workload& w : workloads()) {
        const Scene* scene = &w.scene;
        benchmark::RegisterBenchmark((std::string(w.name) + "/gl_analytic").c_str(), run,
                                     gl_renderer, scene, Antialias::kAnalytic)
            ->Unit(benchmark::kMillisecond);
        benchmark::RegisterBenchmark((std::string(w.name) + "/gl_msaa").c_str(), run, gl_renderer,
                                     scene, Antialias::kMsaa)
            ->Unit(benchmark::kMillisecond);
        benchmark::RegisterBenchmark((std::string(w.name) + "/cairo").c_str(), run,
                                     static_cast<Renderer*>(&cairo), scene, Antialias::kAnalytic)
            ->Unit(benchmark::kMillisecond);
    }
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
