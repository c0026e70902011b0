// Point-in-area tests (contains.h, Path::contains). The stroke test fills the stroker's own
// outline, so a hit test agrees with what the renderers draw from the same outline.

#include "vellum/vector/contains.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "vellum/vector/winding.h"

namespace vellum {

bool Path::contains(Point p, FillRule rule) const {
    return is_inside(winding_number(*this, p), rule);
}

float stroke_reach(const StrokeStyle& style) {
    if (!(style.width > 0.0f) || !std::isfinite(style.width)) return 0.0f;
    float factor = 1.0f;
    if (style.join == LineJoin::kMiter) {
        // A miter longer than the limit becomes a bevel, so the limit bounds every join.
        factor = std::isfinite(style.miter_limit) ? std::max(style.miter_limit, 1.0f) : 4.0f;
    }
    if (style.cap == LineCap::kSquare) factor = std::max(factor, std::numbers::sqrt2_v<float>);
    return 0.5f * style.width * factor;
}

bool stroke_contains(const Path& path, const StrokeStyle& style, Point p, float tolerance) {
    const float reach = stroke_reach(style);
    if (reach == 0.0f || path.empty()) return false;
    // The cheap reject: most points of a hit test are nowhere near most strokes.
    if (!path.control_bounds().outset(reach + std::max(tolerance, 0.0f)).contains(p)) {
        return false;
    }
    const std::optional<Path> outline = stroke_to_path(path, style, tolerance);
    return outline && outline->contains(p, FillRule::kNonZero);
}

}  // namespace vellum
