#pragma once

// The font database <text> is laid out with, from the --font-dir and family options.

#include <memory>

#include "args.h"
#include "vellum/text/font_database.h"

namespace vellum::cli {

/// --font-dir directories first (in order), system fonts unless --skip-system-fonts, then the
/// family mappings that were given. An unreadable --font-dir is a warning, not an error: the
/// text then falls back to whatever fonts remain. Cheap when no --font-dir is given: the
/// database lists system fonts only when a document's text first asks (font_database.h).
std::unique_ptr<text::FontDatabase> make_font_database(const FontOptions& options);

}  // namespace vellum::cli
