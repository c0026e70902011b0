#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "vellum/vector/path.h"

namespace vellum {

/// How two stroked segments meet.
enum class LineJoin : std::uint8_t {
    kMiter,  ///< Extend the outer edges to their intersection, bevel past the miter limit.
    kRound,  ///< A circular arc about the join point.
    kBevel,  ///< A straight line between the outer corners.
};

/// How an open subpath's ends are drawn.
enum class LineCap : std::uint8_t {
    kButt,    ///< Flat, at the end point; zero-length subpaths draw nothing.
    kRound,   ///< A half disc; zero-length subpaths draw a disc.
    kSquare,  ///< A half square; zero-length subpaths draw a square aligned to the path.
};

/// How a path is stroked, in user units.
struct StrokeStyle {
    /// Line width. Range [0, ∞); zero strokes nothing. Default: 1.
    float width = 1.0f;
    /// Default: kMiter (SVG's).
    LineJoin join = LineJoin::kMiter;
    /// Default: kButt.
    LineCap cap = LineCap::kButt;
    /// The largest miter length / width ratio before a miter join becomes a bevel. Range
    /// [1, ∞). Default: 4 (SVG's; Cairo's default is 10).
    float miter_limit = 4.0f;
    /// Dash lengths, alternating on and off; empty means solid. An odd count repeats to even
    /// length; negative values or an all-zero sum mean solid (SVG). Default: empty.
    std::vector<float> dashes;
    /// Distance into the dash pattern at which the path starts; may be negative or beyond
    /// the period. Default: 0.
    float dash_offset = 0.0f;

    friend bool operator==(const StrokeStyle&, const StrokeStyle&) = default;
};

/// Turns a stroke into a fill path, to be filled with FillRule::kNonZero. Curves are flattened
/// with `tolerance` (user units: the device tolerance divided by the transform's scale).
/// The dash pattern in `style` is applied first. Returns nullopt when nothing would be drawn
/// (zero width, empty path, butt caps on zero-length subpaths only).
///
/// Each subpath becomes one outline (open: one closed contour — right offset forward, end cap,
/// left offset back, start cap; closed: an outer and an inner loop), so that on smooth paths the
/// winding is exactly 1 inside and the analytic coverage mask never counts a boundary pixel
/// twice. Joins put the style's join on the outer side and route the inner side through the
/// join point (the pivot) where the offsets would fold back (tight curves, cusps, sharp inner
/// corners); those strips wind twice, which the nonzero rule absorbs.
std::optional<Path> stroke_to_path(const Path& path, const StrokeStyle& style, float tolerance);

}  // namespace vellum
