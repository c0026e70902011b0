#pragma once

// The SVG 2 draft's <hatch> paint server (svgwg.org/svg2-draft/pservers.html, as Inkscape
// writes it) made a fill/paint.h paint. In hatch space each <hatchpath> repeats every `pitch`
// along x; one without `d` (or whose `d` is a straight vertical segment) is the infinite line
// x = offset. Hatch space maps to user space by transform · rotate(rotate) · translate(x, y)
// (Inkscape's order: x, y move the hatch in its own space, then it turns). Straight hatchpaths
// become HatchPaint families; anything else a ScenePattern tile (hatch.cpp says which).
// Private to svg/.

#include <libxml/tree.h>

#include <optional>

#include "href_chain.h"
#include "paint_server.h"

namespace vellum::detail {

/// What a <hatch> makes: its paint (nullopt: nothing), or "paint the url() fallback".
struct HatchBuild {
    std::optional<Paint> paint;
    bool use_fallback = false;
};

/// The paint of the hatch `server`, with what it inherits through its href chain (`chains`,
/// href_chain.h), for an element whose fill-geometry bounding box in user space is `bbox`;
/// units resolved. Attributes: x, y, pitch (default 0: nothing is
/// painted), rotate (degrees, default 0), hatchUnits (default objectBoundingBox: x and pitch
/// are fractions of the box width, y of its height), hatchContentUnits (default
/// userSpaceOnUse; objectBoundingBox scales the hatchpaths by the box size), transform (or
/// Inkscape's hatchTransform). Hatchpath children come from the first hatch in the chain that
/// has any: offset, d, and the stroke, stroke-width and stroke-opacity properties (cascaded,
/// inherited from the hatch's ancestors). objectBoundingBox units on a box without area, or a
/// pitch ≤ 0: the fallback.
HatchBuild build_hatch(PaintServerHost& host, HrefChains& chains, const xmlNode* server,
                       const Rect& bbox);

}  // namespace vellum::detail
