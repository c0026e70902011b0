// A run of shaped glyphs in the scene (issue #5): what SVG <text> and the C++ API hand the
// renderers, so each can draw text its own way — as outlines through the path pipeline (any
// paint, any transform) or as texture-atlas glyph quads (GL) / cairo_show_glyphs (Cairo).
// It needs FillStyle, StrokeFill and Shape, which scene.h defines and then includes this
// file; included on its own it includes scene.h first. Hence include guards, not #pragma
// once: the file is entered twice in that case (VELLUM_SCENE_STYLES_DEFINED is scene.h's
// "styles are defined" mark).
#ifndef VELLUM_SCENE_TEXT_RUN_H_
#ifndef VELLUM_SCENE_STYLES_DEFINED
#include "vellum/scene/scene.h"
#else
#define VELLUM_SCENE_TEXT_RUN_H_

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "vellum/text/font.h"
#include "vellum/text/shape.h"
#include "vellum/vector/path.h"
#include "vellum/vector/point.h"
#include "vellum/vector/rect.h"

namespace vellum {

/// One glyph of a TextRun, placed in the run's coordinates (those of the enclosing group).
struct TextGlyph {
    /// Glyph index in TextRun::fonts[font]. Default: 0 (.notdef).
    std::uint32_t glyph_id = 0;
    /// Index into TextRun::fonts. Default: 0.
    std::uint16_t font = 0;
    /// The glyph origin on the baseline, user units, y down. Default: (0, 0).
    Point position;
    /// Rotation of the glyph about its origin, degrees, clockwise on screen (y down), as SVG's
    /// rotate list. Default: 0.
    float rotate_deg = 0.0f;
};

/// Text as positioned glyphs of one size, with a fill and a stroke as a Shape has (fill first).
/// The glyphs are drawn unhinted at size_px user units per em. Renderers that draw outlines use
/// `outline` (see update_outline()); the GL backend may draw unrotated glyphs from its atlas
/// and Cairo may draw them with cairo_show_glyphs (RenderOptions::text_mode).
struct TextRun {
    /// The fonts the glyphs use. Default: none (the run draws nothing).
    std::vector<text::FontPtr> fonts;
    /// The glyphs in drawing order. Default: none.
    std::vector<TextGlyph> glyphs;
    /// The em size, user units (px at scale 1); > 0 to draw anything. Default: 16.
    float size_px = 16.0f;
    /// Default: none.
    std::optional<FillStyle> fill;
    /// Default: none.
    std::optional<StrokeFill> stroke;
    /// Every glyph's outline placed at its position and rotation, in one path to fill nonzero
    /// (text/outline.h's glyph_outline per glyph). Set by update_outline(); null when no glyph
    /// has an outline (spaces only, bitmap-only fonts) or before update_outline() was called.
    std::shared_ptr<const Path> outline;

    /// Computes `outline` from fonts, glyphs and size_px. Call it after changing those.
    void update_outline();
    /// True when some glyph has a rotate_deg other than 0.
    bool has_rotation() const;
    /// The run as an outline Shape (outline, fill, stroke), for renderers and walkers that draw
    /// outlines; nullopt when `outline` is null or the run has neither fill nor stroke.
    std::optional<Shape> as_shape() const;
};

/// A TextRun from a shaped GlyphRun whose pen starts at `origin` (glyph i at
/// run.positions(origin)[i]); glyphs with id 0 (.notdef: no font has the character) are
/// dropped. The outline is computed; fill and stroke are left unset.
TextRun make_text_run(const text::GlyphRun& run, Point origin = {});

}  // namespace vellum

#endif  // VELLUM_SCENE_STYLES_DEFINED
#endif  // VELLUM_SCENE_TEXT_RUN_H_
