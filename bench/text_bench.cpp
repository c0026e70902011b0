// Text benchmarks: HarfBuzz shaping throughput (glyphs/s over a Latin paragraph), glyph-atlas
// insertion and lookup throughput, and issue #5's frame comparison: 20,000 glyphs of 14 px text
// drawn by the GL backend's atlas text vs cairo_show_glyphs (and both outline paths), the same
// scene through both renderers in one run. BM_Text20k_Ratio renders a block of frames with each
// in every iteration and reports show_glyphs time / atlas time as its `ratio` counter (issue #5
// asks for >= 2). On llvmpipe (Mesa 22.3, 2 cores) it is not met: 0.33–0.35 with glyph quads,
// 0.40–0.48 with per-run CPU composition and span covers, and with consecutive runs of one
// colour merged into shared strips (gl_plan.cpp TextStrip; BM_Text20k_MergeRuns compares the
// two) 1.35–1.8× faster than that, but still short of 2: llvmpipe spends ~5 ns of CPU per
// shaded pixel (2/3 of it the coverage fetch) and its "linear" fast path for textured
// rectangles does not engage on 22.3 (standalone OSMesa tests: LP_PERF=no_rast_linear changed
// nothing, for blit, modulate and fixed-function shaders into B8G8R8A8 and R8G8B8A8 targets).
// BM_Text20k_Floor times the least any GL design must spend on the frame here (GlFloor: the
// inked 4 × 4 blocks shaded with one coverage fetch each, clear, readback, nothing planned):
// ~1.2× faster than cairo_show_glyphs on llvmpipe, so 2× needs hardware GL.
// The work budget's estimate (scene/work_budget.h) runs in both renderers' frames:
// BM_Text20k_WorkBudget times it, budget_off:1 leaves it out. Each frame is whole: planning or
// Cairo's walk, drawing and readback into a Pixmap. Fonts: Debian's fonts-dejavu-core.
// VELLUM_BENCH_GL=egl draws the GL side through EGL (bench_gl.h): on a GPU the renderer plans
// atlas text as kGlyph quads, and BM_Text20k_Plan/mode:2 times that plan alone.

#include <benchmark/benchmark.h>

#ifdef __GLIBC__
#include <malloc.h>
#endif

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <string>
#include <utility>

#include "bench_gl.h"
#include "gl_api.h"  // GlFloor's own GL, through gl_backend_internal
#include "gl_context.h"
#include "gl_objects.h"
#include "gl_plan.h"  // the planner alone (BM_Text20k_Plan)
#include "vellum/cairo_ref/cairo_renderer.h"
#include "vellum/gl_backend/gl_renderer.h"
#include "vellum/image/diff.h"
#include "vellum/scene/scene.h"
#include "vellum/scene/work_budget.h"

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
    // The same with each text run composed on its own (VELLUM_GL_TEXT_MERGE=0, gl_plan.cpp).
    vellum::GlRenderer* gl_unmerged = nullptr;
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
        if (auto made = vellum::GlRenderer::create(vellum::bench::context_kind())) {
            gl = std::move(made.value());
            out.gl = gl.get();
            std::fprintf(stderr, "GL: %s; cairo %s\n", gl->description().c_str(),
                         vellum::cairo_version_string());
        }
        static std::unique_ptr<vellum::GlRenderer> unmerged;
        setenv("VELLUM_GL_TEXT_MERGE", "0", 1);
        if (auto made = vellum::GlRenderer::create(vellum::bench::context_kind())) {
            unmerged = std::move(made.value());
            out.gl_unmerged = unmerged.get();
        }
        unsetenv("VELLUM_GL_TEXT_MERGE");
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
        state.SkipWithError("needs DejaVu Sans and a GL context");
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

// The document-wide work budget's estimate of the frame (scene/work_budget.h), which both
// renderers run first in every frame: part of each frame time above, the same for both.
void BM_Text20k_WorkBudget(benchmark::State& state) {
    Frame& f = frame();
    if (!f.font) {
        state.SkipWithError("needs DejaVu Sans");
        return;
    }
    const vellum::RenderOptions o = frame_options(vellum::TextMode::kAtlas);
    for (auto _ : state) {
        vellum::Status s = vellum::check_work_budget(f.scene, o);
        benchmark::DoNotOptimize(s);
    }
}
BENCHMARK(BM_Text20k_WorkBudget)->Unit(benchmark::kMillisecond);

