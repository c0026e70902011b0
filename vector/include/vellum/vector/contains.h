#pragma once

// Point-in-area tests for hit testing: a path's stroke area, and how far a stroke reaches from
// its path. The fill area test is Path::contains (path.h).

#include "vellum/vector/path.h"
#include "vellum/vector/stroke.h"

namespace vellum {

/// The farthest any point of the stroke of a path with `style` lies from the path's points
/// (control points included), user units: half the width, times the miter limit for miter
/// joins and √2 for square caps (a cap's corner). A bound for culling, not a tight one. 0 for
/// a width that strokes nothing.
float stroke_reach(const StrokeStyle& style);

/// True when p lies in the area `style` strokes along `path` (dashes, caps and joins
/// included), as stroke_to_path() outlines it: curves are flattened within `tolerance` user
/// units, so points nearer the outline than that may count either way. A point farther from
/// every control point's box than stroke_reach() is rejected without stroking. A width that
/// strokes nothing contains no point. Default tolerance: 0.1 (the renderers' 0.1 px at scale 1).
bool stroke_contains(const Path& path, const StrokeStyle& style, Point p, float tolerance = 0.1f);

}  // namespace vellum
