// Atlas text (gl_text.h). The glyph atlas idea follows NanoVG's fontstash (a packed A8
// texture with "atlas full" as an expected event, only dirty rows uploaded); ideas only.
#include "gl_text.h"

#include <algorithm>
#include <cmath>
#include <variant>

namespace vellum::gl {

std::optional<double> atlas_text_scale(const TextRun& run, const Transform& xf, TextMode mode) {
    if (mode == TextMode::kOutline) return std::nullopt;
    // A quad samples the fill colour only: gradients and patterns go through the path pipeline.
    if (!run.fill || !std::holds_alternative<SolidPaint>(run.fill->paint)) return std::nullopt;
    if (run.has_rotation() || !xf.is_scale_translate()) return std::nullopt;
    // Rasters are upright and unmirrored: one positive scale on both axes (a 1e-6 relative
    // slack absorbs the rounding of composed transforms, far below a 1/64 px size step).
    const double sx = xf.a(), sy = xf.d();
    if (!(sx > 0.0) || !(sy > 0.0) || std::fabs(sx - sy) > 1e-6 * sx) return std::nullopt;
    const double device_size = static_cast<double>(run.size_px) * sx;
    if (!(device_size > 0.0) || !std::isfinite(device_size)) return std::nullopt;
    if (mode == TextMode::kAuto && device_size > static_cast<double>(kAtlasTextMaxSizePx)) {
        return std::nullopt;
    }
    return sx;
}

GlyphCache::GlyphCache(int page_size)
    : page_size_(std::max(page_size, 16)),
      atlas_(text::GlyphAtlasOptions{page_size_, page_size_, 1}) {}

GlyphCache::Placed GlyphCache::place(const text::Font& font, std::uint32_t glyph_id, float size_px,
                                     Point origin, const std::function<void()>& flush,
                                     GlyphQuad& out) {
    const text::SubpixelPosition sub = text::GlyphAtlas::subpixel_position(origin.x);
    text::AtlasResult r = atlas_.insert(font, glyph_id, size_px, sub.bin);
    if (r.status == text::AtlasStatus::kFull || r.status == text::AtlasStatus::kNewPage) {
        // kNewPage cannot happen with one page; treated as full all the same. What was planned
        // reads the page as it is now: flush takes the upload and ends the segment first.
        if (flush) flush();
        atlas_.clear();
        ++clears_;
        r = atlas_.insert(font, glyph_id, size_px, sub.bin);
    }
    switch (r.status) {
        case text::AtlasStatus::kCached:
        case text::AtlasStatus::kInserted:
            break;
        case text::AtlasStatus::kNoGlyph:
            return Placed::kEmpty;
        case text::AtlasStatus::kTooLarge:
        case text::AtlasStatus::kFull:
        case text::AtlasStatus::kNewPage:
            return Placed::kOutline;
    }
    const text::AtlasGlyph& g = *r.glyph;
    if (g.rect.is_empty()) return Placed::kEmpty;
    // The raster's top-left sits at (floor_x + bearing_x, pen_y + bearing_y) with the pen on
    // a whole pixel row; the rest of y is frac_y, blended in the shader (gl_text.h).
    const double fy = std::floor(static_cast<double>(origin.y));
    const auto pen_y = static_cast<int>(fy);
    out.frac_y = static_cast<float>(static_cast<double>(origin.y) - fy);
    out.x0 = sub.x_px + g.bearing_x;
    out.y0 = pen_y + g.bearing_y;
    out.x1 = out.x0 + g.rect.width;
    out.y1 = out.y0 + g.rect.height + (out.frac_y > 0.0f ? 1 : 0);
    out.atlas_dx = g.rect.x - out.x0;
    out.atlas_dy = g.rect.y - out.y0;
    return Placed::kQuad;
}

std::optional<GlyphUpload> GlyphCache::take_upload() {
    const text::AtlasPage& page = atlas_.page(0);
    const text::PixelRect d = page.dirty;
    if (d.is_empty()) return std::nullopt;
    GlyphUpload up;
    up.x = d.x;
    up.y = d.y;
    up.width = d.width;
    up.height = d.height;
    up.pixels.resize(static_cast<std::size_t>(d.width) * static_cast<std::size_t>(d.height));
    for (int row = 0; row < d.height; ++row) {
        const std::uint8_t* src =
            page.pixels.data() +
            static_cast<std::size_t>(d.y + row) * static_cast<std::size_t>(page.width) +
            static_cast<std::size_t>(d.x);
        std::copy(src, src + d.width,
                  up.pixels.begin() + static_cast<std::ptrdiff_t>(row) * d.width);
    }
    atlas_.clear_dirty(0);
    return up;
}

}  // namespace vellum::gl
