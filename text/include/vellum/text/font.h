#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "vellum/base/result.h"
#include "vellum/vector/rect.h"

namespace vellum::text {

/// The CSS font-style of a face or a query. Default: kNormal.
enum class FontStyle : std::uint8_t {
    kNormal,   ///< Upright.
    kItalic,   ///< A true italic design.
    kOblique,  ///< A slanted upright design (FreeType reports it as italic; told apart by name).
};

/// The CSS font-weight range (CSS Fonts 4 §2.2); values outside are clamped by users of it.
inline constexpr int kMinFontWeight = 1;
inline constexpr int kMaxFontWeight = 1000;
/// CSS `normal` and `bold`.
inline constexpr int kNormalWeight = 400;
inline constexpr int kBoldWeight = 700;

/// Vertical metrics of a font at one size, in px. Both ascent and descent are positive
/// distances from the baseline (up and down), so with y down the line box spans
/// [baseline - ascent_px, baseline + descent_px].
struct FontMetrics {
    float ascent_px = 0.0f;    ///< Baseline to the top of the line box, positive. Default: 0.
    float descent_px = 0.0f;   ///< Baseline to the bottom of the line box, positive. Default: 0.
    float line_gap_px = 0.0f;  ///< Extra space between lines. Default: 0.
    /// ascent + descent + line gap: the distance between baselines. Default: 0.
    float line_height_px() const { return ascent_px + descent_px + line_gap_px; }
};

/// A loaded font face: a FreeType face plus a HarfBuzz font over the same bytes, owned through
/// RAII handles (text/src/ft_handles.h). Fonts are shared immutable assets: pass them as
/// std::shared_ptr<const Font>. Every const member is safe to call from several threads; the
/// FreeType face is guarded by an internal mutex (see lock_native_face()).
///
/// All sizes are in px (one px = one user unit at scale 1); no hinting is ever applied, so
/// outlines, advances and rasters scale linearly with size, as in Cairo with hinting off.
class Font {
  public:
    /// Loads face `face_index` (0-based; a .ttc/.otc collection holds several) of the font file
    /// at `path`. TrueType (glyf) and OpenType/CFF outlines are both supported. Errors: kIo when
    /// the file cannot be read, kFont when FreeType or HarfBuzz rejects it or the index is out
    /// of range. Bitmap-only faces load, but have no outlines.
    static Result<std::shared_ptr<const Font>> from_file(const std::filesystem::path& path,
                                                         int face_index = 0);
    /// As from_file() but from bytes in memory (copied into the Font).
    static Result<std::shared_ptr<const Font>> from_memory(std::span<const std::uint8_t> data,
                                                           int face_index = 0);
    /// Asks fontconfig for the best system face for `family` at `weight` (1..1000, CSS scale)
    /// and `style`, and loads it. fontconfig always answers with some font: compare family()
    /// with the request when an exact family matters. Errors: kFont when fontconfig has no
    /// fonts at all or the matched file fails to load.
    static Result<std::shared_ptr<const Font>> from_family(std::string_view family,
                                                           int weight = kNormalWeight,
                                                           FontStyle style = FontStyle::kNormal);
    /// The number of faces in the font file at `path` (1 for a plain .ttf/.otf). Errors: kIo,
    /// kFont as from_file().
    static Result<int> face_count(const std::filesystem::path& path);

    ~Font();
    Font(const Font&) = delete;
    Font& operator=(const Font&) = delete;

    /// A process-unique id (never reused while the process lives), for cache keys.
    std::uint64_t id() const;
    /// The family name (the typographic family where the font has one), e.g. "DejaVu Sans".
    const std::string& family() const;
    /// The subfamily name, e.g. "Bold Oblique".
    const std::string& style_name() const;
    /// CSS weight from the OS/2 table (usWeightClass), 400 or 700 (from the bold flag) when
    /// the font has no OS/2 table.
    int weight() const;
    /// Italic/oblique from the style flags and the subfamily name ("Oblique" → kOblique).
    FontStyle style() const;
    /// The file the font came from; empty for from_memory().
    const std::filesystem::path& path() const;
    /// The face index inside its file. Default: 0.
    int face_index() const;

    /// Font design units per em (typically 1000 for CFF, 2048 for TrueType).
    int units_per_em() const;
    /// The number of glyphs in the face.
    int glyph_count() const;
    /// The union of all glyph bounds in font units, y up, as stored in the `head` table:
    /// left = xMin, top = yMin, right = xMax, bottom = yMax.
    Rect bbox_font_units() const;
    /// Vertical metrics at `size_px` (hhea or OS/2, as FreeType chooses). size_px <= 0 → zeros.
    FontMetrics metrics(float size_px) const;
    /// True when the face has outlines (TrueType or CFF), false for bitmap-only faces.
    bool is_scalable() const;

    /// The nominal glyph for a codepoint from the cmap, or nullopt when the font lacks it.
    std::optional<std::uint32_t> glyph_for(char32_t codepoint) const;
    /// True when glyph_for(codepoint) has a value.
    bool has_glyph(char32_t codepoint) const { return glyph_for(codepoint).has_value(); }
    /// The unhinted horizontal advance of `glyph_id` at `size_px`, in px. 0 for unknown ids.
    float advance_px(std::uint32_t glyph_id, float size_px) const;

    /// For renderers only (the Cairo reference): the FreeType `FT_Face` behind this font, as
    /// void* so FreeType types stay out of public headers; cast with
    /// `static_cast<FT_Face>(font.native_ft_face())`. Valid as long as the Font lives. FreeType
    /// faces are not thread-safe: hold lock_native_face() while calling FreeType on it (Vellum's
    /// own outline and atlas code takes the same lock), and do not change its char size
    /// permanently (set it before each use; Vellum does). A cairo_font_face_t made from it
    /// must keep the Font alive, e.g. by holding a FontPtr in its user data.
    void* native_ft_face() const;
    /// The HarfBuzz `hb_font_t*` (immutable, thread-safe; scale = units per em), as void*.
    void* native_hb_font() const;
    /// The lock that guards the FreeType face; see native_ft_face().
    [[nodiscard]] std::unique_lock<std::mutex> lock_native_face() const;

    struct Impl;
    /// Internal (text/src/font_impl.h): the handles behind the font.
    const Impl& impl() const { return *impl_; }

  private:
    explicit Font(std::unique_ptr<Impl> impl);
    static Result<std::shared_ptr<const Font>> load(std::vector<std::uint8_t> data, int face_index,
                                                    std::filesystem::path path);
    std::unique_ptr<Impl> impl_;
};

/// Shared handle to an immutable font.
using FontPtr = std::shared_ptr<const Font>;

}  // namespace vellum::text