// Seconds per frame of `a` and of `b` (the same scene and options), summed over the
// iterations: each iteration renders a block of frames with `a`, then a block with `b`, so load
// on the machine hits both alike. Blocks rather than single frames: interleaving single frames
// made Cairo's frames several times slower than alone here (its caches and allocations
// disturbed by the GL frame in between), which flattered the ratio.
struct BlockTimes {
    double a_s = 0.0, b_s = 0.0;
    // CPU seconds of the whole process (llvmpipe's rasteriser threads included): steadier than
    // wall time on a loaded machine, and what an idle machine's wall time is bounded by.
    double a_cpu_s = 0.0, b_cpu_s = 0.0;
};

double process_cpu_s() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

BlockTimes time_in_blocks(benchmark::State& state, vellum::Renderer& a, vellum::Renderer& b,
                          const vellum::Scene& scene, const vellum::RenderOptions& o) {
    using Clock = std::chrono::steady_clock;
    constexpr int kBlock = 4;
    BlockTimes times;
    for (auto _ : state) {
        auto t = Clock::now();
        double cpu = process_cpu_s();
        for (vellum::Renderer* r : {&a, &b}) {
            for (int i = 0; i < kBlock; ++i) {
                auto pixels = r->render(scene, o);
                if (!pixels) state.SkipWithError(pixels.error().message.c_str());
                benchmark::DoNotOptimize(pixels);
            }
            const auto now = Clock::now();
            const double cpu_now = process_cpu_s();
            (r == &a ? times.a_s : times.b_s) +=
                std::chrono::duration<double>(now - t).count() / kBlock;
            (r == &a ? times.a_cpu_s : times.b_cpu_s) += (cpu_now - cpu) / kBlock;
            t = now;
            cpu = cpu_now;
        }
    }
    return times;
}

// The GL frame's planning alone, without GL: the calling thread's share of BM_Text20k/mode:0
// besides the work budget, uploads and readback. mode:0 and 1 plan as software GL does
// (PlanConfig::cpu_mask: glyphs composed on the CPU into coverage strips, gl_plan.cpp), runs
// composed apart (0) or merged (1); mode:2 as hardware GL does, a kGlyph quad per glyph: the
// CPU half of the atlas frame on a GPU, where the shading itself takes microseconds.
void BM_Text20k_Plan(benchmark::State& state) {
    Frame& f = frame();
    if (!f.font) {
        state.SkipWithError("needs DejaVu Sans");
        return;
    }
    const vellum::RenderOptions o = frame_options(vellum::TextMode::kAtlas);
    vellum::gl::Plan plan;
    vellum::gl::PlanConfig config;
    config.cpu_mask = state.range(0) < 2;
    config.merge_text_runs = state.range(0) == 1;
    // With a sink, as the renderer plans: chunks handed on as they fill.
    std::size_t quads = 0;
    double shaded_px = 0.0;  // the pixels the covers shade (each quad is 6 vertices)
    const vellum::gl::SegmentSink sink = [&](vellum::gl::Plan& chunk) {
        quads += chunk.vertices.size() / 6;
        for (std::size_t i = 0; i + 6 <= chunk.vertices.size(); i += 6) {
            float x0 = chunk.vertices[i].x, x1 = x0, y0 = chunk.vertices[i].y, y1 = y0;
            for (std::size_t k = i + 1; k < i + 6; ++k) {
                x0 = std::min(x0, chunk.vertices[k].x);
                x1 = std::max(x1, chunk.vertices[k].x);
                y0 = std::min(y0, chunk.vertices[k].y);
                y1 = std::max(y1, chunk.vertices[k].y);
            }
            shaded_px += static_cast<double>((x1 - x0) * (y1 - y0));
        }
    };
    for (auto _ : state) {
        quads = 0;
        shaded_px = 0.0;
        vellum::gl::build_plan(f.scene, o, plan, config, sink);
        benchmark::DoNotOptimize(plan.steps.data());
    }
    state.counters["quads"] = static_cast<double>(quads);
    state.counters["shaded_px"] = shaded_px;
}
BENCHMARK(BM_Text20k_Plan)->DenseRange(0, 2)->ArgName("mode")->Unit(benchmark::kMillisecond);

