#pragma once

// Private link between the dasher and the stroker: a zero-length dash has no direction of its
// own once it is a "M p L p" subpath, yet SVG 2 and Cairo orient its square cap along the path
// where the dash lies. The dasher records that direction per output subpath here.

#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "vellum/vector/path.h"

namespace vellum::stroke_detail {

/// "No direction": the subpath is not a zero-length dash, or its direction is unknown.
inline constexpr Point kNoDirection{std::numeric_limits<float>::quiet_NaN(),
                                    std::numeric_limits<float>::quiet_NaN()};

/// dash_path(), also filling `directions` (when not null; cleared first) with one entry per
/// output subpath, in order: the unit direction of the path at a zero-length dash, or
/// kNoDirection. Left empty when the path comes back undashed (a solid pattern).
std::optional<Path> dash_path_with_directions(const Path& path, std::span<const float> dashes,
                                              float offset, float tolerance,
                                              std::vector<Point>* directions);

}  // namespace vellum::stroke_detail
