#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "vellum/base/result.h"
#include "vellum/text/font.h"

namespace vellum::text {

/// The five CSS generic families (CSS Fonts 4 §2.1.1).
enum class GenericFamily : std::uint8_t { kSerif, kSansSerif, kCursive, kFantasy, kMonospace };

/// What a piece of text asks for: a CSS font-family list plus weight and style.
struct FontQuery {
    /// Family names in preference order; generic names ("serif", "sans-serif", "cursive",
    /// "fantasy", "monospace") map through the database. Matched case-insensitively, surrounding
    /// spaces and quotes ignored. Default: empty (the database's default family).
    std::vector<std::string> families;
    /// CSS weight 1..1000 (clamped). Default: 400.
    int weight = kNormalWeight;
    /// Default: kNormal.
    FontStyle style = FontStyle::kNormal;
};

/// One face the database knows about, before it is loaded.
struct FaceInfo {
    std::string family;                    ///< Family name as the font (or fontconfig) reports it.
    std::string style_name;                ///< Subfamily, e.g. "Bold".
    std::filesystem::path path;            ///< The font file.
    int face_index = 0;                    ///< Index within a collection. Default: 0.
    int weight = kNormalWeight;            ///< CSS weight. Default: 400.
    FontStyle style = FontStyle::kNormal;  ///< Default: kNormal.
    bool system = false;                   ///< True when it came from fontconfig. Default: false.
};

/// Construction options of a FontDatabase.
struct FontDatabaseOptions {
    /// When true, fontconfig's system fonts are not enumerated: only add_font_dir()/
    /// add_font_file() fonts exist (reproducible tests, the resvg corpus). Default: false.
    bool skip_system_fonts = false;
};

/// The set of faces text may use, plus CSS font matching (CSS Fonts 4 §5.2) and per-character
/// fallback. Faces are scanned for their names and styles when added and loaded (FreeType +
/// HarfBuzz) on first use; loaded fonts are cached and shared. Faces added with add_font_dir()
/// come before system faces, in the order added, so they win ties. System faces are listed
/// through fontconfig on the first call that needs them (faces(), a match, a family name), not
/// at construction, so a database nothing is asked of costs no fontconfig set-up.
///
/// Not thread-safe (use it from one thread, or guard it); the Fonts it hands out are.
class FontDatabase {
  public:
    /// A database with the system fonts (unless options.skip_system_fonts) and the generic
    /// mappings: fontconfig's answers for the generic names with system fonts, otherwise
    /// DejaVu Serif / DejaVu Sans / DejaVu Sans / DejaVu Sans / DejaVu Sans Mono.
    explicit FontDatabase(FontDatabaseOptions options = {});
    ~FontDatabase();
    FontDatabase(const FontDatabase&) = delete;
    FontDatabase& operator=(const FontDatabase&) = delete;
    FontDatabase(FontDatabase&&) noexcept;
    FontDatabase& operator=(FontDatabase&&) noexcept;

    /// Adds every font file (.ttf .otf .ttc .otc, any case) under `dir`, recursively, every
    /// face of collections included. Repeatable; files already added are skipped. Files that
    /// FreeType rejects are skipped silently. Returns the number of faces added. Errors: kIo
    /// when `dir` is not a readable directory.
    Result<int> add_font_dir(const std::filesystem::path& dir);
    /// Adds every face of one font file. Returns the number added (0 when already present).
    /// Errors: kIo, kFont as Font::from_file().
    Result<int> add_font_file(const std::filesystem::path& path);

    /// All faces known: added ones first, then system ones.
    std::span<const FaceInfo> faces() const;

    /// The family used when nothing in a query's list matches. Default: the sans-serif mapping.
    void set_default_family(std::string family);
    const std::string& default_family() const;
    /// The family a generic name maps to.
    void set_generic_family(GenericFamily generic, std::string family);
    const std::string& generic_family(GenericFamily generic) const;

    /// The face for the first family in the list that the database has (after generic
    /// mapping), chosen by style then nearest weight as CSS says; else the default family's;
    /// else the first face that loads. nullptr when the database has no loadable face.
    FontPtr match(const FontQuery& query);
    /// The fonts to try for each character, in order: the match for each listed family that
    /// exists (duplicates dropped), then the default family's. Empty when nothing matches.
    std::vector<FontPtr> fallback_chain(const FontQuery& query);
    /// The first font of fallback_chain(query) with a glyph for `codepoint`; when none has it,
    /// any other face of the database (added faces in order, then fontconfig's pick for the
    /// character among system faces). nullptr when no face has it.
    FontPtr font_for_char(const FontQuery& query, char32_t codepoint);
    /// The last-resort part of font_for_char(), whatever the query: the first added face with
    /// the glyph, else fontconfig's system pick. Cached per codepoint (until faces are added).
    /// nullptr when no face has it.
    FontPtr last_resort_for_char(char32_t codepoint);

    /// Loads (or returns the cached) font for faces()[index]. nullptr when it fails to load or
    /// the index is out of range.
    FontPtr load(std::size_t index);

    struct Impl;

  private:
    std::unique_ptr<Impl> impl_;
};

/// The generic family a name denotes ("serif", "sans-serif", ...; case-insensitive), if any.
std::optional<GenericFamily> parse_generic_family(std::string_view name);

/// CSS Fonts 4 §5.2 step 4: the index in `faces` of the best face for `weight` and `style`
/// among faces that all belong to one family. nullopt when `faces` is empty. Exposed for tests
/// and for callers with their own face lists.
std::optional<std::size_t> match_style_and_weight(std::span<const FaceInfo> faces, int weight,
                                                  FontStyle style);

}  // namespace vellum::text
