// Threads (issue #14 item 5): what the public headers promise — one renderer per thread, any
// number of threads, Scenes shared read-only between them — checked by rendering the same
// documents on several threads at once, each with its own GL renderer (its own context) and
// Cairo renderer, against one thread rendering them in turn. The bytes must be identical:
// each renderer is deterministic, so any difference is interference between threads. .ci/run
// also runs this binary under ThreadSanitizer.

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "vellum/cairo_ref/cairo_renderer.h"
#include "vellum/gl_backend/gl_renderer.h"
#include "vellum/svg/svg.h"
#include "vellum/text/font_database.h"

namespace vellum {
namespace {

// Documents that reach every part of a renderer's state: paths and strokes, gradients,
// patterns, clips and masks (layers), group opacity, text (shared Fonts), an image.
constexpr const char* kDocuments[] = {
    R"svg(<svg xmlns="http://www.w3.org/2000/svg" width="64" height="48">
  <rect x="4" y="4" width="56" height="40" rx="6" fill="#3a6" stroke="#124" stroke-width="3"/>
  <path d="M8 40 C 20 0, 44 60, 58 8" fill="none" stroke="#d52" stroke-width="4"
        stroke-dasharray="6 3" stroke-linecap="round"/>
</svg>)svg",
    R"svg(<svg xmlns="http://www.w3.org/2000/svg" width="64" height="48">
  <defs><linearGradient id="g" x1="0" x2="1"><stop offset="0" stop-color="#f80"/>
    <stop offset="1" stop-color="#08f" stop-opacity="0.5"/></linearGradient>
  <radialGradient id="r" fx="0.3" fy="0.3"><stop offset="0" stop-color="#fff"/>
    <stop offset="1" stop-color="#204"/></radialGradient></defs>
  <rect width="64" height="24" fill="url(#g)"/><circle cx="32" cy="34" r="13" fill="url(#r)"/>
</svg>)svg",
    R"svg(<svg xmlns="http://www.w3.org/2000/svg" width="64" height="48">
  <defs><pattern id="p" width="8" height="8" patternUnits="userSpaceOnUse">
    <rect width="4" height="4" fill="#a0a"/><circle cx="6" cy="6" r="2" fill="#0aa"/></pattern>
  <clipPath id="c"><circle cx="32" cy="24" r="20"/></clipPath>
  <mask id="m"><rect width="64" height="48" fill="#fff"/><circle cx="40" cy="20" r="9"/></mask>
  </defs>
  <g clip-path="url(#c)"><rect width="64" height="48" fill="url(#p)"/></g>
  <g mask="url(#m)" opacity="0.7"><rect x="20" y="8" width="36" height="30" fill="#e33"/></g>
</svg>)svg",
    R"svg(<svg xmlns="http://www.w3.org/2000/svg" width="64" height="48">
  <text x="4" y="20" font-family="DejaVu Sans" font-size="14" fill="#222">Vellum</text>
  <text x="4" y="42" font-family="DejaVu Sans" font-size="18" fill="#a22"
        transform="rotate(-5 30 40)">AVfi</text>
</svg>)svg",
    R"svg(<svg xmlns="http://www.w3.org/2000/svg" width="64" height="48"
     xmlns:xlink="http://www.w3.org/1999/xlink">
  <image x="8" y="8" width="48" height="32" preserveAspectRatio="none"
   xlink:href="data:image/png;base64,iVBORw0KGgoAAAANSUhEUgAAAAIAAAACCAYAAABytg0kAAAAFklEQVR4nGP4z8DwHwgbGIA0EDD8BwBC1Ah5anaOXwAAAABJRU5ErkJggg=="/>
  <polygon points="32,2 62,46 2,46" fill="none" stroke="#000" stroke-linejoin="round"/>
</svg>)svg",
};

constexpr int kThreads = 4;
constexpr int kRounds = 2;

struct Documents {
    std::unique_ptr<text::FontDatabase> fonts;
    std::vector<Scene> scenes;
};

// Parsed once on this thread (parse_svg shares libxml2's process-wide entity loader, so
// documents are read one at a time); the scenes are then shared read-only.
const Documents& documents() {
    static const Documents docs = [] {
        Documents d;
        text::FontDatabaseOptions options;
        options.skip_system_fonts = true;
        d.fonts = std::make_unique<text::FontDatabase>(options);
        (void)d.fonts->add_font_dir(std::string(VELLUM_FIXTURES_DIR) + "/fonts");
        (void)d.fonts->add_font_dir("/usr/share/fonts/truetype/dejavu");
        for (const char* text : kDocuments) {
            SvgOptions svg;
            svg.fonts = d.fonts.get();
            Result<SvgDocument> doc = parse_svg(text, svg);
            if (doc) d.scenes.push_back(std::move(doc->scene));
        }
        return d;
    }();
    return docs;
}

RenderOptions options_for(const Scene& scene) {
    RenderOptions o;
    o.width_px = 2 * static_cast<int>(scene.width);
    o.height_px = 2 * static_cast<int>(scene.height);
    o.view = Transform::scale(2, 2);
    return o;
}

