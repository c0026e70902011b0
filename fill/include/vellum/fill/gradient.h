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

/// Maps a ramp parameter onto [0, 1] by the spread rule. NaN stays NaN.
float apply_spread(float t, Spread spread);

/// The premultiplied colour of normalised `stops` at t in [0, 1] (t outside is clamped):
/// interpolated between the premultiplied neighbours; before the first stop its colour, after
/// the last the last; at an offset several stops share, the last of them from the right side.
/// Empty stops: transparent.
PremulColor sample_ramp(std::span<const ColorStop> stops, float t);

/// The ramp parameter at `p`, given in the gradient's own space (user space mapped through the
/// inverse of GradientCommon::transform, units already resolved), before spread. nullopt where
/// the gradient is undefined (a radial gradient's cone misses the point): nothing is drawn
/// there.
std::optional<float> gradient_t(const LinearGradient& g, Point p);
std::optional<float> gradient_t(const RadialGradient& g, Point p);
std::optional<float> gradient_t(const SweepGradient& g, Point p);

}  // namespace vellum
