// Text benchmarks: HarfBuzz shaping throughput (glyphs/s over a Latin paragraph), glyph-atlas
// insertion and lookup throughput, and issue #5's frame comparison: 20,000 glyphs of 14 px text
// drawn by the GL backend's atlas text vs cairo_show_glyphs (and both outline paths), the same
// scene through both renderers in one run. BM_Text20k_Ratio renders a block of frames with each
// in every iteration and reports show_glyphs time / atlas time as its `ratio` counter (issue #5
// asks for >= 2; on llvmpipe with 2 loaded cores it measured 0.33–0.35, and 0.40–0.43 with the
// span covers of gl_plan.cpp's add_atlas_text_cpu: not met there — ~80% of the GL frame's CPU
// is llvmpipe shading and blending the covers, which a constant-colour shader only cuts by a
// third). Each frame is whole: planning or Cairo's walk, drawing and readback into a Pixmap.
// Fonts: Debian's fonts-dejavu-core.

#include <benchmark/benchmark.h>

#ifdef __GLIBC__
#include <malloc.h>
#endif

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>

#include "vellum/cairo_ref/cairo_renderer.h"
#include "vellum/gl_backend/gl_renderer.h"
#include "vellum/scene/scene.h"

#include "vellum/text/font.h"
#include "vellum/text/glyph_atlas.h"
#include "vellum/text/layout.h"
#include "vellum/text/shape.h"

