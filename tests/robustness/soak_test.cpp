// The soak test (issue #12, "long runs"): one GL renderer and one Cairo renderer kept for the
// whole run render thousands of varied frames (the fixtures, random documents with layers,
// clips, masks, gradients, patterns and text, and images through the API) at small sizes, and
// the process's resident memory and the GL backend's live objects must stay flat after a
// warm-up.
//
//   soak_test [--frames N] [--warmup W] [--verbose]     (defaults 10000 and 500; --verbose
//   prints each frame that sets a new high of live GL objects)
//
// Prints the figures; exit status 1 when a render fails or a bound below is broken.

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "test_fonts.h"
#include "vellum/cairo_ref/cairo_renderer.h"
#include "vellum/gl_backend/gl_renderer.h"
#include "vellum/svg/svg.h"
#include "vellum/vector/path_builder.h"

namespace vellum {
namespace {

// Resident memory may grow by this much between the end of the warm-up and the end of the run:
// glibc's arenas and Mesa's caches settle within a few hundred frames, and what remains is
// fragmentation, a few MiB at most; a leak of one 64 × 64 frame per frame (16 KiB) would add
// 150 MiB over 9,500 frames.
constexpr double kMaxRssGrowthMib = 8.0;
// Live GL objects may exceed the warm-up's highest count by this many at any later frame: a
// combination of shader modes first met after the warm-up links one more program (two
// objects with its shaders), and the program cache holds one per combination met; anything
// per frame would add thousands.
constexpr std::size_t kMaxGlObjectGrowth = 8;

double rss_mib() {
    std::ifstream statm("/proc/self/statm");
    long pages = 0;
    long resident = 0;
    statm >> pages >> resident;
    return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) /
           (1024.0 * 1024.0);
}

// A random document of a few shapes, each kind of paint and layer the renderers have, and
// text; one per frame from its own seed.
std::string random_document(std::mt19937& rng) {
    auto num = [&](int lo, int hi) {
        return std::to_string(std::uniform_int_distribution<int>(lo, hi)(rng));
    };
    auto colour = [&] {
        static const char* const kColours[] = {"red", "#0a0", "blue", "#f80c", "black", "teal"};
        return std::string(kColours[std::uniform_int_distribution<int>(0, 5)(rng)]);
    };
    std::string s =
        "<svg xmlns='http://www.w3.org/2000/svg' width='64' height='64'>"
        "<defs><linearGradient id='lg'><stop stop-color='" +
        colour() + "'/><stop offset='1' stop-color='" + colour() +
        "'/></linearGradient>"
        "<radialGradient id='rg'><stop stop-color='" +
        colour() + "'/><stop offset='1' stop-color='" + colour() + "' stop-opacity='0.3'/>" +
        "</radialGradient><pattern id='pt' width='" + num(3, 12) + "' height='" + num(3, 12) +
        "' patternUnits='userSpaceOnUse'><circle cx='2' cy='2' r='2' fill='" + colour() +
        "'/></pattern><clipPath id='cp'><circle cx='32' cy='32' r='" + num(10, 30) +
        "'/></clipPath><mask id='mk'><rect width='64' height='64' fill='#888'/></mask></defs>";
    static const char* const kPaints[] = {"url(#lg)", "url(#rg)", "url(#pt)", "#36c", "none"};
    const int shapes = std::uniform_int_distribution<int>(1, 6)(rng);
    for (int i = 0; i < shapes; ++i) {
        const std::string fill = kPaints[std::uniform_int_distribution<int>(0, 4)(rng)];
        const std::string attrs = " fill='" + fill + "' stroke='" + colour() + "' stroke-width='" +
                                  num(0, 4) + "' opacity='0." + num(3, 9) + "'";
        switch (std::uniform_int_distribution<int>(0, 5)(rng)) {
            case 0:
                s += "<rect x='" + num(-8, 40) + "' y='" + num(-8, 40) + "' width='" + num(1, 40) +
                     "' height='" + num(1, 40) + "' rx='" + num(0, 6) + "'" + attrs + "/>";
                break;
            case 1:
                s += "<circle cx='" + num(0, 64) + "' cy='" + num(0, 64) + "' r='" + num(1, 30) +
                     "'" + attrs + "/>";
                break;
            case 2:
                s += "<path d='M" + num(0, 64) + " " + num(0, 64) + " C" + num(0, 64) + " " +
                     num(0, 64) + " " + num(0, 64) + " " + num(0, 64) + " " + num(0, 64) + " " +
                     num(0, 64) + "Z' stroke-dasharray='" + num(1, 5) + " " + num(1, 5) + "'" +
                     attrs + "/>";
                break;
            case 3:
                s += "<g opacity='0.6' transform='rotate(" + num(0, 90) + " 32 32)'><rect x='8' " +
                     "y='8' width='30' height='20'" + attrs + "/><ellipse cx='40' cy='40' " +
                     "rx='12' ry='6' fill='" + colour() + "'/></g>";
                break;
            case 4:
                s += std::string("<g ") +
                     (std::uniform_int_distribution<int>(0, 1)(rng) ? "clip-path='url(#cp)'"
                                                                    : "mask='url(#mk)'") +
                     "><rect width='64' height='64'" + attrs + "/></g>";
                break;
            default:
                s += "<text x='" + num(0, 30) + "' y='" + num(12, 60) + "' font-size='" +
                     num(6, 40) + "' fill='" + colour() + "'>Soak " + num(0, 9999) + "</text>";
                break;
        }
    }
    return s + "</svg>";
}

// An image drawn through the API: random pixels, new each time, painting a rectangle.
Node image_node(std::mt19937& rng) {
    const int side = std::uniform_int_distribution<int>(1, 24)(rng);
    auto pixels = std::make_shared<Pixmap>(side, side);
    for (int y = 0; y < side; ++y) {
        for (int x = 0; x < side; ++x) {
            const auto a = static_cast<std::uint8_t>(rng() & 0xFF);
            const auto c = static_cast<std::uint8_t>(rng() % (a + 1u));
            pixels->at(x, y) = Rgba8{c, static_cast<std::uint8_t>(c / 2), 0, a};
        }
    }
    ImagePaint paint;
    paint.image = std::move(pixels);
    paint.transform = Transform::scale(40.0 / side, 40.0 / side);
    paint.filter = ImageFilter::kSmooth;
    Shape shape;
    shape.path = std::make_shared<const Path>(
        *PathBuilder().add_rect(Rect::from_xywh(8, 8, 40, 40)).finish());
    shape.fill = FillStyle{std::move(paint), FillRule::kNonZero, 1.0f};
    return Node{std::move(shape)};
}

int run(int frames, int warmup, bool verbose) {
    auto gl = GlRenderer::create(GlContextKind::kOsMesa);
    if (!gl) {
        std::fprintf(stderr, "soak: no GL renderer: %s\n", gl.error().message.c_str());
        return 1;
    }
    CairoRenderer cairo;
    text::FontDatabase fonts = testing::make_fonts();
    SvgOptions svg_options;
    svg_options.fonts = &fonts;

    std::vector<Scene> fixtures;
    for (const auto& entry :
         std::filesystem::directory_iterator(std::string(VELLUM_FIXTURES_DIR) + "/svg")) {
        Result<SvgDocument> doc = load_svg(entry.path().string(), svg_options);
        if (doc) fixtures.push_back(std::move(doc->scene));  // malformed fixtures fail: skipped
    }
    std::mt19937 rng(12);
    double rss_warm = 0.0;
    std::size_t objects_warm_max = 0;
    std::size_t objects_warm = 0;
    std::size_t objects_max_after = 0;
    const auto start = std::chrono::steady_clock::now();
    for (int frame = 0; frame < frames; ++frame) {
        Scene scene;
        if (frame % 4 == 0 && !fixtures.empty()) {
            scene = fixtures[static_cast<std::size_t>(frame / 4) % fixtures.size()];
        } else {
            Result<SvgDocument> doc = parse_svg(random_document(rng), svg_options);
            if (!doc) {
                std::fprintf(stderr, "soak: frame %d: %s\n", frame, doc.error().message.c_str());
                return 1;
            }
            scene = std::move(doc->scene);
            if (frame % 3 == 0) scene.root.children.push_back(image_node(rng));
        }
        // Sizes and modes change every few dozen frames, so the targets are remade often but
        // not every frame (that alone would be most of the run time).
        RenderOptions options;
        options.width_px = 48 + 16 * (frame / 64 % 3);
        options.height_px = 64;
        options.view = Transform::scale(static_cast<double>(options.width_px) /
                                            static_cast<double>(std::max(scene.width, 1.0f)),
                                        static_cast<double>(options.height_px) /
                                            static_cast<double>(std::max(scene.height, 1.0f)));
        options.antialias = frame / 32 % 5 == 0 ? Antialias::kMsaa : Antialias::kAnalytic;
        options.background = Color::white();
        for (Renderer* r : {static_cast<Renderer*>(gl->get()), static_cast<Renderer*>(&cairo)}) {
            Result<Pixmap> out = r->render(scene, options);
            if (!out) {
                std::fprintf(stderr, "soak: frame %d: %s\n", frame, out.error().message.c_str());
                return 1;
            }
        }
        const std::size_t objects = GlRenderer::live_objects();
        if (verbose && objects > std::max(objects_warm_max, objects_max_after)) {
            std::printf("frame %d: %zu GL objects, %.1f MiB\n", frame, objects, rss_mib());
        }
        if (frame < warmup) {
            objects_warm_max = std::max(objects_warm_max, objects);
        } else {
            objects_max_after = std::max(objects_max_after, objects);
        }
        if (frame + 1 == warmup) {
            rss_warm = rss_mib();
            objects_warm = objects;
        }
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double rss_end = rss_mib();
    const std::size_t objects_end = GlRenderer::live_objects();
    std::printf(
        "soak: %d frames (GL and Cairo each) in %.1f s; RSS after %d warm-up frames %.1f MiB, at "
        "the end %.1f MiB (%+.1f, bound %.0f); GL objects after warm-up %zu (warm-up max %zu), "
        "at the end %zu, max after warm-up %zu (bound +%zu)\n",
        frames, seconds, warmup, rss_warm, rss_end, rss_end - rss_warm, kMaxRssGrowthMib,
        objects_warm, objects_warm_max, objects_end, objects_max_after, kMaxGlObjectGrowth);
    if (frames <= warmup) return 0;
    bool ok = true;
    if (rss_end - rss_warm > kMaxRssGrowthMib) {
        std::fprintf(stderr, "soak: resident memory grew %.1f MiB after the warm-up\n",
                     rss_end - rss_warm);
        ok = false;
    }
    if (objects_max_after > objects_warm_max + kMaxGlObjectGrowth) {
        std::fprintf(stderr, "soak: live GL objects grew from %zu to %zu after the warm-up\n",
                     objects_warm_max, objects_max_after);
        ok = false;
    }
    return ok ? 0 : 1;
}

}  // namespace
}  // namespace vellum

int main(int argc, char** argv) {
    int frames = 10000;
    int warmup = 500;
    bool verbose = false;
    for (int i = 1; i < argc; i += 2) {
        const std::string a = argv[i];
        if (a == "--verbose") {
            verbose = true;
            --i;
        } else if (i + 1 >= argc) {
            std::fprintf(stderr, "usage: soak_test [--frames N] [--warmup W] [--verbose]\n");
            return 2;
        } else if (a == "--frames") {
            frames = std::atoi(argv[i + 1]);
        } else if (a == "--warmup") {
            warmup = std::atoi(argv[i + 1]);
        } else {
            std::fprintf(stderr, "usage: soak_test [--frames N] [--warmup W] [--verbose]\n");
            return 2;
        }
    }
    return vellum::run(frames, warmup, verbose);
}