// Both renderers each iteration (time_in_blocks): `ratio` is Cairo's show_glyphs frame time
// over the GL atlas frame time. With budget_off:1 both frames skip the work budget's estimate
// (RenderOptions::max_work = 0), which costs both the same and so pulls the ratio towards 1:
// the text paths alone.
void BM_Text20k_Ratio(benchmark::State& state) {
    Frame& f = frame();
    if (!f.font || f.gl == nullptr) {
        state.SkipWithError("needs DejaVu Sans and a GL context");
        return;
    }
    vellum::CairoRenderer cairo;
    vellum::RenderOptions o = frame_options(vellum::TextMode::kAtlas);
    if (state.range(0) != 0) o.max_work = 0.0;
    const BlockTimes t = time_in_blocks(state, *f.gl, cairo, f.scene, o);
    const auto n = static_cast<double>(state.iterations());
    state.counters["gl_atlas_ms"] = 1e3 * t.a_s / n;
    state.counters["cairo_show_glyphs_ms"] = 1e3 * t.b_s / n;
    state.counters["ratio"] = t.a_s > 0.0 ? t.b_s / t.a_s : 0.0;
    state.counters["gl_cpu_ms"] = 1e3 * t.a_cpu_s / n;
    state.counters["cairo_cpu_ms"] = 1e3 * t.b_cpu_s / n;
}
BENCHMARK(BM_Text20k_Ratio)
    ->Arg(0)
    ->Arg(1)
    ->ArgName("budget_off")
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

// The least GL work any atlas-text design must do for this frame on this context, as a
// renderer: clear, shade every 4 × 4 pixel block holding ink (llvmpipe shades whole blocks),
// read back. The blocks come from Cairo's frame of the scene, joined into spans on 16-row bands
// as the renderer's strips are (gl_plan.cpp close_strip; the cheapest geometry measured: 4-row
// spans cost ~1.4× and one full-frame quad ~1.2× here). kCoverage reads each pixel's
// premultiplied colour × coverage from a texture (one texelFetch, no arithmetic) and blends:
// every design must bring per-pixel coverage to the fragment, and one fetch is the cheapest
// way found (R8 × colour, texture() and rectangle textures cost more). kSolid writes a
// constant without blending: no design shades those blocks for less. No planning, glyph
// lookup or upload is timed, so the real frame costs more than either.
class GlFloor final : public vellum::Renderer {
  public:
    enum class Fragment { kSolid, kCoverage };

    // `reference`: Cairo's frame of the scene (ink wherever it is not white).
    static vellum::Result<std::unique_ptr<GlFloor>> create(const vellum::Pixmap& reference,
                                                           Fragment fragment) {
        auto context = vellum::gl::create_context(vellum::bench::context_kind());
        if (!context) return context.error();
        std::unique_ptr<GlFloor> f(new GlFloor);
        f->context_ = std::move(context.value());
        if (vellum::Status s = f->init(reference, fragment); !s) return s.error();
        return f;
    }

    ~GlFloor() override {
        if (!context_ || !context_->make_current()) return;
        for (vellum::gl::Object* o : {&program_, &texels_, &target_, &fbo_, &vao_, &vbo_}) {
            o->reset();
        }
    }

    vellum::Result<vellum::Pixmap> render(const vellum::Scene&,
                                          const vellum::RenderOptions&) override {
        if (vellum::Status s = context_->make_current(); !s) return s.error();
        const vellum::gl::Api& api = api_;
        api.BindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
        api.Viewport(0, 0, width_, height_);
        api.ClearColor(1.0f, 1.0f, 1.0f, 1.0f);
        api.Clear(GL_COLOR_BUFFER_BIT);
        api.UseProgram(program_.id());
        api.ActiveTexture(GL_TEXTURE0);
        api.BindTexture(GL_TEXTURE_2D, texels_.id());
        api.BindVertexArray(vao_.id());
        api.DrawArrays(GL_TRIANGLES, 0, vertex_count_);
        vellum::Pixmap out(width_, height_);
        api.PixelStorei(GL_PACK_ALIGNMENT, 4);
        api.ReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
        return out;
    }

    // Pixels the spans shade.
    double shaded_px() const { return shaded_px_; }

  private:
    GlFloor() = default;

