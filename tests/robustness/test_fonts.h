#pragma once

// The fonts the robustness tests lay text out with: DejaVu only, no system scan, so runs do
// not depend on what else the machine has installed.

#include "vellum/text/font_database.h"

namespace vellum::testing {

/// DejaVu from fonts-dejavu-core (CI installs it), "DejaVu Sans" the default: text elements
/// then take the layout path. Without the folder, text falls back to no fonts (drawn as
/// nothing) and the tests still run.
inline text::FontDatabase make_fonts() {
    text::FontDatabaseOptions options;
    options.skip_system_fonts = true;
    text::FontDatabase fonts(options);
    (void)fonts.add_font_dir("/usr/share/fonts/truetype/dejavu");
    fonts.set_default_family("DejaVu Sans");
    return fonts;
}

}  // namespace vellum::testing
