#pragma once

#include "vellum/scene/renderer.h"

namespace vellum {

/// Threads: one thread at a time per renderer; separate renderers render at once.
///
/// The reference renderer: draws a Scene through Cairo's image backend, setting every
/// parameter explicitly each time (line width, miter limit, caps, joins, dash, fill rule,
/// tolerance, antialias) and never relying on Cairo's defaults (docs/architecture.md §4). Strokes
/// use Cairo's own stroker, so comparisons against the GL backend also check Vellum's stroker.
///
/// Degenerate parts drop alone (issue #12): groups by scene/group_transform.h's rule, as GL
/// does; a pattern tile Cairo cannot draw leaves its paint out; and a node after which the
/// Cairo context is in an error state (sticky: nothing more would draw) is left out and the
/// scene drawn again without it, up to 8 such nodes before render fails with Cairo's error.
/// Each is reported through RenderOptions::on_warning with its position.
class CairoRenderer final : public Renderer {
  public:
    Result<Pixmap> render(const Scene& scene, const RenderOptions& options) override;
};

/// The Cairo version this build links, for test failure reports ("1.16.0").
const char* cairo_version_string();

}  // namespace vellum
