#pragma once

// SVG text (issue #5): the inherited font properties, character data with xml:space,
// x/y/dx/dy/rotate lists, text chunks with text-anchor, and the layout that turns them into
// one scene TextRun (placed glyphs plus their outline path) per style run. Private to svg/;
// svg.cpp dispatches <text> here through TextHost, which owns the style cascade and the paint.

#include <libxml/tree.h>

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "style.h"
#include "vellum/scene/scene.h"
#include "vellum/text/font_database.h"
#include "vellum/vector/path.h"

namespace vellum::detail {

/// text-anchor (SVG 2 §11.10.1). Default: kStart.
enum class TextAnchor { kStart, kMiddle, kEnd };

/// The inherited text properties of an element, as specified (lengths unresolved: em and %
/// resolve against the element's own font size at layout).
struct TextStyle {
    /// font-family, in preference order, unquoted. Default: empty (the database's default).
    std::vector<std::string> families;
    /// CSS weight 1..1000. Default: 400.
    int weight = text::kNormalWeight;
    /// Default: kNormal.
    text::FontStyle style = text::FontStyle::kNormal;
    /// letter-spacing; `normal` is 0. Default: 0.
    Length letter_spacing;
    /// word-spacing; `normal` is 0. Default: 0.
    Length word_spacing;
    /// kerning / font-kerning; false for `none` / `0`. Default: true.
    bool kerning = true;
    /// Default: kStart.
    TextAnchor anchor = TextAnchor::kStart;
};

/// True for the properties apply_text_property() handles.
bool is_text_property(std::string_view name);

/// Applies one text declaration (`inherit` included) to `style`. Returns false when the value
/// is invalid (style unchanged), true otherwise; names that are not text properties are ignored.
bool apply_text_property(std::string_view name, std::string_view value, const TextStyle& parent,
                         TextStyle& style);

/// A text style resolved for layout, in px.
struct ResolvedTextStyle {
    text::FontQuery query;                   ///< Families, weight and style.
    float size_px = 16.0f;                   ///< font-size. Default: 16.
    float letter_spacing_px = 0.0f;          ///< Default: 0.
    float word_spacing_px = 0.0f;            ///< Default: 0.
    bool kerning = true;                     ///< Default: true.
    TextAnchor anchor = TextAnchor::kStart;  ///< Default: kStart.
    bool visible = true;  ///< visibility: hidden characters advance but draw nothing.
};

/// Resolves `style` at `font_size` (user units; em and % of letter/word-spacing use it).
ResolvedTextStyle resolve_text_style(const TextStyle& style, double font_size,
                                     const LengthContext& context);

/// What the text layout needs from the SVG builder.
class TextHost {
  public:
    virtual ~TextHost() = default;
    /// Computes the style of `n` (a tspan) from style `parent`, stores it and returns its
    /// index; nullopt when the element is not rendered (display: none, failed conditions).
    virtual std::optional<std::size_t> child_style(const xmlNode* n, std::size_t parent) = 0;
    /// The resolved text style for a stored style index.
    virtual ResolvedTextStyle resolved(std::size_t style) = 0;
    /// The length context for an element of the given style (viewport and font size).
    virtual LengthContext length_context(std::size_t style) = 0;
    /// Adds a diagnostic at `n` (attribute `attr`, or the element when empty).
    virtual void warn(const xmlNode* n, std::string_view attr, std::string message) = 0;
};

/// One laid-out piece of text: the glyphs of a style run, in the text element's user space,
/// to be filled and stroked with style `style`. `run` has fonts, glyphs, size and `outline`
/// (the glyph outlines as the outline mode draws them) set; fill and stroke are the caller's.
struct LaidOutText {
    vellum::TextRun run;
    std::size_t style = 0;
    /// The run's line box: each glyph's advance × (ascent + descent) around its baseline, in
    /// the text element's user space, SVG's text bounding box (for objectBoundingBox).
    Rect box;
};

/// Lays out the <text> element `n` whose own style was stored as `style` (SVG 2 §11): reads
/// its character data and tspans, shapes each style run with `fonts` and returns the runs that
/// have outlines. Characters no font has draw nothing (with a diagnostic).
std::vector<LaidOutText> layout_text_element(const xmlNode* n, std::size_t style, TextHost& host,
                                             text::FontDatabase& fonts);

}  // namespace vellum::detail
