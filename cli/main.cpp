// The vellum executable: `render` and `compare`, exactly the contract of docs/architecture.md §6.
// Exit codes: 0 success, 1 bad input (nothing written), 2 bad usage.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include "vellum/cairo_ref/cairo_renderer.h"
#include "vellum/gl_backend/gl_renderer.h"
#include "vellum/image/diff.h"
#include "vellum/image/png.h"
#include "vellum/scene/work_budget.h"
#include "vellum/svg/svg.h"
#include "vellum/text/font_database.h"

namespace {

using namespace vellum;

// The largest output side the Cairo reference renders: its image surfaces stop at 32767, and
// 16384 keeps a whole RGBA8 frame at 1 GiB.
constexpr int kMaxCairoSidePx = 16384;
// The GL backend renders tile by tile and streams rows into the PNG, so memory stays bounded
// at any size; these caps bound the time instead: 2^31 pixels is a 46341 px square poster,
// and PNG itself allows 2^31 − 1 per side.
constexpr double kMaxGlSidePx = 1 << 20;
constexpr double kMaxGlPixels = 2147483648.0;
// The default output budget, 2^26 pixels (an 8192 px square): a hostile document's declared
// size cannot make a render run for minutes; --max-pixels raises it up to kMaxGlPixels.
constexpr double kDefaultMaxPixels = 67108864.0;

constexpr int kExitOk = 0;
constexpr int kExitBadInput = 1;
constexpr int kExitUsage = 2;

constexpr const char* kUsage =
    "usage: vellum render INPUT -o OUTPUT.png [--backend gl|cairo] [--aa analytic|msaa|none]\n"
    "                     [--gl-context osmesa|egl] [--text-mode auto|outline|atlas]\n"
    "                     [--width PX | --height PX | --zoom F] [--max-pixels N]\n"
    "                     [--max-work N]\n"
    "                     [--background COLOR]\n"
    "                     [--halftone CELL[,ANGLE]] [--halftone-mode color|gray]\n"
    "                     [--font-dir DIR]... [--skip-system-fonts] [--font-family NAME]\n"
    "                     [--serif-family NAME] [--sans-serif-family NAME]\n"
    "                     [--cursive-family NAME] [--fantasy-family NAME]\n"
    "                     [--monospace-family NAME] [--no-external] [--verbose]\n"
    "       vellum compare A.png B.png [--diff OUT.png] [--json]\n"
    "       vellum --version | --help\n"
    "\n"
    "INPUT and OUTPUT may be '-' for stdin and stdout. Exit status: 0 success, 1 bad input\n"
    "(no output is written), 2 bad usage.\n";

int usage_error(const std::string& message) {
    std::fprintf(stderr, "vellum: error: %s\nTry 'vellum --help' for usage.\n", message.c_str());
    return kExitUsage;
}

int input_error(const std::string& message) {
    std::fprintf(stderr, "vellum: error: %s\n", message.c_str());
    return kExitBadInput;
}

// The font options: they build the FontDatabase text is laid out with (make_font_database).
struct FontOptions {
    std::vector<std::string> font_dirs;
    bool skip_system_fonts = false;
    std::string default_family;
    std::string serif_family;
    std::string sans_serif_family;
    std::string cursive_family;
    std::string fantasy_family;
    std::string monospace_family;
};

struct RenderArgs {
    std::string input;
    std::string output;
    std::string backend = "gl";
    GlContextKind gl_context = GlContextKind::kOsMesa;
    Antialias antialias = Antialias::kAnalytic;
    TextMode text_mode = TextMode::kAuto;
    std::optional<int> width_px;
    std::optional<int> height_px;
    std::optional<double> zoom;
    double max_pixels = kDefaultMaxPixels;
    // The document-wide work budget (scene/work_budget.h); 0 = no limit.
    double max_work = kDefaultMaxWork;
    Color background = Color::transparent();
    // --halftone CELL[,ANGLE] and --halftone-mode (image/halftone.h); off by default.
    Halftone halftone;
    FontOptions fonts;
    bool verbose = false;
    // --no-external clears it: image elements then read no files.
    bool allow_external = true;
};

// A whole number of pixels as text; the size may be far past any integer type (a document's
// height of 3e38 px), where a cast would be undefined.
std::string format_px(double px) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.0f", px);
    return buf;
}

