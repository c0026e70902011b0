#pragma once

// Atlas text for the GL backend (issue #5, docs/architecture.md §3 "Text"): glyphs rasterised once
// into an A8 text::GlyphAtlas page (unhinted, 4 subpixel x bins, keyed by face, glyph and device
// size), the page's dirty rectangle uploaded into one R8 texture before the batch that first
// reads it, and one pixel-aligned quad per glyph (Mode::kGlyph) sampling it × the fill colour.
// What the atlas cannot draw — rotated glyphs, skewed or non-uniform transforms, gradient
// paints, sizes past the threshold in kAuto, glyphs larger than a page — goes through the
// outline pipeline instead. Rasters are binned in x only; the fraction of y is applied by the
// shader as a linear blend of two rows, which is exact for horizontal edges (a pixel's area
// coverage moves linearly with the edge) and close for slanted ones. No GL calls here: the planner
// (gl_plan.cpp) and the renderer (gl_renderer.cpp) hook in.

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "vellum/scene/renderer.h"
#include "vellum/scene/scene.h"
#include "vellum/text/glyph_atlas.h"
#include "vellum/vector/transform.h"

namespace vellum::gl {

/// kAuto draws text from the atlas up to this device em size, px; larger text goes through
/// outlines: past it a glyph's raster costs more texels than its outline costs edges, and
/// the y blend (below) softens edges more than an outline would. Cairo's own glyph cache works the
/// same way for small text only.
inline constexpr float kAtlasTextMaxSizePx = 32.0f;

/// The glyph atlas page side, px (one R8 page: 1 MiB). Default for PlanConfig.
inline constexpr int kGlyphPageSize = 1024;

/// How a TextRun under the device transform `xf` draws from the atlas: the uniform device
/// scale (the em size in device px is size_px × scale). nullopt: draw it as outlines — when
/// `mode` is kOutline, the run has no solid fill, a glyph is rotated, `xf` is not a uniform
/// positive scale plus translation, or (kAuto) the device size exceeds kAtlasTextMaxSizePx.
std::optional<double> atlas_text_scale(const TextRun& run, const Transform& xf, TextMode mode);

/// One pixel-aligned glyph quad: device pixel (x, y) of [x0, x1) × [y0, y1) reads the glyph
/// texture at t = (x + atlas_dx, y + atlas_dy) and shows (1 − frac_y)·T(t) + frac_y·T(t − (0, 1)):
/// the raster moved down by frac_y of a pixel. The quad has one row more than the raster for
/// that; the atlas's transparent padding makes the reads past the raster zero.
struct GlyphQuad {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    int atlas_dx = 0, atlas_dy = 0;
    /// In [0, 1). Default: 0.
    float frac_y = 0.0f;
};

/// A rectangle of the glyph page to write into the texture: `pixels` holds width × height
/// bytes, rows top-down, copied when the upload was taken (the page may be cleared later).
struct GlyphUpload {
    int x = 0, y = 0, width = 0, height = 0;
    std::vector<std::uint8_t> pixels;
};

/// The planner's glyph atlas: one page (GlyphAtlasOptions::max_pages = 1), so "atlas full" is
/// always kFull: the caller flushes what it planned (taking the pending upload first), the
/// page is cleared and the glyph inserted again. Kept in the Plan between frames, as the
/// texture it mirrors is kept by the renderer. Not thread-safe.
class GlyphCache {
  public:
    /// A cache with one page_size × page_size page (>= 16).
    explicit GlyphCache(int page_size = kGlyphPageSize);

    /// What place() did.
    enum class Placed : std::uint8_t {
        kQuad,     ///< `out` holds the glyph's quad.
        kEmpty,    ///< Nothing to draw (a space, an empty raster).
        kOutline,  ///< The atlas cannot hold it (too large, bitmap-only): draw its outline.
    };
    /// The quad of glyph `glyph_id` of `font` at device em size `size_px` with its origin at
    /// device point `origin` (x to the nearest quarter px, y exact through frac_y). When the page
    /// is full, calls `flush()` (which must plan everything so far, see take_upload()), clears
    /// the page and retries once.
    Placed place(const text::Font& font, std::uint32_t glyph_id, float size_px, Point origin,
                 const std::function<void()>& flush, GlyphQuad& out);

    /// The page's dirty rectangle as an upload, marked clean; nullopt when nothing changed.
    std::optional<GlyphUpload> take_upload();

    /// The page size, px.
    int page_width() const { return page_size_; }
    int page_height() const { return page_size_; }
    /// Times the page was cleared because it was full (for tests).
    int clears() const { return clears_; }
    /// The page's pixels, for CPU compositing of quads (valid until the next place()).
    const text::AtlasPage& page() const { return atlas_.page(0); }

  private:
    int page_size_;
    text::GlyphAtlas atlas_;
    int clears_ = 0;
};

}  // namespace vellum::gl
