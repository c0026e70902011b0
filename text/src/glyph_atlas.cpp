// GlyphAtlas: skyline packing into A8 pages, FreeType grey rasters with subpixel x shifts.

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H

#include <algorithm>
#include <cmath>
#include <cstring>

#include "font_impl.h"
#include "vellum/text/glyph_atlas.h"

namespace vellum::text {

PixelRect PixelRect::joined(const PixelRect& o) const {
    if (o.is_empty()) return *this;
    if (is_empty()) return o;
    const int l = std::min(x, o.x), t = std::min(y, o.y);
    const int r = std::max(x + width, o.x + o.width), b = std::max(y + height, o.y + o.height);
    return {l, t, r - l, b - t};
}

bool PixelRect::overlaps(const PixelRect& o) const {
    if (is_empty() || o.is_empty()) return false;
    return x < o.x + o.width && o.x < x + width && y < o.y + o.height && o.y < y + height;
}

bool PixelRect::contains(const PixelRect& o) const {
    if (o.is_empty()) return true;
    return o.x >= x && o.y >= y && o.x + o.width <= x + width && o.y + o.height <= y + height;
}

// --- SkylinePacker ------------------------------------------------------------------------

SkylinePacker::SkylinePacker(int width, int height)
    : width_(std::max(width, 1)), height_(std::max(height, 1)) {
    reset();
}

void SkylinePacker::reset() {
    skyline_.clear();
    skyline_.push_back({0, 0, width_});
}

int SkylinePacker::fit(std::size_t i, int w, int h) const {
    const int x = skyline_[i].x;
    if (x + w > width_) return -1;
    // The rect rests on the highest (largest y) skyline segment under its span.
    int y = 0;
    int remaining = w;
    for (std::size_t j = i; remaining > 0 && j < skyline_.size(); ++j) {
        y = std::max(y, skyline_[j].y);
        remaining -= skyline_[j].width;
    }
    if (y + h > height_) return -1;
    return y;
}

std::optional<PixelRect> SkylinePacker::insert(int w, int h) {
    if (w < 0 || h < 0) return std::nullopt;
    if (w == 0 || h == 0) return PixelRect{0, 0, 0, 0};
    // Bottom-left rule (y down, so "bottom" is the smallest top edge): the position whose top
    // edge lands lowest in y; ties go to the narrower segment, which wastes less.
    std::size_t best = skyline_.size();
    int best_y = height_ + 1, best_width = width_ + 1;
    for (std::size_t i = 0; i < skyline_.size(); ++i) {
        const int y = fit(i, w, h);
        if (y < 0) continue;
        if (best == skyline_.size() || y < best_y ||
            (y == best_y && skyline_[i].width < best_width)) {
            best = i;
            best_y = y;
            best_width = skyline_[i].width;
        }
    }
    if (best == skyline_.size()) return std::nullopt;
    const PixelRect rect{skyline_[best].x, best_y, w, h};

    // The new segment covers [x, x + w) at the rect's bottom; segments under it shrink or go.
    skyline_.insert(skyline_.begin() + static_cast<std::ptrdiff_t>(best),
                    Node{rect.x, rect.y + h, w});
    for (std::size_t i = best + 1; i < skyline_.size();) {
        const int covered_to = skyline_[i - 1].x + skyline_[i - 1].width;
        if (skyline_[i].x >= covered_to) break;
        const int shrink = covered_to - skyline_[i].x;
        if (skyline_[i].width <= shrink) {
            skyline_.erase(skyline_.begin() + static_cast<std::ptrdiff_t>(i));
            continue;
        }
        skyline_[i].x += shrink;
        skyline_[i].width -= shrink;
        break;
    }
    // Neighbours at the same height merge, so long flat stretches stay one segment.
    for (std::size_t i = 0; i + 1 < skyline_.size();) {
        if (skyline_[i].y == skyline_[i + 1].y) {
            skyline_[i].width += skyline_[i + 1].width;
            skyline_.erase(skyline_.begin() + static_cast<std::ptrdiff_t>(i + 1));
        } else {
            ++i;
        }
    }
    return rect;
}

// --- GlyphAtlas ---------------------------------------------------------------------------

std::size_t GlyphAtlas::KeyHash::operator()(const Key& k) const {
    // FNV-1a-style mixing of the four fields; collisions only cost a compare.
    std::uint64_t h = 1469598103934665603ull;
    const auto mix = [&](std::uint64_t v) {
        h ^= v;
        h *= 1099511628211ull;
    };
    mix(k.font_id);
    mix(k.glyph_id);
    mix(k.size_q);
    mix(k.bin);
    return static_cast<std::size_t>(h);
}

namespace {
GlyphAtlasOptions sanitized(GlyphAtlasOptions o) {
    o.page_width = std::max(o.page_width, 16);
    o.page_height = std::max(o.page_height, 16);
    o.max_pages = std::max(o.max_pages, 1);
    return o;
}
}  // namespace

GlyphAtlas::GlyphAtlas(GlyphAtlasOptions options)
    : options_(sanitized(options)), packer_(options_.page_width, options_.page_height) {
    add_page();
}

void GlyphAtlas::add_page() {
    AtlasPage page;
    page.width = options_.page_width;
    page.height = options_.page_height;
    page.pixels.assign(static_cast<std::size_t>(page.width) * static_cast<std::size_t>(page.height),
                       0);
    // A fresh texture has undefined contents: the first upload must send the whole page.
    page.dirty = {0, 0, page.width, page.height};
    pages_.push_back(std::move(page));
    packer_.reset();
}

void GlyphAtlas::clear_dirty(std::size_t index) {
    if (index < pages_.size()) pages_[index].dirty = {};
}

void GlyphAtlas::clear() {
    pages_.clear();
    glyphs_.clear();
    add_page();
}

SubpixelPosition GlyphAtlas::subpixel_position(float pen_x) {
    if (!std::isfinite(pen_x)) return {};
    // Round to the nearest 1/kSubpixelBins px; a position that rounds up to the next whole px
    // becomes bin 0 of that px.
    const double q = std::floor(static_cast<double>(pen_x) * kSubpixelBins + 0.5);
    const double whole = std::floor(q / kSubpixelBins);
    return {static_cast<int>(whole), static_cast<int>(q - whole * kSubpixelBins)};
}

GlyphAtlas::Key GlyphAtlas::make_key(const Font& font, std::uint32_t glyph_id, float size_px,
                                     int bin) {
    const long size_q = std::lround(static_cast<double>(size_px) * 64.0);
    return {font.id(), glyph_id, static_cast<std::uint32_t>(std::clamp(size_q, 1L, 0xFFFFFFL)),
            static_cast<std::uint32_t>(std::clamp(bin, 0, kSubpixelBins - 1))};
}

std::optional<AtlasGlyph> GlyphAtlas::find(const Font& font, std::uint32_t glyph_id, float size_px,
                                           int bin) const {
    if (!(size_px > 0.0f) || !std::isfinite(size_px)) return std::nullopt;
    auto it = glyphs_.find(make_key(font, glyph_id, size_px, bin));
    if (it == glyphs_.end()) return std::nullopt;
    return it->second;
}

AtlasResult GlyphAtlas::insert(const Font& font, std::uint32_t glyph_id, float size_px, int bin) {
    if (!(size_px > 0.0f) || !std::isfinite(size_px)) return {AtlasStatus::kNoGlyph, {}};
    const Key key = make_key(font, glyph_id, size_px, bin);
    if (auto it = glyphs_.find(key); it != glyphs_.end()) {
        return {AtlasStatus::kCached, it->second};
    }
    if (glyph_id >= static_cast<std::uint32_t>(font.glyph_count())) {
        return {AtlasStatus::kNoGlyph, {}};
    }

    const auto lock = font.lock_native_face();
    FT_Face face = font.impl().face.get();
    // 72 dpi makes one point one px; the size is the quantised key size, so equal keys give
    // equal rasters.
    if (FT_Set_Char_Size(face, 0, static_cast<FT_F26Dot6>(key.size_q), 72, 72) != 0 ||
        FT_Load_Glyph(face, glyph_id, FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP) != 0 ||
        face->glyph->format != FT_GLYPH_FORMAT_OUTLINE) {
        return {AtlasStatus::kNoGlyph, {}};
    }
    // Bin k shifts the outline right by k/4 px = k * 16 in 26.6 units.
    FT_Outline_Translate(&face->glyph->outline, static_cast<FT_Pos>(key.bin) * 64 / kSubpixelBins,
                         0);
    if (FT_Render_Glyph(face->glyph, FT_RENDER_MODE_NORMAL) != 0) {
        return {AtlasStatus::kNoGlyph, {}};
    }
    const FT_Bitmap& bitmap = face->glyph->bitmap;
    if (bitmap.pixel_mode != FT_PIXEL_MODE_GRAY && bitmap.rows > 0) {
        return {AtlasStatus::kNoGlyph, {}};
    }
    const int w = static_cast<int>(bitmap.width), h = static_cast<int>(bitmap.rows);
    AtlasGlyph glyph;
    glyph.bearing_x = face->glyph->bitmap_left;
    glyph.bearing_y = -face->glyph->bitmap_top;
    if (w == 0 || h == 0) {
        glyph.page = static_cast<std::uint32_t>(pages_.size() - 1);
        glyphs_.emplace(key, glyph);
        return {AtlasStatus::kInserted, glyph};
    }

    const int padded_w = w + 2 * kPadding, padded_h = h + 2 * kPadding;
    if (padded_w > options_.page_width || padded_h > options_.page_height) {
        return {AtlasStatus::kTooLarge, {}};
    }
    AtlasStatus status = AtlasStatus::kInserted;
    std::optional<PixelRect> slot = packer_.insert(padded_w, padded_h);
    if (!slot) {
        if (pages_.size() >= static_cast<std::size_t>(options_.max_pages)) {
            return {AtlasStatus::kFull, {}};
        }
        add_page();
        status = AtlasStatus::kNewPage;
        slot = packer_.insert(padded_w, padded_h);
        if (!slot) return {AtlasStatus::kTooLarge, {}};  // cannot happen: it fits an empty page
    }

    AtlasPage& page = pages_.back();
    glyph.page = static_cast<std::uint32_t>(pages_.size() - 1);
    glyph.rect = {slot->x + kPadding, slot->y + kPadding, w, h};
    // Rows flow down for a positive pitch; a negative pitch stores them bottom-up.
    const int pitch = bitmap.pitch;
    for (int row = 0; row < h; ++row) {
        const int src_row = pitch >= 0 ? row : h - 1 - row;
        const unsigned char* src =
            bitmap.buffer + static_cast<std::ptrdiff_t>(src_row) * std::abs(pitch);
        std::uint8_t* dst =
            page.pixels.data() +
            static_cast<std::size_t>(glyph.rect.y + row) * static_cast<std::size_t>(page.width) +
            static_cast<std::size_t>(glyph.rect.x);
        std::memcpy(dst, src, static_cast<std::size_t>(w));
    }
    page.dirty = page.dirty.joined(*slot);
    glyphs_.emplace(key, glyph);
    return {status, glyph};
}

}  // namespace vellum::text
