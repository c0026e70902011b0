#pragma once

// Value parsers for SVG attributes and CSS declarations: colours, lengths, transform lists,
// `style` declarations, number lists. Private to svg/; tests reach them through svg_internal.

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "vellum/fill/color.h"
#include "vellum/vector/transform.h"

namespace vellum::detail {

/// The text without leading and trailing XML white space.
std::string_view trim(std::string_view s);

/// A CSS colour: keywords (case-insensitive, the 147 SVG names and "transparent"), #rgb,
/// #rgba, #rrggbb, #rrggbbaa, rgb()/rgba() with numbers or percentages (clamped), hsl()/hsla().
/// nullopt when the text is not a colour. "currentColor" is not handled here.
std::optional<Color> parse_color(std::string_view text);

/// Length units (CSS Values 3 and SVG 2).
enum class LengthUnit {
    kNone,  ///< A bare number: user units.
    kPx,
    kPt,
    kPc,
    kMm,
    kCm,
    kIn,
    kQ,  ///< Quarter-millimetres.
    kEm,
    kEx,
    kPercent,
    kVw,
    kVh,
    kVmin,
    kVmax,
};

/// A length as written: a number and a unit.
struct Length {
    double value = 0.0;
    LengthUnit unit = LengthUnit::kNone;
};

/// Parses a whole attribute value as one length ("10", "2.5mm", "50%"); surrounding white
/// space is allowed. nullopt for anything else (including non-finite numbers).
std::optional<Length> parse_length(std::string_view text);

/// Which viewport dimension a percentage refers to (SVG 2 §8.9).
enum class LengthAxis {
    kX,      ///< Of the viewport width.
    kY,      ///< Of the viewport height.
    kOther,  ///< Of the normalised diagonal, sqrt((w² + h²) / 2).
};

/// What a length resolves against.
struct LengthContext {
    /// The nearest viewport's size in user units. Default: 100 × 100.
    double viewport_width = 100.0;
    double viewport_height = 100.0;
    /// The font size in user units, for em and ex (ex = em / 2, as resvg). Default: 16.
    double font_size = 16.0;
};

/// The length in user units.
double resolve_length(const Length& length, LengthAxis axis, const LengthContext& context);

/// Parses a transform list (SVG 1.1 §7.6: matrix, translate, scale, rotate with an optional
/// centre, skewX, skewY; separated by white space and/or commas). The empty list is the
/// identity. nullopt when the list is malformed anywhere.
std::optional<Transform> parse_transform(std::string_view text);

/// Parses a list of numbers separated by comma-wsp, stopping at the first error. Returns the
/// numbers read and whether the whole text was consumed.
std::pair<std::vector<double>, bool> parse_number_list(std::string_view text);

/// One `name: value` declaration of a `style` attribute.
struct Declaration {
    std::string name;   ///< Lower-cased property name.
    std::string value;  ///< Trimmed value, without "!important".
    bool important = false;
};

/// Parses a CSS declaration list ("fill: red; stroke:blue !important"), skipping comments
/// and malformed declarations.
std::vector<Declaration> parse_declarations(std::string_view text);

}  // namespace vellum::detail
