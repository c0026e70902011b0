// Glyph outlines: FreeType outlines in font units (FT_LOAD_NO_SCALE, so no hinting and no
// 26.6 rounding), scaled to px in float and flipped to y down.

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H

#include <cmath>

#include "font_impl.h"
#include "vellum/text/outline.h"
#include "vellum/vector/path_builder.h"

namespace vellum::text {
namespace {

struct DecomposeState {
    PathBuilder builder;
    float scale = 1.0f;
    bool open = false;

    Point map(const FT_Vector* v) const {
        return {static_cast<float>(v->x) * scale, -static_cast<float>(v->y) * scale};
    }
};

DecomposeState& state(void* user) { return *static_cast<DecomposeState*>(user); }

int move_to(const FT_Vector* to, void* user) {
    DecomposeState& s = state(user);
    // FreeType does not report contour ends; each new contour closes the previous one.
    if (s.open) s.builder.close();
    s.builder.move_to(s.map(to));
    s.open = true;
    return 0;
}
int line_to(const FT_Vector* to, void* user) {
    state(user).builder.line_to(state(user).map(to));
    return 0;
}
// TrueType "conic" segments are quadratic Béziers (FreeType has already split runs of off-curve
// points at their implied on-curve midpoints).
int conic_to(const FT_Vector* control, const FT_Vector* to, void* user) {
    DecomposeState& s = state(user);
    s.builder.quad_to(s.map(control), s.map(to));
    return 0;
}
int cubic_to(const FT_Vector* c1, const FT_Vector* c2, const FT_Vector* to, void* user) {
    DecomposeState& s = state(user);
    s.builder.cubic_to(s.map(c1), s.map(c2), s.map(to));
    return 0;
}

}  // namespace

std::optional<Path> glyph_outline(const Font& font, std::uint32_t glyph_id, float size_px) {
    if (!(size_px > 0.0f) || !std::isfinite(size_px)) return std::nullopt;
    if (glyph_id >= static_cast<std::uint32_t>(font.glyph_count())) return std::nullopt;
    const auto lock = font.lock_native_face();
    FT_Face face = font.impl().face.get();
    if (FT_Load_Glyph(face, glyph_id, FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP) !=
            0 ||
        face->glyph->format != FT_GLYPH_FORMAT_OUTLINE) {
        return std::nullopt;
    }
    DecomposeState s;
    s.scale = size_px / static_cast<float>(font.units_per_em());
    FT_Outline_Funcs funcs{};
    funcs.move_to = move_to;
    funcs.line_to = line_to;
    funcs.conic_to = conic_to;
    funcs.cubic_to = cubic_to;
    funcs.shift = 0;
    funcs.delta = 0;
    if (FT_Outline_Decompose(&face->glyph->outline, &funcs, &s) != 0) return std::nullopt;
    if (s.open) s.builder.close();
    return s.builder.finish();
}

std::optional<Path> run_outline(const GlyphRun& run, Point origin) {
    const std::vector<Point> positions = run.positions(origin);
    PathBuilder builder;
    bool any = false;
    for (std::size_t i = 0; i < run.glyphs.size(); ++i) {
        const ShapedGlyph& g = run.glyphs[i];
        if (g.font >= run.fonts.size() || !run.fonts[g.font]) continue;
        auto outline = glyph_outline(*run.fonts[g.font], g.glyph_id, run.size_px);
        if (!outline) continue;
        const Point at = positions[i];
        // Replay the glyph's verbs translated; every glyph contour is closed, so each
        // starts with its own move.
        std::size_t pi = 0;
        const auto pts = outline->points();
        for (Verb v : outline->verbs()) {
            switch (v) {
                case Verb::kMove:
                    builder.move_to(pts[pi] + at);
                    break;
                case Verb::kLine:
                    builder.line_to(pts[pi] + at);
                    break;
                case Verb::kQuad:
                    builder.quad_to(pts[pi] + at, pts[pi + 1] + at);
                    break;
                case Verb::kCubic:
                    builder.cubic_to(pts[pi] + at, pts[pi + 1] + at, pts[pi + 2] + at);
                    break;
                case Verb::kClose:
                    builder.close();
                    break;
            }
            pi += static_cast<std::size_t>(point_count(v));
        }
        any = true;
    }
    if (!any) return std::nullopt;
    return builder.finish();
}

}  // namespace vellum::text
