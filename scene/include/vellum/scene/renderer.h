#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "vellum/base/result.h"
#include "vellum/fill/color.h"
#include "vellum/image/halftone.h"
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

/// How TextRun nodes are drawn (issue #5, the CLI's --text-mode).
enum class TextMode : std::uint8_t {
    /// GL: atlas glyph quads for unrotated, solid-filled text under a scale-and-translate
    /// transform up to a device size threshold (gl_text.h), outlines otherwise. Cairo: glyph
    /// outlines (cairo_glyph_path). Default.
    kAuto,
    /// Glyph outlines filled and stroked like any path (Cairo: cairo_glyph_path).
    kOutline,
    /// GL: atlas glyph quads for every unrotated solid fill the atlas can hold, whatever the
    /// size. Cairo: cairo_show_glyphs for unrotated fills. Strokes and what the atlas cannot
    /// draw (rotation, skew, gradients) still go through outlines.
    kAtlas,
};

/// RenderOptions::max_work's default, in work units (scene/work_budget.h, ~0.3–1 µs each).
/// Measured (tests/scene/work_budget_test.cpp): the costliest legitimate scenes found need
/// 17× less (perf/gen_scenes.py's strokes2k at 8192 px, 1.2e6; at its own 1024 px 3.4e5; the
/// resvg corpus at most 2e4), the hostile fixtures/fuzz/work-*.svg 13–22× more.
inline constexpr double kDefaultMaxWork = 2e7;

/// A part of the scene a renderer left out because it cannot draw it, while the rest renders
/// (issue #12): a group whose transform to the output is unusable (scene/group_transform.h), a
/// paint the backend cannot make (a pattern tile Cairo's pixman cannot sample), a sub-layer
/// the backend refused. Both renderers drop the same groups for the same reasons.
struct RenderWarning {
    /// The dropped node's Node::source, or its nearest enclosing node's where its own is
    /// unknown; 0:0 when no enclosing node has one (scenes built through the API).
    SourcePos source;
    /// What was left out and why, without the position ("group left out: its transform to
    /// the output has determinant 1e+310, past what a double inverts").
    std::string message;
};

/// Receives each RenderWarning during render(), on the calling thread (GL as it plans, Cairo
/// once its last pass is drawn: it may draw the scene again without a node, see
/// cairo_renderer.h).
using RenderWarningFn = std::function<void(const RenderWarning&)>;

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
    /// How text is drawn. Default: kAuto.
    TextMode text_mode = TextMode::kAuto;
    /// Ordered (4 × 4 Bayer) dithering of gradient colours, ±0.5/255, before 8-bit
    /// quantisation, so smooth ramps show no bands (issue #4). GL only: Cairo cannot dither and
    /// ignores it. Comparison tests turn it off. Default: true.
    bool dither_gradients = true;
    /// The document-wide work budget in work units (scene/work_budget.h: about one flattened
    /// segment each; dashes, glyphs and layer, tile and image pixels weighted by their cost).
    /// Both renderers estimate the scene's cost first (a cheap walk that flattens nothing)
    /// and return an ErrorCode::kLimit error past it, so `use` cannot multiply the per-element
    /// caps into minutes of work. 0, negative or NaN: no limit. Default: kDefaultMaxWork.
    double max_work = kDefaultMaxWork;
    /// A clustered-dot halftone screen applied to the finished frame, as a print preview
    /// (image/halftone.h). Each renderer's output is byte for byte apply_halftone of its own
    /// unscreened frame: GL as a GPU pass, Cairo on the CPU; bands and tiles screen in absolute
    /// device pixels. An invalid one makes render fail with kInvalid. Default: off.
    Halftone halftone;
    /// Called for each part of the scene left out (RenderWarning); the render still succeeds.
    /// A node may be reported more than once (GL renders pattern tiles and output tiles
    /// separately), so a caller printing them removes repeats. Default: empty (discarded).
    RenderWarningFn on_warning;
    /// Called as a long render advances, with the fraction done in [0, 1]: never decreasing,
    /// and 1 last when the render succeeds. GlRenderer::render_to_png reports after each tile
    /// it encodes; whole-frame renders (Renderer::render) do not call it. Called on the
    /// rendering thread; it must be cheap (the CLI's progress bar). Default: empty (none).
    std::function<void(double fraction)> progress;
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
