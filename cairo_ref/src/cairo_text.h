#pragma once

// TextRun through Cairo (issue #5, docs/architecture.md §4): the same FreeType face as Vellum's own
// text code (the Font's file and face index, opened by cairo_text.cpp for Cairo alone; why there)
// and the same HarfBuzz positions (the run's glyphs), drawn with
// cairo_glyph_path (outline comparison) or cairo_show_glyphs (atlas comparison), with the
// font options set explicitly: no hinting, hint metrics off, grey antialiasing.

#include <cairo.h>

#include "vellum/scene/renderer.h"
#include "vellum/scene/scene.h"

namespace vellum::cairo_detail {

/// Whether `run` is filled with cairo_show_glyphs under `mode`: only kAtlas asks for it, and
/// only for a run without per-glyph rotation (show_glyphs places glyphs upright).
bool use_show_glyphs(const TextRun& run, TextMode mode);

/// Replaces Cairo's current path with the glyph outlines of `run` (cairo_glyph_path, glyphs of
/// one font at a time, rotated glyphs one by one about their origins), in the current user
/// space. Glyphs of missing fonts are skipped; a run of size <= 0 leaves the path empty.
void text_path(cairo_t* cr, const TextRun& run, cairo_antialias_t antialias);

/// Draws the glyphs of `run` with cairo_show_glyphs in the current source and operator (no
/// rotation: see use_show_glyphs). Leaves the current path empty.
void show_text_glyphs(cairo_t* cr, const TextRun& run, cairo_antialias_t antialias);

}  // namespace vellum::cairo_detail
