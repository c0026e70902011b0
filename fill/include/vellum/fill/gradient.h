#pragma once

// The gradient maths both renderers share, and the obviously-correct CPU evaluation the tests
// compare them against (Cairo has no sweep gradient).

#include <optional>
#include <span>
#include <vector>

#include "vellum/fill/paint.h"

namespace vellum {

/// SVG's stop rules (SVG 1.1 §13.2.4): each offset clamped to [0, 1] (NaN → 0), then raised to
/// the largest offset before it, so offsets never decrease; colours clamped to [0, 1]. Order
/// and equal offsets (hard transitions) are kept.
std::vector<ColorStop> normalize_stops(std::span<const ColorStop> stops);

/// Applies the spread rule to a ramp parameter: repeat and reflect map it onto [0, 1]; pad
/// keeps it, and so does an infinite t under any rule (it runs towards one end, so it pads),
/// for sample_ramp to pad: clamping here would give t < 0 the last of several stops at
/// offset 0 instead of the first. NaN stays NaN.
float apply_spread(float t, Spread spread);

/// The premultiplied colour of normalised `stops` at t, interpolated between the neighbouring
/// stops as `interpolation` says (kStraight: straight RGBA, premultiplied after). t before the
/// first stop's offset (t < 0 included) gives the first stop, even when several share that
/// offset; t past the last offset the last stop; t at an offset several stops share, the last
/// of them (the right side of the hard transition), so t = 0 exactly takes the last of the
/// stops at offset 0. NaN: the first stop. Empty stops: transparent. The GL shader and Cairo
/// (pixman) follow the same rules.
PremulColor sample_ramp(std::span<const ColorStop> stops, float t,
                        ColorInterpolation interpolation);

/// The ramp parameter at `p`, given in the gradient's own space (user space mapped through the
/// inverse of GradientCommon::transform, units already resolved), before spread. nullopt where
/// the gradient is undefined (a radial gradient's cone misses the point, or a focal point on
/// the end circle leaves the half-plane behind it): nothing is drawn there. The degenerate
/// shapes SVG paints with the last stop (start == end, radius 0, end angle ≤ start angle) give
/// t = 1; resolve_paint_units() (scene/) turns them into a SolidPaint for every spread.
std::optional<float> gradient_t(const LinearGradient& g, Point p);
std::optional<float> gradient_t(const RadialGradient& g, Point p);
std::optional<float> gradient_t(const SweepGradient& g, Point p);

/// The ordered-dither offset for a gradient's colour channels at device pixel (x, y), added
/// before 8-bit quantisation so smooth ramps show no bands (RenderOptions::dither_gradients):
/// the 4 × 4 Bayer matrix, (b + 0.5) / 16 − 0.5 for its entry b, over 255, so values lie in
/// (−0.5, 0.5) / 255 and average zero over each 4 × 4 block. Any integers (negative wrap).
float ramp_dither(int x, int y);

}  // namespace vellum