    vellum::Status init(const vellum::Pixmap& reference, Fragment fragment) {
        using namespace vellum::gl;
        if (vellum::Status s = context_->make_current(); !s) return s;
        if (std::string missing = load_api(context_->get_proc(), api_); !missing.empty()) {
            return vellum::make_error(vellum::ErrorCode::kGl, "missing " + missing);
        }
        const Api& api = api_;
        width_ = reference.width();
        height_ = reference.height();
        target_ = make_texture(api, width_, height_, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE);
        fbo_ = make_framebuffer(api);
        api.BindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
        api.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, target_.id(),
                                 0);
        // The frame's text colour P (glyph_scene); Cairo drew out = P·a + (1 − a)·white, so
        // a = (255 − out.g) / (255 − P.g) and the texel is (P·a, a): blended over white it gives
        // Cairo's frame back.
        constexpr float kInk[3] = {0.1f, 0.1f, 0.2f};
        std::vector<std::uint8_t> texels(reference.pixels().size() * 4);
        const int blocks_x = (width_ + 3) / 4;
        const int bands = (height_ + 15) / 16;
        std::vector<std::uint8_t> used(static_cast<std::size_t>(blocks_x * bands), 0);
        for (int y = 0; y < height_; ++y) {
            for (int x = 0; x < width_; ++x) {
                const vellum::Rgba8 c = reference.at(x, y);
                if (c.r == 255 && c.g == 255 && c.b == 255) continue;
                used[static_cast<std::size_t>((y / 16) * blocks_x + x / 4)] = 1;
                const float a =
                    std::clamp((255.0f - c.g) / (255.0f * (1.0f - kInk[1])), 0.0f, 1.0f);
                std::uint8_t* t =
                    &texels[4 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
                                 static_cast<std::size_t>(x))];
                for (int k = 0; k < 3; ++k)
                    t[k] = static_cast<std::uint8_t>(std::lround(255.0f * kInk[k] * a));
                t[3] = static_cast<std::uint8_t>(std::lround(255.0f * a));
            }
        }
        texels_ =
            make_texture(api, width_, height_, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
        // Spans of used blocks per band, joined across gaps of up to 2 blocks (as close_strip).
        std::vector<float> vertices;
        for (int band = 0; band < bands; ++band) {
            const std::uint8_t* row = used.data() + band * blocks_x;
            for (int bx = 0; bx < blocks_x;) {
                if (row[bx] == 0) {
                    ++bx;
                    continue;
                }
                const int start = bx;
                int end = bx + 1;
                for (int k = end; k < blocks_x && k <= end + 2; ++k) {
                    if (row[k] != 0) end = k + 1;
                }
                bx = end;
                const auto x0 = static_cast<float>(4 * start);
                const auto x1 = static_cast<float>(std::min(width_, 4 * end));
                const auto y0 = static_cast<float>(16 * band);
                const auto y1 = static_cast<float>(std::min(height_, 16 * band + 16));
                vertices.insert(vertices.end(), {x0, y0, x1, y0, x1, y1, x0, y0, x1, y1, x0, y1});
                shaded_px_ += static_cast<double>((x1 - x0) * (y1 - y0));
            }
        }
        vertex_count_ = static_cast<GLsizei>(vertices.size() / 2);
        vao_ = make_vertex_array(api);
        vbo_ = make_buffer(api);
        api.BindVertexArray(vao_.id());
        api.BindBuffer(GL_ARRAY_BUFFER, vbo_.id());
        api.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)),
                       vertices.data(), GL_STATIC_DRAW);
        api.EnableVertexAttribArray(0);
        api.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
        constexpr const char* kVertex = R"glsl(#version 330 core
layout(location = 0) in vec2 a_pos;
uniform vec2 u_size;
void main() { gl_Position = vec4(a_pos / u_size * 2.0 - 1.0, 0.0, 1.0); }
)glsl";
        constexpr const char* kCoverage = R"glsl(#version 330 core
uniform sampler2D u_texels;
layout(location = 0) out vec4 o_color;
void main() { o_color = texelFetch(u_texels, ivec2(gl_FragCoord.xy), 0); }
)glsl";
        constexpr const char* kSolid = R"glsl(#version 330 core