std::optional<double> parse_double(const std::string& s) {
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v)) return std::nullopt;
    return v;
}

std::optional<int> parse_positive_int(const std::string& s) {
    const std::optional<double> v = parse_double(s);
    if (!v || *v < 1.0 || *v > 1e9 || std::floor(*v) != *v) return std::nullopt;
    return static_cast<int>(*v);
}

// --halftone CELL[,ANGLE]: a cell side in [2, 256] px and an optional finite angle in degrees
// (default 45); keeps `halftone`'s mode. Returns an error message for a bad value.
std::optional<std::string> parse_halftone(const std::string& v, Halftone& halftone) {
    const std::size_t comma = v.find(',');
    const std::optional<double> cell = parse_double(v.substr(0, comma));
    std::optional<double> angle = 45.0;
    if (comma != std::string::npos) angle = parse_double(v.substr(comma + 1));
    // Checked in double before narrowing (a cast of 1e300 to float is undefined); 0 would mean
    // "off" to the library, but asking for a screen of cell 0 is a mistake here.
    const bool cell_ok =
        cell && *cell >= double{kHalftoneMinCellPx} && *cell <= double{kHalftoneMaxCellPx};
    if (!cell_ok || !angle) {
        return "invalid --halftone '" + v +
               "' (CELL[,ANGLE]: a cell of 2 to 256 px, an angle in degrees)";
    }
    halftone.cell_px = static_cast<float>(*cell);
    // Any finite angle: reduced first, so it fits a float whatever its size.
    halftone.angle_deg = static_cast<float>(std::fmod(*angle, 360.0));
    return std::nullopt;
}