namespace {

using namespace vellum::text;

const char* const kDejaVuSans = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

// About 600 characters of ordinary English, so kerning and ligatures ("fi", "fl") both occur.
const std::string kParagraph =
    "The first flight of the afternoon left on time, and the fields below were a patchwork of "
    "yellow and green. Travellers leaned towards the windows, watching the river wind through "
    "the valley while the attendant offered coffee, tea and a selection of biscuits. Far to the "
    "west, a line of clouds gathered over the hills, promising rain before evening. Nobody "
    "seemed to mind: the journey was short, the seats were comfortable, and the view was worth "
    "every minute. AVAWAY, Toyota, LTA and other kerning pairs appear here too, as do office, "
    "affluent and fjord for the ligature tables.";

FontPtr load_font(benchmark::State& state) {
    auto font = Font::from_file(kDejaVuSans);
    if (!font) {
        state.SkipWithError(("cannot load DejaVu Sans: " + font.error().message).c_str());
        return nullptr;
    }
    return *font;
}

void BM_ShapeParagraph(benchmark::State& state) {
    FontPtr font = load_font(state);
    if (!font) return;
    ShapeOptions options;
    options.size_px = 16.0f;
    options.kerning = state.range(0) != 0;
    std::size_t glyphs = 0;
    for (auto _ : state) {
        GlyphRun run = shape(font, kParagraph, options);
        glyphs += run.glyphs.size();
        benchmark::DoNotOptimize(run.glyphs.data());
    }
    state.counters["glyphs/s"] =
        benchmark::Counter(static_cast<double>(glyphs), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ShapeParagraph)->Arg(1)->Arg(0)->ArgName("kerning");

void BM_LayoutParagraph(benchmark::State& state) {
    FontPtr font = load_font(state);
    if (!font) return;
    const FontPtr chain[1] = {font};
    LayoutOptions layout;
    layout.max_width_px = 400.0f;
    std::size_t glyphs = 0;
    for (auto _ : state) {
        TextLayout l = layout_text(chain, nullptr, kParagraph, {}, layout);
        glyphs += l.glyphs.size();
        benchmark::DoNotOptimize(l.glyphs.data());
    }
    state.counters["glyphs/s"] =
        benchmark::Counter(static_cast<double>(glyphs), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_LayoutParagraph);

// Rasterise and pack: every printable ASCII glyph at 8 sizes and 4 bins (760 glyphs), into a
// fresh atlas each iteration.
void BM_AtlasInsert(benchmark::State& state) {
    FontPtr font = load_font(state);
    if (!font) return;
    std::vector<std::uint32_t> ids;
    for (char32_t c = '!'; c <= '~'; ++c) ids.push_back(font->glyph_for(c).value_or(0));
    std::size_t inserted = 0;
    for (auto _ : state) {
        GlyphAtlas atlas;
        for (int size = 10; size < 50; size += 5) {
            for (int bin = 0; bin < GlyphAtlas::kSubpixelBins; ++bin) {
                for (std::uint32_t id : ids) {
                    const AtlasResult r = atlas.insert(*font, id, static_cast<float>(size), bin);
                    benchmark::DoNotOptimize(r.status);
                    ++inserted;
                }
            }
        }
    }
    state.counters["glyphs/s"] =
        benchmark::Counter(static_cast<double>(inserted), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_AtlasInsert)->Unit(benchmark::kMillisecond);

// The per-frame path: every glyph already cached, looked up by key.
void BM_AtlasLookup(benchmark::State& state) {
    FontPtr font = load_font(state);
    if (!font) return;
    std::vector<std::uint32_t> ids;
    for (char32_t c = '!'; c <= '~'; ++c) ids.push_back(font->glyph_for(c).value_or(0));
    GlyphAtlas atlas;
    for (std::uint32_t id : ids) {
        for (int bin = 0; bin < GlyphAtlas::kSubpixelBins; ++bin) {
            (void)atlas.insert(*font, id, 16.0f, bin);
        }
    }
    std::size_t lookups = 0;
    for (auto _ : state) {
        for (std::uint32_t id : ids) {
            for (int bin = 0; bin < GlyphAtlas::kSubpixelBins; ++bin) {
                const AtlasResult r = atlas.insert(*font, id, 16.0f, bin);
                benchmark::DoNotOptimize(r.glyph);
                ++lookups;
            }
        }
    }
    state.counters["lookups/s"] =
        benchmark::Counter(static_cast<double>(lookups), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_AtlasLookup);

// 20,000 glyphs of 14 px text: 100 lines of 200 glyphs, 12 px apart (lines overlap a little,
// as in dense UI text; every glyph is drawn).
constexpr int kFrameWidth = 1700;
constexpr int kFrameHeight = 1220;
constexpr int kLines = 100;
constexpr std::size_t kGlyphsPerLine = 200;

vellum::Scene glyph_scene(const FontPtr& font) {
    vellum::Scene scene;
    scene.width = kFrameWidth;
    scene.height = kFrameHeight;
    ShapeOptions options;
    options.size_px = 14.0f;
    const GlyphRun paragraph = shape(font, kParagraph + " " + kParagraph, options);
    for (int line = 0; line < kLines; ++line) {
        GlyphRun run = paragraph;
        // A different stretch of the paragraph on each line, kGlyphsPerLine glyphs long.
        const std::size_t start =
            (static_cast<std::size_t>(line) * 37) % (paragraph.glyphs.size() - kGlyphsPerLine);
        run.glyphs.assign(
            paragraph.glyphs.begin() + static_cast<std::ptrdiff_t>(start),
            paragraph.glyphs.begin() + static_cast<std::ptrdiff_t>(start + kGlyphsPerLine));
        vellum::TextRun text =
            vellum::make_text_run(run, vellum::Point{4.0f + 0.25f * static_cast<float>(line % 4),
                                                     14.0f + 12.0f * static_cast<float>(line)});
        text.fill = vellum::FillStyle{vellum::SolidPaint{vellum::Color{0.1f, 0.1f, 0.2f, 1.0f}},
                                      vellum::FillRule::kNonZero, 1.0f};
        scene.root.children.push_back(vellum::Node{std::move(text)});
    }
    return scene;
}

vellum::RenderOptions frame_options(vellum::TextMode mode) {
    vellum::RenderOptions o;
    o.width_px = kFrameWidth;
    o.height_px = kFrameHeight;
    o.background = vellum::Color::white();
    o.text_mode = mode;
    return o;
}

struct Frame {
    vellum::GlRenderer* gl = nullptr;
    FontPtr font;
    vellum::Scene scene;
    std::size_t glyphs = 0;
};

// Made once (the GL context and the scene are slow to make); null GL when no context.
Frame& frame() {
    static Frame f = [] {
#ifdef __GLIBC__
        // Each frame allocates its 8 MiB output (and Cairo its surface): with glibc's default
        // thresholds whether those come back from the heap or as fresh, faulted-in pages
        // depended on the other renderer's allocations in between — after quad-path GL frames
        // (VELLUM_GL_MASK=gpu) Cairo's frames took 80 ms instead of 12, mostly in page faults
        // (this VM makes them dear). Large blocks kept in the heap and never trimmed: both
        // renderers reuse memory alike, whichever ran before.
        mallopt(M_MMAP_THRESHOLD, 256 << 20);
        mallopt(M_TRIM_THRESHOLD, 512 << 20);
#endif
        Frame out;
        static std::unique_ptr<vellum::GlRenderer> gl;
        if (auto made = vellum::GlRenderer::create(vellum::GlContextKind::kOsMesa)) {
            gl = std::move(made.value());
            out.gl = gl.get();
            std::fprintf(stderr, "GL: %s; cairo %s\n", gl->description().c_str(),
                         vellum::cairo_version_string());
        }
        if (auto font = Font::from_file(kDejaVuSans)) out.font = *font;
        if (out.font) out.scene = glyph_scene(out.font);
        for (const vellum::Node& n : out.scene.root.children) {
            out.glyphs += std::get<vellum::TextRun>(n.item).glyphs.size();
        }
        return out;
    }();
    return f;
}

// 0: GL atlas, 1: GL outline, 2: cairo_show_glyphs, 3: cairo_glyph_path; 4 and 5: an empty
// frame of the same size through GL and Cairo (clear and readback: the part that is not text).
void BM_Text20k(benchmark::State& state) {
    Frame& f = frame();
    if (!f.font || f.gl == nullptr) {
        state.SkipWithError("needs DejaVu Sans and an OSMesa context");
        return;
    }
    const auto which = static_cast<std::size_t>(state.range(0));
    static vellum::CairoRenderer cairo;
    const bool gl = which < 2 || which == 4;
    vellum::Renderer* r = gl ? static_cast<vellum::Renderer*>(f.gl) : &cairo;
    const vellum::RenderOptions o =
        frame_options(which % 2 == 0 ? vellum::TextMode::kAtlas : vellum::TextMode::kOutline);
    vellum::Scene empty;
    empty.width = kFrameWidth;
    empty.height = kFrameHeight;
    const vellum::Scene& scene = which >= 4 ? empty : f.scene;
    for (auto _ : state) {
        auto pixmap = r->render(scene, o);
        if (!pixmap) {
            state.SkipWithError(pixmap.error().message.c_str());
            break;
        }
        benchmark::DoNotOptimize(pixmap.value().data());
    }
    state.counters["glyphs"] = static_cast<double>(f.glyphs);
    constexpr const char* kLabels[] = {"gl_atlas",         "gl_outline", "cairo_show_glyphs",
                                       "cairo_glyph_path", "gl_empty",   "cairo_empty"};
    state.SetLabel(kLabels[which]);
}
BENCHMARK(BM_Text20k)->DenseRange(0, 5)->ArgName("mode")->Unit(benchmark::kMillisecond);

// Both renderers each iteration, so load on the machine hits both alike: `ratio` is Cairo's
// show_glyphs frame time over the GL atlas frame time, summed over the iterations.
void BM_Text20k_Ratio(benchmark::State& state) {
    Frame& f = frame();
    if (!f.font || f.gl == nullptr) {
        state.SkipWithError("needs DejaVu Sans and an OSMesa context");
        return;
    }
    vellum::CairoRenderer cairo;
    const vellum::RenderOptions o = frame_options(vellum::TextMode::kAtlas);
    using Clock = std::chrono::steady_clock;
    double gl_s = 0.0, cairo_s = 0.0;
    // Blocks of frames per renderer: interleaving single frames made Cairo's frames several
    // times slower than alone here (its caches and allocations disturbed by the GL frame in
    // between), which flattered the ratio.
    constexpr int kBlock = 4;
    for (auto _ : state) {
        const auto t0 = Clock::now();
        for (int i = 0; i < kBlock; ++i) {
            auto a = f.gl->render(f.scene, o);
            if (!a) state.SkipWithError("GL render failed");
            benchmark::DoNotOptimize(a);
        }
        const auto t1 = Clock::now();
        for (int i = 0; i < kBlock; ++i) {
            auto b = cairo.render(f.scene, o);
            if (!b) state.SkipWithError("Cairo render failed");
            benchmark::DoNotOptimize(b);
        }
        const auto t2 = Clock::now();
        gl_s += std::chrono::duration<double>(t1 - t0).count() / kBlock;
        cairo_s += std::chrono::duration<double>(t2 - t1).count() / kBlock;
    }
    const auto n = static_cast<double>(state.iterations());
    state.counters["gl_atlas_ms"] = 1e3 * gl_s / n;
    state.counters["cairo_show_glyphs_ms"] = 1e3 * cairo_s / n;
    state.counters["ratio"] = gl_s > 0.0 ? cairo_s / gl_s : 0.0;
}
BENCHMARK(BM_Text20k_Ratio)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
