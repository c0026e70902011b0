// Font: FreeType face + HarfBuzz font over one copy of the font bytes.

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_TRUETYPE_TABLES_H
#include <hb-ot.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>

#include "font_impl.h"
#include "vellum/base/bounded_read.h"
#include "vellum/text/font.h"

namespace vellum::text {
namespace {

std::atomic<std::uint64_t> g_next_font_id{1};

bool contains_word(std::string_view haystack, std::string_view needle) {
    auto lower = [](unsigned char c) { return static_cast<char>(std::tolower(c)); };
    std::string h(haystack), n(needle);
    std::transform(h.begin(), h.end(), h.begin(), lower);
    std::transform(n.begin(), n.end(), n.begin(), lower);
    return h.find(n) != std::string::npos;
}

// Font files are read whole (FreeType works on the bytes in memory). The largest real ones are
// CJK collections of about 120 MB (Noto Sans CJK .ttc), hence a limit past the default's.
constexpr std::size_t kMaxFontFileBytes = std::size_t{256} << 20;

Result<std::vector<std::uint8_t>> read_file(const std::filesystem::path& path) {
    ReadOptions options;
    options.limit_bytes = kMaxFontFileBytes;
    Result<std::vector<std::uint8_t>> bytes = read_file_bounded(path.string(), options);
    if (!bytes) return make_error(bytes.error().code, "font file " + bytes.error().message);
    return bytes;
}

}  // namespace

FaceDescription describe_face(FT_Face face) {
    FaceDescription d;
    d.family = face->family_name != nullptr ? face->family_name : "";
    d.style_name = face->style_name != nullptr ? face->style_name : "";
    const auto* os2 = static_cast<const TT_OS2*>(FT_Get_Sfnt_Table(face, FT_SFNT_OS2));
    if (os2 != nullptr && os2->version != 0xFFFF && os2->usWeightClass > 0) {
        int w = os2->usWeightClass;
        // Some old fonts store 1..9 instead of 100..900.
        if (w < 10) w *= 100;
        d.weight = std::clamp(w, kMinFontWeight, kMaxFontWeight);
    } else {
        d.weight = (face->style_flags & FT_STYLE_FLAG_BOLD) != 0 ? kBoldWeight : kNormalWeight;
    }
    // fsSelection bit 9 is OBLIQUE (OpenType OS/2 v4); the name catches older fonts.
    const bool oblique_bit = os2 != nullptr && os2->version != 0xFFFF && os2->version >= 4 &&
                             (os2->fsSelection & (1u << 9)) != 0;
    if (oblique_bit || contains_word(d.style_name, "oblique")) {
        d.style = FontStyle::kOblique;
    } else if ((face->style_flags & FT_STYLE_FLAG_ITALIC) != 0 ||
               contains_word(d.style_name, "italic")) {
        d.style = FontStyle::kItalic;
    }
    return d;
}

Font::Font(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Font::~Font() = default;

Result<std::shared_ptr<const Font>> Font::from_file(const std::filesystem::path& path,
                                                    int face_index) {
    auto bytes = read_file(path);
    if (!bytes) return bytes.error();
    auto font = load(std::move(bytes.value()), face_index, path);
    if (!font) {
        return make_error(font.error().code, font.error().message + " (" + path.string() + ")");
    }
    return font;
}

Result<std::shared_ptr<const Font>> Font::from_memory(std::span<const std::uint8_t> data,
                                                      int face_index) {
    return load(std::vector<std::uint8_t>(data.begin(), data.end()), face_index, {});
}

Result<std::shared_ptr<const Font>> Font::load(std::vector<std::uint8_t> data, int face_index,
                                               std::filesystem::path path) {
    if (face_index < 0) return make_error(ErrorCode::kInvalid, "negative face index");
    auto impl = std::make_unique<Impl>();
    impl->data = std::move(data);
    impl->path = std::move(path);
    impl->library = detail::make_ft_library();
    if (!impl->library) return make_error(ErrorCode::kFont, "FreeType failed to initialise");

    FT_Face face = nullptr;
    const FT_Error err =
        FT_New_Memory_Face(impl->library.get(), impl->data.data(),
                           static_cast<FT_Long>(impl->data.size()), face_index, &face);
    if (err != 0 || face == nullptr) {
        return make_error(ErrorCode::kFont, "FreeType cannot open face " +
                                                std::to_string(face_index) + " (error " +
                                                std::to_string(err) + ")");
    }
    impl->face.reset(face);

    // HarfBuzz reads the same bytes (read-only: it never writes or frees them).
    impl->blob.reset(hb_blob_create(reinterpret_cast<const char*>(impl->data.data()),
                                    static_cast<unsigned>(impl->data.size()),
                                    HB_MEMORY_MODE_READONLY, nullptr, nullptr));
    impl->hb_face.reset(hb_face_create(impl->blob.get(), static_cast<unsigned>(face_index)));
    impl->hb_font.reset(hb_font_create(impl->hb_face.get()));
    if (hb_face_get_glyph_count(impl->hb_face.get()) == 0 && face->num_glyphs > 0) {
        return make_error(ErrorCode::kFont, "HarfBuzz cannot read the face");
    }
    // Bitmap-only faces report 0 units per em; 1000 keeps the maths finite for them.
    impl->units_per_em = face->units_per_EM > 0 ? face->units_per_EM : 1000;
    // Shaping in font units keeps positions exact and unhinted; shape() scales them to px.
    hb_font_set_scale(impl->hb_font.get(), impl->units_per_em, impl->units_per_em);
    hb_ot_font_set_funcs(impl->hb_font.get());
    hb_font_make_immutable(impl->hb_font.get());

    impl->id = g_next_font_id.fetch_add(1);
    impl->face_index = face_index;
    FaceDescription d = describe_face(face);
    impl->family = std::move(d.family);
    impl->style_name = std::move(d.style_name);
    impl->weight = d.weight;
    impl->style = d.style;
    return std::shared_ptr<const Font>(new Font(std::move(impl)));
}

Result<int> Font::face_count(const std::filesystem::path& path) {
    auto lib = detail::make_ft_library();
    if (!lib) return make_error(ErrorCode::kFont, "FreeType failed to initialise");
    if (!std::filesystem::is_regular_file(path)) {
        return make_error(ErrorCode::kIo, "no font file " + path.string());
    }
    FT_Face face = nullptr;
    // Face index -1 only probes: FreeType fills num_faces without loading a face.
    const FT_Error err = FT_New_Face(lib.get(), path.c_str(), -1, &face);
    if (err != 0 || face == nullptr) {
        return make_error(ErrorCode::kFont, "FreeType cannot open " + path.string());
    }
    detail::FtFace owner(face);
    return static_cast<int>(face->num_faces);
}

Result<std::shared_ptr<const Font>> Font::from_family(std::string_view family, int weight,
                                                      FontStyle style) {
    if (FcInit() == FcFalse) return make_error(ErrorCode::kFont, "fontconfig failed to initialise");
    detail::FcPatternPtr pattern(FcPatternCreate());
    const std::string name(family);
    FcPatternAddString(pattern.get(), FC_FAMILY, reinterpret_cast<const FcChar8*>(name.c_str()));
    FcPatternAddDouble(
        pattern.get(), FC_WEIGHT,
        FcWeightFromOpenTypeDouble(std::clamp(weight, kMinFontWeight, kMaxFontWeight)));
    const int slant = style == FontStyle::kItalic    ? FC_SLANT_ITALIC
                      : style == FontStyle::kOblique ? FC_SLANT_OBLIQUE
                                                     : FC_SLANT_ROMAN;
    FcPatternAddInteger(pattern.get(), FC_SLANT, slant);
    FcPatternAddBool(pattern.get(), FC_SCALABLE, FcTrue);
    FcConfigSubstitute(nullptr, pattern.get(), FcMatchPattern);
    FcDefaultSubstitute(pattern.get());
    FcResult result = FcResultNoMatch;
    detail::FcPatternPtr match(FcFontMatch(nullptr, pattern.get(), &result));
    if (!match || result != FcResultMatch) {
        return make_error(ErrorCode::kFont, "fontconfig found no font for '" + name + "'");
    }
    FcChar8* file = nullptr;
    int index = 0;
    if (FcPatternGetString(match.get(), FC_FILE, 0, &file) != FcResultMatch || file == nullptr) {
        return make_error(ErrorCode::kFont, "fontconfig match for '" + name + "' has no file");
    }
    FcPatternGetInteger(match.get(), FC_INDEX, 0, &index);
    // Variable-font named instances are encoded in the high 16 bits; load the default instance.
    return from_file(reinterpret_cast<const char*>(file), index & 0xFFFF);
}

std::uint64_t Font::id() const { return impl_->id; }
const std::string& Font::family() const { return impl_->family; }
const std::string& Font::style_name() const { return impl_->style_name; }
int Font::weight() const { return impl_->weight; }
FontStyle Font::style() const { return impl_->style; }
const std::filesystem::path& Font::path() const { return impl_->path; }
int Font::face_index() const { return impl_->face_index; }
int Font::units_per_em() const { return impl_->units_per_em; }
int Font::glyph_count() const { return static_cast<int>(impl_->face->num_glyphs); }
bool Font::is_scalable() const {
    if (FT_IS_SCALABLE(impl_->face.get())) return true;
    // FreeType reports faces with an `sbix` table as not scalable even when they also have
    // outlines (the resvg corpus's CFF-and-SBIX.otf); look for outline tables directly.
    for (const hb_tag_t tag :
         {HB_TAG('g', 'l', 'y', 'f'), HB_TAG('C', 'F', 'F', ' '), HB_TAG('C', 'F', 'F', '2')}) {
        detail::HbBlob table(hb_face_reference_table(impl_->hb_face.get(), tag));
        if (hb_blob_get_length(table.get()) > 0) return true;
    }
    return false;
}

Rect Font::bbox_font_units() const {
    const FT_BBox& b = impl_->face->bbox;
    return Rect::from_ltrb(static_cast<float>(b.xMin), static_cast<float>(b.yMin),
                           static_cast<float>(b.xMax), static_cast<float>(b.yMax));
}

FontMetrics Font::metrics(float size_px) const {
    if (!(size_px > 0.0f) || !std::isfinite(size_px)) return {};
    const FT_Face face = impl_->face.get();
    const float scale = size_px / static_cast<float>(impl_->units_per_em);
    FontMetrics m;
    m.ascent_px = static_cast<float>(face->ascender) * scale;
    m.descent_px = -static_cast<float>(face->descender) * scale;
    // face->height is ascender - descender + line gap in font units.
    m.line_gap_px =
        std::max(0.0f, static_cast<float>(face->height - face->ascender + face->descender) * scale);
    return m;
}

std::optional<std::uint32_t> Font::glyph_for(char32_t codepoint) const {
    hb_codepoint_t glyph = 0;
    if (hb_font_get_nominal_glyph(impl_->hb_font.get(), codepoint, &glyph) == 0 || glyph == 0) {
        return std::nullopt;
    }
    return glyph;
}

float Font::advance_px(std::uint32_t glyph_id, float size_px) const {
    if (glyph_id >= static_cast<std::uint32_t>(glyph_count())) return 0.0f;
    const hb_position_t adv = hb_font_get_glyph_h_advance(impl_->hb_font.get(), glyph_id);
    return static_cast<float>(adv) * size_px / static_cast<float>(impl_->units_per_em);
}

void* Font::native_ft_face() const { return impl_->face.get(); }
void* Font::native_hb_font() const { return impl_->hb_font.get(); }
std::unique_lock<std::mutex> Font::lock_native_face() const {
    return std::unique_lock<std::mutex>(impl_->face_mutex);
}

}  // namespace vellum::text
