#pragma once
// The handles behind a Font. Internal to text/ (and to tests through the module's private include
// path); renderers use Font::native_ft_face() / native_hb_font() instead.

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include "ft_handles.h"
#include "vellum/text/font.h"

namespace vellum::text {

struct Font::Impl {
    // Declaration order is destruction order reversed: the HarfBuzz and FreeType objects read
    // `data` without copying it, so it is declared first and destroyed last.
    std::vector<std::uint8_t> data;
    detail::FtLibrary library;  // one per font: FT_Library is not thread-safe across faces
    detail::FtFace face;
    detail::HbBlob blob;
    detail::HbFace hb_face;
    detail::HbFont hb_font;         // scale = units per em, immutable, so shaping needs no lock
    mutable std::mutex face_mutex;  // guards `face` (its size and glyph slot)

    std::uint64_t id = 0;
    std::string family;
    std::string style_name;
    int weight = kNormalWeight;
    FontStyle style = FontStyle::kNormal;
    std::filesystem::path path;
    int face_index = 0;
    int units_per_em = 1000;
};

/// Names and style of a FreeType face, as Font and FontDatabase read them (font.cpp).
struct FaceDescription {
    std::string family;
    std::string style_name;
    int weight = kNormalWeight;
    FontStyle style = FontStyle::kNormal;
};
FaceDescription describe_face(FT_Face face);

}  // namespace vellum::text
