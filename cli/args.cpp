// Parsing and checking `vellum render`'s arguments (args.h).
#include "args.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "vellum/svg/svg.h"

namespace vellum::cli {
namespace {

// --jobs' upper bound: each job holds a renderer (a GL context with its targets), so a typo
// of 1000 cannot exhaust memory.
constexpr int kMaxJobs = 256;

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

}  // namespace

const char* const kUsage =
    "usage: vellum render INPUT -o OUTPUT.png [--backend gl|cairo] [--aa analytic|msaa|none]\n"
    "                     [--gl-context osmesa|egl] [--text-mode auto|outline|atlas]\n"
    "                     [--width PX | --height PX | --zoom F] [--max-pixels N]\n"
    "                     [--max-work N]\n"
    "                     [--background COLOR]\n"
    "                     [--halftone CELL[,ANGLE]] [--halftone-mode color|gray]\n"
    "                     [--font-dir DIR]... [--skip-system-fonts] [--font-family NAME]\n"
    "                     [--serif-family NAME] [--sans-serif-family NAME]\n"
    "                     [--cursive-family NAME] [--fantasy-family NAME]\n"
    "                     [--monospace-family NAME] [--no-external] [--resources-dir DIR]...\n"
    "                     [--quiet | --verbose]\n"
    "                     [--progress-delay SECONDS]\n"
    "       vellum render INPUT... [--list FILE] -o OUTDIR/ [--jobs N] [options as above]\n"
    "       vellum compare A.png B.png [--diff OUT.png] [--json]\n"
    "       vellum --version | --help\n"
    "\n"
    "INPUT and OUTPUT may be '-' for stdin and stdout. Exit status: 0 success, 1 bad input\n"
    "(no output is written), 2 bad usage.\n"
    "\n"
    "Batch: with several inputs, --list FILE (one path a line; '-' reads them from stdin) or\n"
    "an -o that ends in '/' or names a directory, each document is rendered in one process\n"
    "to OUTDIR/NAME.png (NAME: its file name less .svg or .svgz; a name already taken gets\n"
    "-2, -3, ... in input order). A bad document is reported and the batch goes on; exit\n"
    "status 1 if any failed. --jobs N renders N documents at once (default 1).\n"
    "Renders past a second (--progress-delay) show progress on stderr: a bar on a terminal,\n"
    "plain lines otherwise; --quiet hides it.\n";

int usage_error(const std::string& message) {
    std::fprintf(stderr, "vellum: error: %s\nTry 'vellum --help' for usage.\n", message.c_str());
    return kExitUsage;
}

int input_error(const std::string& message) {
    std::fprintf(stderr, "vellum: error: %s\n", message.c_str());
    return kExitBadInput;
}

std::string format_px(double px) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.0f", px);
    return buf;
}

std::optional<std::string> parse_render_args(const std::vector<std::string>& argv,
                                             RenderArgs& args) {
    bool have_output = false;
    bool chatter_given = false;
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
        } else if (a == "--resources-dir") {
            if (!value(v)) return "missing value for --resources-dir";
            args.resource_dirs.push_back(v);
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
        } else if (a == "--verbose" || a == "-v" || a == "--quiet" || a == "-q") {
            const Chatter c = a == "--quiet" || a == "-q" ? Chatter::kQuiet : Chatter::kVerbose;
            if (chatter_given && args.chatter != c) {
                return std::string("--quiet and --verbose are exclusive");
            }
            args.chatter = c;
            chatter_given = true;
        } else if (a == "--list") {
            if (!value(v)) return "missing value for --list";
            if (args.list_file) return std::string("--list given twice");
            args.list_file = v;
        } else if (a == "--jobs" || a == "-j") {
            if (!value(v)) return "missing value for " + a;
            const std::optional<int> n = parse_positive_int(v);
            if (!n || *n > kMaxJobs) return "invalid " + a + " '" + v + "' (1 to 256)";
            args.jobs = *n;
        } else if (a == "--progress-delay") {
            if (!value(v)) return "missing value for --progress-delay";
            const std::optional<double> d = parse_double(v);
            if (!d || !(*d >= 0.0) || *d > 1e6) {
                return "invalid --progress-delay '" + v + "' (seconds >= 0)";
            }
            args.progress_delay_s = *d;
        } else if (a.size() > 1 && a[0] == '-') {
            return "unknown option '" + a + "'";
        } else {
            args.inputs.push_back(a);
        }
    }
    if (args.inputs.empty() && !args.list_file) return std::string("missing INPUT");
    if (!have_output) return std::string("missing -o OUTPUT.png");
    if (size_options > 1) return std::string("--width, --height and --zoom are exclusive");
    return std::nullopt;
}

}  // namespace vellum::cli
