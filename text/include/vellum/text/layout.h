#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <string_view>
#include <vector>

#include "vellum/text/font_database.h"
#include "vellum/text/shape.h"
#include "vellum/vector/point.h"
#include "vellum/vector/rect.h"

namespace vellum::text {

/// Horizontal alignment of each line. Default: kStart.
enum class TextAlign : std::uint8_t {
    kStart,   ///< Left edge at the box's left (x = 0).
    kCenter,  ///< Centred in the box.
    kEnd,     ///< Right edge at the box's right.
};

/// How to lay out.
struct LayoutOptions {
    /// Lines break at the last opportunity that fits this width, px. Infinity = no wrapping
    /// (then the "box" is the point x = 0, so kCenter centres each line on x = 0 and kEnd ends
    /// it there, as SVG's text-anchor). A word wider than the width gets a line of its own and
    /// overflows. Default: infinity.
    float max_width_px = std::numeric_limits<float>::infinity();
    /// Default: kStart.
    TextAlign align = TextAlign::kStart;
    /// Distance between baselines, px; <= 0 means the first font's line height at the size.
    /// Default: 0.
    float line_height_px = 0.0f;
};

/// A glyph at its final position.
struct PositionedGlyph {
    std::uint32_t glyph_id = 0;  ///< Glyph index in TextLayout::fonts[font]. Default: 0.
    std::uint16_t font = 0;      ///< Index into TextLayout::fonts. Default: 0.
    std::uint32_t cluster = 0;   ///< UTF-8 byte offset of its cluster in the text. Default: 0.
    Point position;              ///< The glyph origin (on the baseline), px, y down.
};

/// One laid-out line.
struct LayoutLine {
    std::uint32_t byte_begin = 0;  ///< First byte of the line's text.
    std::uint32_t byte_end = 0;    ///< One past its last byte (trailing spaces and the break
                                   ///< included).
    std::size_t first_glyph = 0;   ///< Its glyphs are glyphs[first_glyph, +glyph_count).
    std::size_t glyph_count = 0;
    float x_px = 0.0f;           ///< Where the line starts after alignment.
    float width_px = 0.0f;       ///< Advance width, trailing spaces excluded.
    float baseline_y_px = 0.0f;  ///< The first line's baseline is at y = 0.
};

/// Text broken into lines and aligned: every glyph with its position.
struct TextLayout {
    std::vector<PositionedGlyph> glyphs;
    std::vector<LayoutLine> lines;
    std::vector<FontPtr> fonts;
    float size_px = 0.0f;
    float line_height_px = 0.0f;

    /// The union of the lines' boxes (ascent to descent, x_px to x_px + width), px.
    Rect bounds;
};

/// Line break opportunities of `utf8` (UAX #14, lite): the byte offsets where a new line may
/// begin — after a run of spaces/tabs, after a hyphen-minus or U+2010 between letters, around
/// CJK ideographs and kana — and mandatory breaks after "\n", "\r\n", U+2028, U+2029.
struct BreakOpportunity {
    std::uint32_t byte_offset = 0;  ///< The next line starts here.
    bool mandatory = false;         ///< A hard line break.
};
std::vector<BreakOpportunity> find_line_breaks(std::string_view utf8);

/// Shapes and lays out `utf8`: greedy line breaking at find_line_breaks() opportunities,
/// then alignment. The text is shaped once; glyphs keep the shaping of the whole paragraph
/// (a ligature or kerning pair across a break stays intact, as in most browsers for spaces).
TextLayout layout_text(std::span<const FontPtr> chain, FontDatabase* database,
                       std::string_view utf8, const ShapeOptions& shape_options = {},
                       const LayoutOptions& options = {});

/// Convenience: layout_text(database.fallback_chain(query), &database, ...).
TextLayout layout_text(FontDatabase& database, const FontQuery& query, std::string_view utf8,
                       const ShapeOptions& shape_options = {}, const LayoutOptions& options = {});

}  // namespace vellum::text