// Every scene through `renderer`, in the order of `order`; the pixmaps in scene order.
std::vector<Pixmap> render_all(Renderer& renderer, const std::vector<std::size_t>& order,
                               std::string* error) {
    const std::vector<Scene>& scenes = documents().scenes;
    std::vector<Pixmap> out(scenes.size());
    for (const std::size_t i : order) {
        Result<Pixmap> p = renderer.render(scenes[i], options_for(scenes[i]));
        if (!p) {
            *error = p.error().message;
            return {};
        }
        out[i] = std::move(*p);
    }
    return out;
}

bool same_bytes(const Pixmap& a, const Pixmap& b) {
    if (a.width() != b.width() || a.height() != b.height()) return false;
    for (int y = 0; y < a.height(); ++y) {
        if (!std::equal(a.row(y).begin(), a.row(y).end(), b.row(y).begin())) return false;
    }
    return true;
}

// Pixels with any coverage: a document that drew nothing would make the comparison vacuous.
int inked_pixels(const Pixmap& p) {
    int n = 0;
    for (int y = 0; y < p.height(); ++y) {
        for (const Rgba8& px : p.row(y)) n += px.a != 0 ? 1 : 0;
    }
    return n;
}

class ThreadsTest : public testing::TestWithParam<GlContextKind> {};

TEST_P(ThreadsTest, RenderersOnSeveralThreadsGiveTheBytesOfOneThread) {
    const std::size_t count = documents().scenes.size();
    ASSERT_EQ(count, std::size(kDocuments));
    std::vector<std::size_t> in_turn(count);
    for (std::size_t i = 0; i < count; ++i) in_turn[i] = i;

    // The reference: one thread, one renderer of each kind, every scene in turn.
    std::vector<Pixmap> gl_reference, cairo_reference;
    std::string error;
    {
        Result<std::unique_ptr<GlRenderer>> gl = GlRenderer::create(GetParam());
        if (!gl && GetParam() == GlContextKind::kEgl) GTEST_SKIP() << gl.error().message;
        ASSERT_TRUE(gl) << gl.error().message;
        gl_reference = render_all(**gl, in_turn, &error);
        ASSERT_EQ(gl_reference.size(), count) << error;
        CairoRenderer cairo;
        cairo_reference = render_all(cairo, in_turn, &error);
        ASSERT_EQ(cairo_reference.size(), count) << error;
    }
    for (std::size_t i = 0; i < count; ++i) {
        // At least a tenth of the frame inked (the text document's is the smallest share).
        const int min_ink = gl_reference[i].width() * gl_reference[i].height() / 10;
        EXPECT_GT(inked_pixels(gl_reference[i]), min_ink) << "document " << i;
        EXPECT_GT(inked_pixels(cairo_reference[i]), min_ink) << "document " << i;
    }

    // kThreads threads at once, each with renderers of its own, each starting at another scene
    // so different documents are in flight together, twice over (state left by one frame
    // must not leak into the next).
    struct Outcome {
        std::vector<std::vector<Pixmap>> gl, cairo;
        std::string error;
    };
    std::vector<Outcome> outcomes(kThreads);
    std::vector<std::thread> threads;
    for (int t = 0; t < kThreads; ++t) {
        threads.emplace_back([&, t] {
            Outcome& out = outcomes[static_cast<std::size_t>(t)];
            Result<std::unique_ptr<GlRenderer>> gl = GlRenderer::create(GetParam());
            if (!gl) {
                out.error = gl.error().message;
                return;
            }
            CairoRenderer cairo;
            std::vector<std::size_t> order = in_turn;
            std::rotate(order.begin(), order.begin() + t % static_cast<int>(count), order.end());
            for (int round = 0; round < kRounds; ++round) {
                out.gl.push_back(render_all(**gl, order, &out.error));
                out.cairo.push_back(render_all(cairo, order, &out.error));
            }
        });
    }
    for (std::thread& th : threads) th.join();

    for (int t = 0; t < kThreads; ++t) {
        const Outcome& out = outcomes[static_cast<std::size_t>(t)];
        ASSERT_TRUE(out.error.empty()) << "thread " << t << ": " << out.error;
        ASSERT_EQ(out.gl.size(), static_cast<std::size_t>(kRounds));
        for (int round = 0; round < kRounds; ++round) {
            const auto r = static_cast<std::size_t>(round);
            ASSERT_EQ(out.gl[r].size(), count);
            ASSERT_EQ(out.cairo[r].size(), count);
            for (std::size_t i = 0; i < count; ++i) {
                EXPECT_TRUE(same_bytes(out.gl[r][i], gl_reference[i]))
                    << "GL, thread " << t << ", round " << round << ", document " << i;
                EXPECT_TRUE(same_bytes(out.cairo[r][i], cairo_reference[i]))
                    << "Cairo, thread " << t << ", round " << round << ", document " << i;
            }
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Contexts, ThreadsTest,
                         testing::Values(GlContextKind::kOsMesa, GlContextKind::kEgl),
                         [](const testing::TestParamInfo<GlContextKind>& p) {
                             return p.param == GlContextKind::kOsMesa ? "OsMesa" : "Egl";
                         });

}  // namespace
}  // namespace vellum