layout(location = 0) out vec4 o_color;
void main() { o_color = vec4(0.1, 0.1, 0.2, 1.0); }
)glsl";
        auto program =
            make_program(api, kVertex, fragment == Fragment::kSolid ? kSolid : kCoverage, "floor");
        if (!program) return program.error();
        program_ = std::move(*program);
        api.UseProgram(program_.id());
        api.Uniform2f(api.GetUniformLocation(program_.id(), "u_size"), static_cast<float>(width_),
                      static_cast<float>(height_));
        api.Uniform1i(api.GetUniformLocation(program_.id(), "u_texels"), 0);
        if (fragment == Fragment::kSolid) {
            api.Disable(GL_BLEND);
        } else {
            api.Enable(GL_BLEND);
            api.BlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
        }
        return vellum::Ok{};
    }

    std::unique_ptr<vellum::gl::Context> context_;  // first: destroyed after the objects
    vellum::gl::Api api_;
    vellum::gl::Object target_, fbo_, texels_, program_, vao_, vbo_;
    int width_ = 0, height_ = 0;
    GLsizei vertex_count_ = 0;
    double shaded_px_ = 0.0;
};

// GlFloor against cairo_show_glyphs, as BM_Text20k_Ratio times the renderer: `ratio` is the
// most any GL design could reach on this context, so issue #5's target (atlas text ≥ 2× Cairo)
// is out of reach wherever fragment:1 reports ratio < 2. fragment:1 also checks that it draws
// the text: its frame is Cairo's within 2 levels (the rounding of a and P·a).
void BM_Text20k_Floor(benchmark::State& state) {
    Frame& f = frame();
    if (!f.font) {
        state.SkipWithError("needs DejaVu Sans");
        return;
    }
    vellum::CairoRenderer cairo;
    const vellum::RenderOptions o = frame_options(vellum::TextMode::kAtlas);
    auto reference = cairo.render(f.scene, o);
    if (!reference) {
        state.SkipWithError(reference.error().message.c_str());
        return;
    }
    const auto fragment = static_cast<GlFloor::Fragment>(state.range(0));
    auto made = GlFloor::create(*reference, fragment);
    if (!made) {
        state.SkipWithError(made.error().message.c_str());
        return;
    }
    GlFloor& floor = **made;
    if (fragment == GlFloor::Fragment::kCoverage) {
        auto drawn = floor.render(f.scene, o);
        if (!drawn) {
            state.SkipWithError(drawn.error().message.c_str());
            return;
        }
        const int worst = vellum::compare_images(*reference, *drawn).max_channel_diff;
        if (worst > 2) {
            state.SkipWithError(
                ("the floor frame is not Cairo's: off by " + std::to_string(worst)).c_str());
            return;
        }
    }
    const BlockTimes t = time_in_blocks(state, floor, cairo, f.scene, o);
    const auto n = static_cast<double>(state.iterations());
    state.counters["floor_ms"] = 1e3 * t.a_s / n;
    state.counters["cairo_show_glyphs_ms"] = 1e3 * t.b_s / n;
    state.counters["ratio"] = t.a_s > 0.0 ? t.b_s / t.a_s : 0.0;
    state.counters["floor_cpu_ms"] = 1e3 * t.a_cpu_s / n;
    state.counters["shaded_px"] = floor.shaded_px();
    state.SetLabel(fragment == GlFloor::Fragment::kSolid ? "solid" : "coverage");
}
BENCHMARK(BM_Text20k_Floor)
    ->Arg(0)
    ->Arg(1)
    ->ArgName("fragment")
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

// Atlas text frames with runs composed apart (VELLUM_GL_TEXT_MERGE=0) and merged into shared
// strips (the default), as above: `speedup` is the first time over the second. Software GL
// only (the merge is part of its CPU composition).
void BM_Text20k_MergeRuns(benchmark::State& state) {
    Frame& f = frame();
    if (!f.font || f.gl == nullptr || f.gl_unmerged == nullptr) {
        state.SkipWithError("needs DejaVu Sans and a GL context");
        return;
    }
    vellum::RenderOptions o = frame_options(vellum::TextMode::kAtlas);
    o.max_work = 0.0;  // the text path alone (see BM_Text20k_Ratio)
    const BlockTimes t = time_in_blocks(state, *f.gl_unmerged, *f.gl, f.scene, o);
    const auto n = static_cast<double>(state.iterations());
    state.counters["apart_ms"] = 1e3 * t.a_s / n;
    state.counters["merged_ms"] = 1e3 * t.b_s / n;
    state.counters["speedup"] = t.b_s > 0.0 ? t.a_s / t.b_s : 0.0;
    state.counters["apart_cpu_ms"] = 1e3 * t.a_cpu_s / n;
    state.counters["merged_cpu_ms"] = 1e3 * t.b_cpu_s / n;
}
BENCHMARK(BM_Text20k_MergeRuns)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