// Parses `render` arguments; returns an error message for bad usage.
std::optional<std::string> parse_render_args(const std::vector<std::string>& argv,
                                             RenderArgs& args) {
    bool have_input = false;
    bool have_output = false;
    int size_options = 0;
    for (std::size_t i = 0; i < argv.size(); ++i) {
        const std::string& a = argv[i];
        auto value = [&](std::string& out) -> bool {
            if (i + 1 >= argv.size()) return false;
            out = argv[++i];
            return true;
        };
        std::string v;
        if (a == "-o" || a == "--output") {
            if (!value(v)) return "missing value for " + a;
            args.output = v;
            have_output = true;
        } else if (a == "--backend") {
            if (!value(v)) return "missing value for --backend";
            if (v != "gl" && v != "cairo") return "unknown backend '" + v + "' (gl or cairo)";
            args.backend = v;
        } else if (a == "--gl-context") {
            if (!value(v)) return "missing value for --gl-context";
            if (v == "osmesa") {
                args.gl_context = GlContextKind::kOsMesa;
            } else if (v == "egl") {
                args.gl_context = GlContextKind::kEgl;
            } else {
                return "unknown GL context '" + v + "' (osmesa or egl)";
            }
        } else if (a == "--aa") {
            if (!value(v)) return "missing value for --aa";
            if (v == "analytic") {
                args.antialias = Antialias::kAnalytic;
            } else if (v == "msaa") {
                args.antialias = Antialias::kMsaa;
            } else if (v == "none") {
                args.antialias = Antialias::kNone;
            } else {
                return "unknown antialiasing mode '" + v + "' (analytic, msaa or none)";
            }
        } else if (a == "--text-mode") {
            if (!value(v)) return "missing value for --text-mode";
            if (v == "auto") {
                args.text_mode = TextMode::kAuto;
            } else if (v == "outline") {
                args.text_mode = TextMode::kOutline;
            } else if (v == "atlas") {
                args.text_mode = TextMode::kAtlas;
            } else {
                return "unknown text mode '" + v + "' (auto, outline or atlas)";
            }
        } else if (a == "--width" || a == "--height") {
            if (!value(v)) return "missing value for " + a;
            const std::optional<int> px = parse_positive_int(v);
            if (!px) return "invalid " + a + " '" + v + "' (a whole number of pixels >= 1)";
            (a == "--width" ? args.width_px : args.height_px) = *px;
            ++size_options;
        } else if (a == "--zoom") {
            if (!value(v)) return "missing value for --zoom";
            const std::optional<double> z = parse_double(v);
            if (!z || !(*z > 0.0)) return "invalid --zoom '" + v + "' (a number > 0)";
            args.zoom = *z;
            ++size_options;
        } else if (a == "--max-pixels") {
            if (!value(v)) return "missing value for --max-pixels";
            const std::optional<double> n = parse_double(v);
            if (!n || !(*n >= 1.0) || *n > kMaxGlPixels) {
                return "invalid --max-pixels '" + v + "' (1 to 2147483648)";
            }
            args.max_pixels = std::floor(*n);
        } else if (a == "--max-work") {
            if (!value(v)) return "missing value for --max-work";
            const std::optional<double> n = parse_double(v);
            if (!n || !(*n >= 0.0)) return "invalid --max-work '" + v + "' (a number >= 0)";
            args.max_work = *n;
        } else if (a == "--halftone") {
            if (!value(v)) return "missing value for --halftone";
            if (std::optional<std::string> err = parse_halftone(v, args.halftone)) return err;
        } else if (a == "--halftone-mode") {
            if (!value(v)) return "missing value for --halftone-mode";
            if (v == "color") {
                args.halftone.mode = Halftone::Mode::kPerChannel;
            } else if (v == "gray") {
                args.halftone.mode = Halftone::Mode::kGray;
            } else {
                return "unknown halftone mode '" + v + "' (color or gray)";
            }
        } else if (a == "--background") {
            if (!value(v)) return "missing value for --background";
            const std::optional<Color> c = parse_svg_color(v);
            if (!c) return "invalid --background colour '" + v + "'";
            args.background = *c;
        } else if (a == "--font-dir") {
            if (!value(v)) return "missing value for --font-dir";
            args.fonts.font_dirs.push_back(v);
        } else if (a == "--skip-system-fonts") {
            args.fonts.skip_system_fonts = true;
        } else if (a == "--no-external") {
            // image elements load data: URIs only, never files (SvgOptions::allow_external).
            args.allow_external = false;
        } else if (a == "--font-family" || a == "--serif-family" || a == "--sans-serif-family" ||
                   a == "--cursive-family" || a == "--fantasy-family" ||
                   a == "--monospace-family") {
            if (!value(v)) return "missing value for " + a;
            std::string& target = a == "--font-family"         ? args.fonts.default_family
                                  : a == "--serif-family"      ? args.fonts.serif_family
                                  : a == "--sans-serif-family" ? args.fonts.sans_serif_family
                                  : a == "--cursive-family"    ? args.fonts.cursive_family
                                  : a == "--fantasy-family"    ? args.fonts.fantasy_family
                                                               : args.fonts.monospace_family;
            target = v;
        } else if (a == "--verbose" || a == "-v") {
            args.verbose = true;
        } else if (a.size() > 1 && a[0] == '-') {
            return "unknown option '" + a + "'";
        } else if (!have_input) {
            args.input = a;
            have_input = true;
        } else {
            return "unexpected argument '" + a + "'";
        }
    }
    if (!have_input) return std::string("missing INPUT");
    if (!have_output) return std::string("missing -o OUTPUT.png");
    if (size_options > 1) return std::string("--width, --height and --zoom are exclusive");
    return std::nullopt;
}

// The font database for <text>: --font-dir directories first (in order), system fonts unless
// --skip-system-fonts, then the family mappings that were given. An unreadable --font-dir is
// a warning, not an error: the text then falls back to whatever fonts remain.
std::unique_ptr<text::FontDatabase> make_font_database(const FontOptions& options) {
    text::FontDatabaseOptions db_options;
    db_options.skip_system_fonts = options.skip_system_fonts;
    auto db = std::make_unique<text::FontDatabase>(db_options);
    for (const std::string& dir : options.font_dirs) {
        if (Result<int> added = db->add_font_dir(dir); !added) {
            std::fprintf(stderr, "vellum: warning: --font-dir %s: %s\n", dir.c_str(),
                         added.error().message.c_str());
        }
    }
    const std::pair<const std::string*, text::GenericFamily> generics[] = {
        {&options.serif_family, text::GenericFamily::kSerif},
        {&options.sans_serif_family, text::GenericFamily::kSansSerif},
        {&options.cursive_family, text::GenericFamily::kCursive},
        {&options.fantasy_family, text::GenericFamily::kFantasy},
        {&options.monospace_family, text::GenericFamily::kMonospace},
    };
    for (const auto& [family, generic] : generics) {
        if (!family->empty()) db->set_generic_family(generic, *family);
    }
    if (!options.default_family.empty()) db->set_default_family(options.default_family);
    return db;
}

