// Mutation testing of the document path (issue #6): thousands of damaged documents, each
// parsed and rendered in-process under whatever sanitizers the build has. Every document must
// either parse, with its diagnostics, and render, or fail with a "FILE:LINE:COL: what" error —
// never crash, and never take more than a bounded time. The process-level twin,
// cli_mutation.py, checks the exit codes, signals, time and memory of the CLI itself.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "mutation.h"
#include "seeds.h"
#include "test_fonts.h"
#include "vellum/cairo_ref/cairo_renderer.h"
#include "vellum/svg/svg.h"
#include "vellum/text/font_database.h"

namespace vellum {
namespace {

namespace fs = std::filesystem;
using testing::make_fonts;
using testing::read_file;
using testing::seed_documents;

struct Timing {
    std::chrono::steady_clock::duration parse{};
    std::chrono::steady_clock::duration render{};
    // The renderer's error message, empty when it rendered (or was not reached).
    std::string render_error;
};

// Parses and renders one document; returns a failure description, or "" when it behaved.
// `rendered` counts the documents that got as far as the renderer; `timing` gets the times.
std::string check_document(const std::string& doc, text::FontDatabase& fonts, int& rendered,
                           Timing& timing) {
    SvgOptions options;
    options.filename = "mutant.svg";
    options.fonts = &fonts;
    const auto t0 = std::chrono::steady_clock::now();
    auto parsed = parse_svg(doc, options);
    timing.parse = std::chrono::steady_clock::now() - t0;
    if (!parsed.ok()) {
        const std::string& message = parsed.error().message;
        // "FILE:LINE:COL: what", or "FILE: what" for whole-document limits.
        if (message.rfind("mutant.svg:", 0) != 0) return "error without position: " + message;
        return "";
    }
    const Scene& scene = parsed.value().scene;
    // 64 px on the long side keeps thousands of renders cheap under ASan.
    const float longest = std::max(scene.width, scene.height);
    // The parser keeps sizes finite; a non-finite one is a parser bug worth a report.
    if (!std::isfinite(longest)) return "non-finite document size";
    const double scale = longest > 0.0f ? 64.0 / static_cast<double>(longest) : 1.0;
    RenderOptions render;
    render.width_px = std::clamp(static_cast<int>(static_cast<double>(scene.width) * scale), 1, 64);
    render.height_px =
        std::clamp(static_cast<int>(static_cast<double>(scene.height) * scale), 1, 64);
    render.view = Transform::scale(scale, scale);
    ++rendered;
    CairoRenderer renderer;
    const auto t1 = std::chrono::steady_clock::now();
    auto pixels = renderer.render(scene, render);
    timing.render = std::chrono::steady_clock::now() - t1;
    if (!pixels.ok() && pixels.error().message.empty()) return "render error without message";
    if (!pixels.ok()) timing.render_error = pixels.error().message;
    return "";
}

TEST(Mutation, ThousandsOfDamagedDocumentsParseOrFailCleanly) {
    const std::vector<std::string> seeds = seed_documents();
    ASSERT_GE(seeds.size(), 5u);
    text::FontDatabase fonts = make_fonts();
    // Seeded: a failure message names the iteration, and the same seed replays it.
    std::mt19937 rng(20261214);
    constexpr int kDocuments = 6000;
    // Generous against ASan's slow-down: the whole-document limits (use expansion, nesting,
    // element count) are there to keep every parse far below this.
    constexpr auto kMaxParse = std::chrono::seconds(5);
    // The render is bounded by the document-wide work budget (scene/work_budget.h, default
    // 2e7 units): what `use` multiplies past it (64 copies of a dashed circle under
    // scale(2e9), once ~10 s in the Cairo reference) is refused before drawing. The slowest
    // of these renders measured 0.26 s (Release, loaded 2-core machine; printed below); 10 s
    // leaves room for a Debug ASan+UBSan build's 10–20× slow-down on a loaded CI machine (was
    // 30 s before the budget).
    constexpr auto kMaxRender = std::chrono::seconds(10);
    int rendered = 0;
    std::chrono::steady_clock::duration worst_render{};
    int worst = -1;
    for (int i = 0; i < kDocuments; ++i) {
        std::string doc = seeds[static_cast<std::size_t>(i) % seeds.size()];
        const int edits = 1 + static_cast<int>(rng() % 3);
        for (int k = 0; k < edits; ++k) doc = testing::mutate(std::move(doc), rng);
        Timing timing;
        const std::string failure = check_document(doc, fonts, rendered, timing);
        ASSERT_EQ(failure, "") << "document " << i << ":\n" << doc;
        ASSERT_LT(timing.parse, kMaxParse) << "document " << i << ":\n" << doc;
        ASSERT_LT(timing.render, kMaxRender) << "document " << i << ":\n" << doc;
        if (timing.render > worst_render) {
            worst_render = timing.render;
            worst = i;
        }
    }
    // The slowest render, to keep kMaxRender honest.
    std::printf("slowest render: document %d, %.3f s\n", worst,
                std::chrono::duration<double>(worst_render).count());
    // The mutations must leave most documents valid enough to reach the renderer, or this
    // test would only exercise the XML parser's error path.
    EXPECT_GT(rendered, kDocuments / 3);
}

TEST(Mutation, FuzzRegressionsStayFixed) {
    // Inputs libFuzzer once crashed or hung on (fuzz/README.md); each is kept here for good.
    const fs::path dir = VELLUM_FIXTURES_DIR "/fuzz";
    if (!fs::is_directory(dir)) GTEST_SKIP() << "no fuzz regressions recorded";
    text::FontDatabase fonts = make_fonts();
    int rendered = 0;
    for (const auto& entry : fs::directory_iterator(dir)) {
        Timing timing;
        EXPECT_EQ(check_document(read_file(entry.path()), fonts, rendered, timing), "")
            << entry.path();
        // work-*.svg multiply work through `use` (scene/work_budget.h): refused by the
        // document-wide budget, fast (1 s: the budget's bound for a hostile document).
        if (entry.path().filename().string().rfind("work-", 0) == 0) {
            EXPECT_NE(timing.render_error.find("units of work"), std::string::npos)
                << entry.path() << ": " << timing.render_error;
            EXPECT_LT(timing.render, std::chrono::seconds(1)) << entry.path();
        }
    }
}

}  // namespace
}  // namespace vellum
