#pragma once

// The command line of `vellum render`: what it asks for, parsed and checked (args.cpp).

#include <optional>
#include <string>
#include <vector>

#include "vellum/gl_backend/gl_renderer.h"
#include "vellum/scene/renderer.h"

namespace vellum::cli {

/// Exit codes: 0 success, 1 bad input (that document's output is not written), 2 bad usage.
inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 1;
inline constexpr int kExitUsage = 2;

/// `vellum --help`.
extern const char* const kUsage;

/// The default output budget, 2^26 pixels (an 8192 px square): a hostile document's declared
/// size cannot make a render run for minutes; --max-pixels raises it up to kMaxGlPixels.
inline constexpr double kDefaultMaxPixels = 67108864.0;
/// The GL backend's caps, which bound time rather than memory (it tiles and streams): 2^31
/// pixels is a 46341 px square poster, and PNG itself allows 2^31 − 1 per side.
inline constexpr double kMaxGlSidePx = 1 << 20;
inline constexpr double kMaxGlPixels = 2147483648.0;
/// The largest output side the Cairo reference renders: its image surfaces stop at 32767, and
/// 16384 keeps a whole RGBA8 frame at 1 GiB.
inline constexpr int kMaxCairoSidePx = 16384;

/// The font options: they build the FontDatabase text is laid out with (fonts.h).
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

/// How much the CLI says on stderr besides errors.
enum class Chatter : std::uint8_t {
    kQuiet,    ///< --quiet: errors only (no progress, no warnings of batch naming).
    kNormal,   ///< Progress on renders past a second. Default.
    kVerbose,  ///< --verbose: also document warnings and the GL renderer's name.
};

/// Everything `vellum render` was asked.
struct RenderArgs {
    /// The documents, in order ("-" is stdin). One, or several for a batch.
    std::vector<std::string> inputs;
    /// --list FILE ("-" for stdin): more inputs, one path a line (empty lines skipped).
    std::optional<std::string> list_file;
    /// -o: the PNG ("-" stdout), or in batch mode the output directory.
    std::string output;
    std::string backend = "gl";
    GlContextKind gl_context = GlContextKind::kOsMesa;
    Antialias antialias = Antialias::kAnalytic;
    TextMode text_mode = TextMode::kAuto;
    std::optional<int> width_px;
    std::optional<int> height_px;
    std::optional<double> zoom;
    double max_pixels = kDefaultMaxPixels;
    /// The document-wide work budget (scene/work_budget.h); 0 = no limit.
    double max_work = kDefaultMaxWork;
    Color background = Color::transparent();
    /// --halftone CELL[,ANGLE] and --halftone-mode (image/halftone.h); off by default.
    Halftone halftone;
    FontOptions fonts;
    Chatter chatter = Chatter::kNormal;
    /// --no-external clears it: image elements then read no files.
    bool allow_external = true;
    /// --resources-dir DIR, repeatable: more trees image elements may read
    /// (SvgOptions::resource_dirs).
    std::vector<std::string> resource_dirs;
    /// --jobs N: documents rendered at once in a batch. Range [1, 256]. Default: 1.
    int jobs = 1;
    /// --progress-delay S: progress shows once a render has taken this long (0: always).
    /// Range [0, ∞). Default: 1 s.
    double progress_delay_s = 1.0;

    bool verbose() const { return chatter == Chatter::kVerbose; }
};

/// Parses `render`'s arguments (after the word "render") into `args`; returns the message of
/// a usage error. Batch or not is decided later (batch.h), once the list is read.
std::optional<std::string> parse_render_args(const std::vector<std::string>& argv,
                                             RenderArgs& args);

/// A whole number of pixels as text; the size may be far past any integer type (a document's
/// height of 3e38 px), where a cast would be undefined.
std::string format_px(double px);

/// Prints "vellum: error: MESSAGE" and the --help hint; returns kExitUsage.
int usage_error(const std::string& message);
/// Prints "vellum: error: MESSAGE"; returns kExitBadInput.
int input_error(const std::string& message);

}  // namespace vellum::cli
