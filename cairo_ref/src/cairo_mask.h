#pragma once

// Group clips and masks for the Cairo reference (scene.h's Mask): the group's children are
// drawn into a pushed group, each mask's content into a group of its own, and the layer is
// multiplied by each mask's alpha or luminance before it is composited with the opacity.

#include <cairo.h>

#include <functional>

#include "vellum/base/result.h"
#include "vellum/scene/scene.h"

namespace vellum::cairo_detail {

/// Draws a mask's content group (its own transform applied under the current CTM).
using DrawGroupFn = std::function<Status(const Group&)>;

/// Pops the group pushed for `group`'s layer (cairo_push_group before its children) and
/// composites it over the target: layer × clip × mask × opacity, SVG's order. `draw` renders
/// mask contents in the group's coordinates (the current CTM). A clip or mask with null
/// content masks everything out. Returns the first failure of `draw`; the group stack is
/// balanced either way.
Status composite_masked_layer(cairo_t* cr, const Group& group, const DrawGroupFn& draw);

}  // namespace vellum::cairo_detail
