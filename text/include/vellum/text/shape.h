#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "vellum/text/font.h"
#include "vellum/text/font_database.h"
#include "vellum/vector/point.h"

namespace vellum::text {

/// An OpenType feature setting, e.g. {"smcp", 1} or {"liga", 0}. Applies to the whole text.
struct FontFeature {
    /// Four ASCII characters; shorter tags are padded with spaces (OpenType). Default: "".
    std::string tag;
    /// 0 disables, 1 enables, >1 picks an alternate. Default: 1.
    std::uint32_t value = 1;
};

/// Text direction. Default: kAuto (from the script of each run, via HarfBuzz).
enum class TextDirection : std::uint8_t { kAuto, kLeftToRight, kRightToLeft };

/// How to shape.
struct ShapeOptions {
    /// The em size in px; must be > 0 (non-positive or non-finite sizes shape to an empty run).
    /// Default: 16.
    float size_px = 16.0f;
    /// Kerning (GPOS `kern` and the legacy `kern` table), as the "kern" feature. Default: true.
    bool kerning = true;
    /// Standard and contextual ligatures ("liga", "clig"). They are also turned off while
    /// letter_spacing_px is not 0, as CSS Text 3 §8.2 recommends. Default: true.
    bool ligatures = true;
    /// More features, applied after kerning/ligatures, so they can override them.
    /// Default: none.
    std::vector<FontFeature> features;
    /// Added after each character (cluster), in px; may be negative. Default: 0.
    float letter_spacing_px = 0.0f;
    /// Added after each word separator (U+0020, U+00A0, U+1361, U+10100, U+10101, U+1039F,
    /// U+1091F; CSS Text 3 §8.1), in px; may be negative. Default: 0.
    float word_spacing_px = 0.0f;
    /// Default: kAuto.
    TextDirection direction = TextDirection::kAuto;
    /// BCP 47 language tag for language-specific forms; empty = HarfBuzz's default. Default: "".
    std::string language;
};

/// One shaped glyph. Positions are in px, y down, relative to the pen position: the glyph's
/// origin is at pen + offset, then the pen moves by advance.
struct ShapedGlyph {
    std::uint32_t glyph_id = 0;  ///< Glyph index in fonts[font]. 0 is .notdef. Default: 0.
    /// UTF-8 byte offset in the shaped text of the first character of this glyph's cluster.
    /// Glyphs of one cluster share it (a ligature, a base with its marks). Default: 0.
    std::uint32_t cluster = 0;
    std::uint16_t font = 0;  ///< Index into GlyphRun::fonts (after fallback). Default: 0.
    Point advance;           ///< Pen advance, px (y is 0 for horizontal text).
    Point offset;            ///< Offset of the glyph origin from the pen, px, y down.
};

/// The result of shaping: glyphs in visual order (left to right on screen; an RTL run's glyphs
/// are reversed by HarfBuzz) with their fonts. Runs of different script or direction are
/// placed one after another in logical order: there is no bidi (UAX #9) reordering yet.
///
/// For renderers: glyph i is drawn from fonts[glyphs[i].font] at size_px with its origin at
/// positions(origin)[i] — for Cairo a cairo_glyph_t {glyph_id, x, y} with a font face made from
/// Font::native_ft_face(); for the GL backend an atlas quad at
/// GlyphAtlas::subpixel_position(x) (see AtlasGlyph).
struct GlyphRun {
    /// The glyphs, in visual order.
    std::vector<ShapedGlyph> glyphs;
    /// The distinct fonts used, indexed by ShapedGlyph::font; fonts[0] is the first font of the
    /// chain (it holds .notdef for characters no font has).
    std::vector<FontPtr> fonts;
    /// The size the run was shaped at, px. Default: 0 (empty run).
    float size_px = 0.0f;

    /// The sum of all advances, px.
    Point total_advance() const;
    /// The pen position of every glyph (origin + offsets included) for a run starting at
    /// `origin`: where glyph i's origin goes. Size == glyphs.size().
    std::vector<Point> positions(Point origin = {}) const;
};

/// Shapes `utf8` with one font (no fallback: missing characters become glyph 0). Malformed
/// UTF-8 shapes as U+FFFD (one per maximal ill-formed subsequence, Unicode §3.9). Text is
/// itemised into runs of one script; each run is shaped with HarfBuzz. An empty text or a null
/// font gives an empty run.
GlyphRun shape(const FontPtr& font, std::string_view utf8, const ShapeOptions& options = {});

/// Shapes with per-character fallback: each character gets the first font in `chain` that has
/// it; characters none has go to the database's last resort (when `database` is not null), else
/// to chain[0]'s .notdef. Combining marks and joiners stay with their base's font when it has
/// them. Empty chain → empty run.
GlyphRun shape(std::span<const FontPtr> chain, FontDatabase* database, std::string_view utf8,
               const ShapeOptions& options = {});

/// Convenience: shape(database.fallback_chain(query), &database, utf8, options).
GlyphRun shape(FontDatabase& database, const FontQuery& query, std::string_view utf8,
               const ShapeOptions& options = {});

}  // namespace vellum::text