int run_render(const std::vector<std::string>& argv) {
    RenderArgs args;
    if (const std::optional<std::string> err = parse_render_args(argv, args)) {
        return usage_error(*err);
    }
    SvgOptions svg_options;
    svg_options.filename = args.input == "-" ? "<stdin>" : args.input;
    const std::unique_ptr<text::FontDatabase> fonts = make_font_database(args.fonts);
    svg_options.fonts = fonts.get();
    svg_options.allow_external = args.allow_external;
    Result<SvgDocument> doc = load_svg(args.input, svg_options);
    if (!doc) return input_error(doc.error().message);
    if (args.verbose) {
        for (const Diagnostic& d : doc->diagnostics) {
            std::fprintf(stderr, "vellum: warning: %s:%d:%d: %s\n", svg_options.filename.c_str(),
                         d.pos.line, d.pos.column, d.message.c_str());
        }
    }
    const Scene& scene = doc->scene;
    const double w = scene.width;
    const double h = scene.height;
    if (!(w > 0.0) || !(h > 0.0)) return input_error(svg_options.filename + ": empty document");
    // The output size: --width keeps the aspect with the height rounded (resvg's harness);
    // otherwise the document size, rounded up so nothing is cut.
    double out_w = std::ceil(w);
    double out_h = std::ceil(h);
    if (args.width_px) {
        out_w = *args.width_px;
        out_h = std::max(1.0, std::round(*args.width_px * h / w));
    } else if (args.height_px) {
        out_h = *args.height_px;
        out_w = std::max(1.0, std::round(*args.height_px * w / h));
    } else if (args.zoom) {
        out_w = std::max(1.0, std::round(w * *args.zoom));
        out_h = std::max(1.0, std::round(h * *args.zoom));
    }
    const bool cairo = args.backend == "cairo";
    const double max_side = cairo ? kMaxCairoSidePx : kMaxGlSidePx;
    if (out_w > max_side || out_h > max_side || out_w * out_h > kMaxGlPixels) {
        return input_error(svg_options.filename + ": output size " + format_px(out_w) + "x" +
                           format_px(out_h) + " exceeds the " +
                           (cairo ? std::to_string(kMaxCairoSidePx) + " px per side limit of "
                                                                      "the cairo backend"
                                  : std::string("limit of 2^31 pixels")));
    }
    if (out_w * out_h > args.max_pixels) {
        return input_error(svg_options.filename + ": output size " + format_px(out_w) + "x" +
                           format_px(out_h) + " exceeds " + format_px(args.max_pixels) +
                           " pixels (raise the limit with --max-pixels N)");
    }
    RenderOptions options;
    options.width_px = static_cast<int>(out_w);
    options.height_px = static_cast<int>(out_h);
    options.view = Transform::scale(out_w / w, out_h / h);
    options.background = args.background;
    options.antialias = args.antialias;
    options.text_mode = args.text_mode;
    options.halftone = args.halftone;
    options.max_work = args.max_work;
    // The work budget once here, before a GL context is made, so a hostile document fails in
    // milliseconds; the renderers then skip it. From the report rather than through
    // check_work_budget, to name the first item past the limit as FILE:LINE:COL; no walk at
    // all with --max-work 0.
    if (options.max_work > 0.0) {
        const WorkReport report = estimate_work(scene, options, options.max_work);
        if (const Status st = check_work_report(report, options.max_work); !st) {
            const SourcePos& at = report.first_over_source;
            const std::string where = at.line > 0
                                          ? svg_options.filename + ":" + std::to_string(at.line) +
                                                ":" + std::to_string(at.column)
                                          : svg_options.filename;
            return input_error(where + ": " + st.error().message +
                               " (raise the limit with --max-work N; 0 = no limit)");
        }
    }
    options.max_work = 0.0;
    // Parts of the scene a renderer left out (RenderWarning), each printed once.
    std::set<std::tuple<int, int, std::string>> warned;
    options.on_warning = [&](const RenderWarning& warning) {
        if (!warned.emplace(warning.source.line, warning.source.column, warning.message).second) {
            return;
        }
        std::fprintf(stderr, "vellum: warning: %s:%d:%d: %s\n", svg_options.filename.c_str(),
                     warning.source.line, warning.source.column, warning.message.c_str());
    };

    if (cairo) {
        Result<Pixmap> pixmap = CairoRenderer().render(scene, options);
        if (!pixmap) return input_error(pixmap.error().message);
        if (const Status st = write_png(*pixmap, args.output); !st) {
            return input_error(st.error().message);
        }
        return kExitOk;
    }
    Result<std::unique_ptr<GlRenderer>> gl = GlRenderer::create(args.gl_context);
    if (!gl) return input_error("GL backend: " + gl.error().message);
    // Which GL drew it (a GPU, or llvmpipe when EGL fell back to Mesa's software device).
    if (args.verbose) std::fprintf(stderr, "vellum: GL: %s\n", gl.value()->description().c_str());
    // Tiled and streamed: outputs past the largest framebuffer render band by band.
    if (const Status st = gl.value()->render_to_png(scene, options, args.output); !st) {
        return input_error(st.error().message);
    }
    return kExitOk;
}

