// The CLI's font database (fonts.h).
#include "fonts.h"

#include <cstdio>
#include <string>
#include <utility>

namespace vellum::cli {

std::unique_ptr<text::FontDatabase> make_font_database(const FontOptions& options) {
    text::FontDatabaseOptions db_options;
    db_options.skip_system_fonts = options.skip_system_fonts;
    auto db = std::make_unique<text::FontDatabase>(db_options);
    for (const std::string& dir : options.font_dirs) {
        if (Result<int> added = db->add_font_dir(dir); !added) {
            std::fprintf(stderr, "vellum: warning: --font-dir %s: %s\n", dir.c_str(),
                         added.error().message.c_str());
        }
    }
    const std::pair<const std::string*, text::GenericFamily> generics[] = {
        {&options.serif_family, text::GenericFamily::kSerif},
        {&options.sans_serif_family, text::GenericFamily::kSansSerif},
        {&options.cursive_family, text::GenericFamily::kCursive},
        {&options.fantasy_family, text::GenericFamily::kFantasy},
        {&options.monospace_family, text::GenericFamily::kMonospace},
    };
    for (const auto& [family, generic] : generics) {
        if (!family->empty()) db->set_generic_family(generic, *family);
    }
    if (!options.default_family.empty()) db->set_default_family(options.default_family);
    return db;
}

}  // namespace vellum::cli
