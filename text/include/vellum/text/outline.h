#pragma once

#include <cstdint>
#include <optional>

#include "vellum/text/font.h"
#include "vellum/text/shape.h"
#include "vellum/vector/path.h"

namespace vellum::text {

/// The outline of `glyph_id` at `size_px`, in px, y down, with the glyph origin at (0, 0):
/// unhinted (loaded in font units and scaled exactly, so it is linear in size), TrueType
/// conics as quads, CFF cubics as cubics, every contour closed. nullopt for a glyph without
/// outline (space, bitmap-only or out-of-range id) or size_px <= 0 / non-finite.
std::optional<Path> glyph_outline(const Font& font, std::uint32_t glyph_id, float size_px);

/// The outlines of a whole run, each glyph placed at its GlyphRun::positions(origin) point, in
/// one path (fill it nonzero). nullopt when no glyph has an outline.
std::optional<Path> run_outline(const GlyphRun& run, Point origin = {});

}  // namespace vellum::text
