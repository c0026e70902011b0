// Text benchmarks: HarfBuzz shaping throughput (glyphs/s over a Latin paragraph) and glyph-atlas
// insertion and lookup throughput. Fonts: Debian's fonts-dejavu-core.
//
// TODO(#5): the 20,000-glyph comparison — GL backend drawing atlas glyph quads from GlyphAtlas
// pages vs cairo_show_glyphs on the Cairo reference — needs the GL backend's text path; add it
// here (same glyphs, both renderers in one run) when that lands.

#include <benchmark/benchmark.h>

#include <string>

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

}  // namespace

BENCHMARK_MAIN();