int run_compare(const std::vector<std::string>& argv) {
    std::vector<std::string> files;
    std::optional<std::string> diff_path;
    bool json = false;
    for (std::size_t i = 0; i < argv.size(); ++i) {
        const std::string& a = argv[i];
        if (a == "--diff") {
            if (i + 1 >= argv.size()) return usage_error("missing value for --diff");
            diff_path = argv[++i];
        } else if (a == "--json") {
            json = true;
        } else if (a.size() > 1 && a[0] == '-') {
            return usage_error("unknown option '" + a + "'");
        } else {
            files.push_back(a);
        }
    }
    if (files.size() != 2) return usage_error("compare needs exactly two PNG files");
    Result<Pixmap> a = read_png(files[0]);
    if (!a) return input_error(a.error().message);
    Result<Pixmap> b = read_png(files[1]);
    if (!b) return input_error(b.error().message);
    const DiffStats s = compare_images(*a, *b);
    if (diff_path) {
        if (const Status st = write_png(diff_image(*a, *b), *diff_path); !st) {
            return input_error(st.error().message);
        }
    }
    // PSNR is +inf for identical images; JSON has no infinity, so it becomes null there.
    const bool finite_psnr = std::isfinite(s.psnr_db);
    if (json) {
        std::printf(
            "{\"max_channel_diff\": %d, \"mean_abs_diff\": %.6f, \"pixels_over_threshold\": "
            "%lld, \"percent_over\": %.6f, \"psnr_db\": %s, \"edge_pixels_over\": %lld, "
            "\"interior_pixels_over\": %lld, \"pixel_count\": %lld}\n",
            s.max_channel_diff, s.mean_abs_diff, static_cast<long long>(s.pixels_over_threshold),
            s.percent_over(), finite_psnr ? std::to_string(s.psnr_db).c_str() : "null",
            static_cast<long long>(s.edge_pixels_over),
            static_cast<long long>(s.interior_pixels_over), static_cast<long long>(s.pixel_count));
    } else {
        std::printf(
            "max_channel_diff=%d mean_abs_diff=%.6f pixels_over_threshold=%lld "
            "percent_over=%.6f psnr_db=%s edge_pixels_over=%lld interior_pixels_over=%lld "
            "pixel_count=%lld\n",
            s.max_channel_diff, s.mean_abs_diff, static_cast<long long>(s.pixels_over_threshold),
            s.percent_over(), finite_psnr ? std::to_string(s.psnr_db).c_str() : "inf",
            static_cast<long long>(s.edge_pixels_over),
            static_cast<long long>(s.interior_pixels_over), static_cast<long long>(s.pixel_count));
    }
    return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty()) return usage_error("missing command");
    const std::string& command = args[0];
    if (command == "--help" || command == "-h" || command == "help") {
        std::fputs(kUsage, stdout);
        return kExitOk;
    }
    if (command == "--version") {
        std::printf("vellum %s\n", VELLUM_VERSION);
        return kExitOk;
    }
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    for (const std::string& a : rest) {
        if (a == "--help" || a == "-h") {
            std::fputs(kUsage, stdout);
            return kExitOk;
        }
    }
    if (command == "render") return run_render(rest);
    if (command == "compare") return run_compare(rest);
    return usage_error("unknown command '" + command + "'");
}
