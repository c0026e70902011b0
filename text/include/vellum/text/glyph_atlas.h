#pragma once

#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "vellum/text/font.h"

namespace vellum::text {

/// An integer rectangle in atlas page pixels: x, y of the top-left corner, width, height.
/// Default: the empty rect at (0, 0).
struct PixelRect {
    int x = 0;
    int y = 0;
    int width = 0;
    int height = 0;

    bool is_empty() const { return width <= 0 || height <= 0; }
    /// The smallest rect holding both; empty operands are ignored.
    PixelRect joined(const PixelRect& o) const;
    /// True when the two share at least one pixel.
    bool overlaps(const PixelRect& o) const;
    /// True when o lies inside this rect (an empty o is inside anything).
    bool contains(const PixelRect& o) const;
    friend bool operator==(const PixelRect&, const PixelRect&) = default;
};

/// Skyline bottom-left rectangle packer (Jylänki, "A Thousand Ways to Pack the Bin", 2010):
/// the skyline is a list of horizontal segments; a rect goes where its top edge lands lowest
/// (ties: the narrower fit). Used by GlyphAtlas; public for tests and other atlases.
class SkylinePacker {
  public:
    /// A packer for a width × height area (both >= 1; smaller values are raised to 1).
    SkylinePacker(int width, int height);

    /// Places a width × height rect (both >= 0); nullopt when it does not fit. Zero-size rects
    /// get an empty rect at (0, 0) and take no space.
    std::optional<PixelRect> insert(int width, int height);
    /// Forgets every rect.
    void reset();
    int width() const { return width_; }
    int height() const { return height_; }

  private:
    struct Node {
        int x;
        int y;
        int width;
    };
    /// The y at which a w-wide rect would sit if its left edge were at node i's x, or -1.
    int fit(std::size_t i, int w, int h) const;

    int width_;
    int height_;
    std::vector<Node> skyline_;
};

/// One A8 page of the atlas: row-major coverage bytes, 0 = empty, 255 = covered.
struct AtlasPage {
    int width = 0;                     ///< px.
    int height = 0;                    ///< px.
    std::vector<std::uint8_t> pixels;  ///< width * height bytes, rows top to bottom.
    /// The union of glyph rects (padding included) written since the last clear_dirty():
    /// upload just this. A new (or cleared) page starts fully dirty, since its texture has no
    /// defined contents yet. Empty when nothing changed.
    PixelRect dirty;
};

/// Where a glyph's raster lives in the atlas.
struct AtlasGlyph {
    std::uint32_t page = 0;  ///< Index of the page. Default: 0.
    /// The glyph's coverage in the page, padding excluded (1 transparent px lies around it).
    /// Empty for glyphs with no pixels (spaces).
    PixelRect rect;
    /// From the pen position (after snapping to the integer px of its bin, see
    /// subpixel_position()) to the top-left of `rect`, px, y down: the quad's top-left is at
    /// (floor_x + bearing_x, pen_y + bearing_y).
    int bearing_x = 0;
    int bearing_y = 0;
};

/// What GlyphAtlas::insert() did. "Full" is an expected event, as in NanoVG.
enum class AtlasStatus : std::uint8_t {
    kCached,    ///< Already in the atlas; nothing changed.
    kInserted,  ///< Rasterised into an existing page (its dirty rect grew).
    kNewPage,   ///< The current page was full, so a new page was started and the glyph put
                ///< there: the caller needs a new texture (older pages stay valid).
    kFull,      ///< max_pages pages are full: nothing inserted. Flush what was drawn, call
                ///< clear(), then insert again.
    kTooLarge,  ///< The glyph (plus padding) is larger than a page: draw it as a path instead.
    kNoGlyph,   ///< Loading or rendering failed (bad id, bitmap-only face): draw nothing.
};

/// The result of an insert: a status, and the glyph when the status is kCached, kInserted or
/// kNewPage.
struct AtlasResult {
    AtlasStatus status = AtlasStatus::kNoGlyph;
    std::optional<AtlasGlyph> glyph;
};

/// How a pen x position splits into an integer px and a subpixel bin.
struct SubpixelPosition {
    int x_px = 0;  ///< floor of the snapped position.
    int bin = 0;   ///< 0..kSubpixelBins-1: the glyph is rasterised shifted right by bin / bins px.
};

/// Construction options of a GlyphAtlas.
struct GlyphAtlasOptions {
    int page_width = 1024;   ///< px, >= 16. Default: 1024.
    int page_height = 1024;  ///< px, >= 16. Default: 1024.
    /// Pages kept before insert() reports kFull (>= 1). Default: 4.
    int max_pages = 4;
};

/// A cache of grey (A8) glyph rasters in pages, for the GL backend's textured glyph quads.
/// Keyed by (font id, glyph id, size in 1/64 px, subpixel bin); each glyph is rasterised by
/// FreeType unhinted with its outline shifted right by bin / 4 px, so text keeps its
/// fractional advances. Rects are packed with SkylinePacker and 1 px padding on each side, so
/// bilinear sampling never bleeds a neighbour in.
///
/// Full pages: the atlas starts a new page by itself (kNewPage) until max_pages; then kFull,
/// and the caller flushes and clear()s. Not thread-safe.
class GlyphAtlas {
  public:
    /// Subpixel positions per px along x.
    static constexpr int kSubpixelBins = 4;
    /// Transparent px kept around each glyph.
    static constexpr int kPadding = 1;

    explicit GlyphAtlas(GlyphAtlasOptions options = {});

    /// Snaps a pen x to the nearest quarter px, as the bin and the integer px to draw from.
    static SubpixelPosition subpixel_position(float pen_x);

    /// Finds or rasterises glyph `glyph_id` of `font` at `size_px` (> 0, quantised to 1/64 px)
    /// for subpixel `bin` (0..3, clamped).
    AtlasResult insert(const Font& font, std::uint32_t glyph_id, float size_px, int bin);
    /// The cached glyph, without rasterising. nullopt when absent.
    std::optional<AtlasGlyph> find(const Font& font, std::uint32_t glyph_id, float size_px,
                                   int bin) const;

    /// Pages so far (at least one).
    std::size_t page_count() const { return pages_.size(); }
    const AtlasPage& page(std::size_t index) const { return pages_[index]; }
    /// Marks page `index` as uploaded: its dirty rect becomes empty.
    void clear_dirty(std::size_t index);
    /// Drops every glyph and page but one, which is zeroed and fully dirty.
    void clear();
    /// Glyphs cached.
    std::size_t glyph_count() const { return glyphs_.size(); }

  private:
    struct Key {
        std::uint64_t font_id;
        std::uint32_t glyph_id;
        std::uint32_t size_q;  // size in 1/64 px (26.6)
        std::uint32_t bin;
        friend bool operator==(const Key&, const Key&) = default;
    };
    struct KeyHash {
        std::size_t operator()(const Key& k) const;
    };
    static Key make_key(const Font& font, std::uint32_t glyph_id, float size_px, int bin);
    void add_page();

    GlyphAtlasOptions options_;
    std::vector<AtlasPage> pages_;
    SkylinePacker packer_;  // packs the last page only; older pages are full
    std::unordered_map<Key, AtlasGlyph, KeyHash> glyphs_;
};

}  // namespace vellum::text
