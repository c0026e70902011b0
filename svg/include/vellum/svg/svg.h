#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vellum/base/result.h"
#include "vellum/scene/scene.h"

namespace vellum {

namespace text {
class FontDatabase;
}

/// A note about a valid document feature that was not rendered (or rendered partly).
struct Diagnostic {
    /// The element or attribute the note is about (SourcePos is scene.h's).
    SourcePos pos;
    std::string message;
};

/// The output size a document will be rendered at, when the caller knows it before parsing
/// (the CLI's --width, --height or --zoom; at most one is meant to be set). Raster images are
/// decoded no larger than they are drawn at that size (JPEG through libjpeg's DCT scaling, by
/// up to 1/8), so a large photo drawn small costs little memory. The device scale is
/// width_px / document width, else height_px / document height, else zoom; all unset: 1 (the
/// document's own size). An infinite zoom means unknown: images decode at full size.
struct OutputHint {
    std::optional<double> width_px;
    std::optional<double> height_px;
    std::optional<double> zoom;
};

/// How a document is read.
struct SvgOptions {
    /// The name used in messages ("FILE:LINE:COL: ..."). Default: "<stdin>".
    std::string filename = "<stdin>";
    /// The fonts <text> is laid out with (matched, shaped and outlined through it; it is not
    /// thread-safe, so one document at a time). Not owned: it must outlive the parse. When
    /// null, text elements are skipped with a diagnostic. Default: nullptr.
    text::FontDatabase* fonts = nullptr;
    /// The document's folder. Relative `image` references resolve against it, and files in it
    /// and below may be read (librsvg's policy; resource_dirs widens it). load_svg() sets it to
    /// the file's folder when empty ("." for a bare file name). Empty means the document has
    /// no folder (stdin, a string given to parse_svg): references then resolve against the
    /// current directory, but only files under resource_dirs are read. Default: "".
    std::string base_dir;
    /// Folders whose trees `image` may read besides base_dir's; the CLI's --resources-dir adds
    /// one each time it is given. Every path is checked after its symlinks and ".." are
    /// resolved (canonical paths), so neither leads out of an allowed tree; a folder that does
    /// not exist allows nothing. Default: none.
    std::vector<std::string> resource_dirs;
    /// Whether `image` may read files at all (relative, absolute or file: references, within
    /// the folders above); data: URIs always load. Only regular files are opened (never a
    /// FIFO or device), and a file's content never appears in a message. The CLI's
    /// --no-external turns it off. Default: true.
    bool allow_external = true;
    /// The output the document will be drawn at, for decoding images at their drawn size.
    /// Default: unset (the document's size).
    OutputHint output;
    /// The most pixels of decoded raster images one document may hold, summed over every image
    /// it decodes (those inside its SVG images included). Each image's size is read from its
    /// header and checked against what is left before any pixel is allocated; a JPEG is
    /// decoded smaller (down to 1/8) to fit, and an image that cannot fit is not rendered, with
    /// a diagnostic. Default: 2^25 (32 Mpx, 128 MiB of RGBA8).
    std::uint64_t max_image_pixels = std::uint64_t{1} << 25;
    /// The most memory parsing may take for the document's tree and scene, estimated from its
    /// text before anything is built (its start tags and attributes, at a fixed cost each); a
    /// document over it is an ErrorCode::kLimit error at the element where the estimate
    /// passes it. 0: no limit. Default: 768 MiB (a flat document of about 330,000 rects).
    double max_parse_bytes = 768.0 * 1024 * 1024;
};

/// A parsed document: the scene and what could not be rendered.
struct SvgDocument {
    Scene scene;
    std::vector<Diagnostic> diagnostics;
};

/// Parses an SVG document. Malformed XML or a malformed root element is an error whose
/// message reads "FILE:LINE:COL: what". Unsupported elements and bad attribute values that
/// SVG says to ignore become diagnostics, and the rest renders.
/// Threads: one call at a time per process (libxml2's external entity loader, which this
/// replaces during the parse, is process-wide); the documents it returns are independent.
Result<SvgDocument> parse_svg(std::string_view text, const SvgOptions& options = {});

/// Reads and parses a file ("-" reads stdin; a FIFO or /dev/stdin may be named too) through
/// the bounded reader (vellum/base/bounded_read.h): past 64 MiB it is an error
/// ("FILE:1:1: document is larger than the 64 MiB limit"), as is a directory or a file that
/// cannot be opened ("FILE: No such file or directory"). Sets options.filename to `path` when
/// it is the default and options.base_dir to the file's folder when empty.
Result<SvgDocument> load_svg(const std::string& path, SvgOptions options = {});

/// Parses a CSS colour as SVG's fill accepts it (keywords, #rgb, #rgba, #rrggbb, #rrggbbaa,
/// rgb()/rgba(), hsl()/hsla()), for the CLI's --background. nullopt when not a colour.
std::optional<Color> parse_svg_color(std::string_view text);

}  // namespace vellum
