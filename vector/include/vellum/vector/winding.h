#pragma once

#include "vellum/vector/path.h"

namespace vellum {

/// The winding number of `path` around p: the signed count of crossings of a ray from p, with
/// curves evaluated exactly (cubic and quadratic roots, not flattened) and every subpath treated
/// as closed. Points exactly on the boundary may count either way. Sign: a subpath that runs
/// clockwise on screen (y down; PathBuilder::add_rect's direction) winds +1, counter-clockwise
/// -1 (a downward crossing of the ray towards +x counts +1). Double precision throughout.
int winding_number(const Path& path, Point p);

/// True when p is inside `path` under `rule`: path.contains(p, rule), as a free function.
inline bool contains(const Path& path, Point p, FillRule rule) { return path.contains(p, rule); }

}  // namespace vellum
