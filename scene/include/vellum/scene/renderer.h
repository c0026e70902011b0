#pragma once

#include <cstdint>

#include "vellum/base/result.h"
#include "vellum/fill/color.h"
#include "vellum/image/pixmap.h"
#include "vellum/scene/scene.h"
#include "vellum/vector/flatten.h"

namespace vellum {

/// Antialiasing mode.
enum class Antialias : std::uint8_t {
    kAnalytic,  ///< Exact area coverage (Cairo-grade). Default.
    kMsaa,      ///< Multisampled stencil.
    kNone,      ///< Aliased: a pixel is in when its centre is.
};

/// What to render and how.
struct RenderOptions {
    /// Output size in pixels. Range [1, ∞). Default: 0 (must be set).
    int width_px = 0;
    int height_px = 0;
    /// Maps scene user units to output pixels. Default: identity.
    Transform view;
    /// Painted under the scene. Default: transparent.
    Color background = Color::transparent();
    /// Default: kAnalytic.
    Antialias antialias = Antialias::kAnalytic;
    /// Curve flattening tolerance and friends. Default: 0.1 px.
    ApproximationOptions approximation;
};

/// A backend that turns a Scene into pixels. Implementations: the GL stencil renderer
/// (gl_backend/) and the Cairo reference (cairo_ref/).
class Renderer {
  public:
    virtual ~Renderer() = default;
    /// Renders `scene` into a new premultiplied pixmap of options.width_px × options.height_px.
    virtual Result<Pixmap> render(const Scene& scene, const RenderOptions& options) = 0;
};

}  // namespace vellum
