// Skyline packing and the glyph atlas: no overlaps, padding, full pages, dirty rectangles.

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "text_test_util.h"
#include "vellum/text/glyph_atlas.h"
#include "vellum/text/outline.h"

namespace vellum::text {
namespace {

PixelRect inflate(const PixelRect& r, int d) {
    return {r.x - d, r.y - d, r.width + 2 * d, r.height + 2 * d};
}

TEST(PixelRect, JoinOverlapContain) {
    const PixelRect a{0, 0, 10, 10}, b{10, 0, 5, 5}, c{9, 9, 2, 2};
    EXPECT_FALSE(a.overlaps(b));  // touching edges share no pixel
    EXPECT_TRUE(a.overlaps(c));
    EXPECT_EQ(a.joined(b), (PixelRect{0, 0, 15, 10}));
    EXPECT_EQ(a.joined(PixelRect{}), a);
    EXPECT_TRUE(a.joined(c).contains(c));
    EXPECT_FALSE(a.contains(c));
}

TEST(SkylinePacker, RandomRectsNeverOverlapAndStayInside) {
    std::mt19937 rng(1234);
    std::uniform_int_distribution<int> size(1, 40);
    SkylinePacker packer(256, 256);
    std::vector<PixelRect> placed;
    int failures = 0;
    for (int i = 0; i < 400 && failures < 20; ++i) {
        auto r = packer.insert(size(rng), size(rng));
        if (!r) {
            ++failures;
            continue;
        }
        EXPECT_GE(r->x, 0);
        EXPECT_GE(r->y, 0);
        EXPECT_LE(r->x + r->width, 256);
        EXPECT_LE(r->y + r->height, 256);
        placed.push_back(*r);
    }
    ASSERT_GT(placed.size(), 40u);
    for (std::size_t i = 0; i < placed.size(); ++i) {
        for (std::size_t j = i + 1; j < placed.size(); ++j) {
            ASSERT_FALSE(placed[i].overlaps(placed[j])) << i << " vs " << j;
        }
    }
    // Reasonable density: skyline packing of random rects fills well over half the area.
    long area = 0;
    for (const auto& r : placed) area += static_cast<long>(r.width) * r.height;
    EXPECT_GT(area, 256L * 256L / 2);
    EXPECT_FALSE(packer.insert(257, 1).has_value());
    packer.reset();
    EXPECT_EQ(packer.insert(256, 256), (PixelRect{0, 0, 256, 256}));
}

TEST(GlyphAtlas, SubpixelPositions) {
    EXPECT_EQ(GlyphAtlas::subpixel_position(10.0f).x_px, 10);
    EXPECT_EQ(GlyphAtlas::subpixel_position(10.0f).bin, 0);
    EXPECT_EQ(GlyphAtlas::subpixel_position(10.3f).bin, 1);
    EXPECT_EQ(GlyphAtlas::subpixel_position(10.5f).bin, 2);
    EXPECT_EQ(GlyphAtlas::subpixel_position(10.9f).x_px, 11);  // rounds up to the next px
    EXPECT_EQ(GlyphAtlas::subpixel_position(10.9f).bin, 0);
    EXPECT_EQ(GlyphAtlas::subpixel_position(-0.25f).x_px, -1);
    EXPECT_EQ(GlyphAtlas::subpixel_position(-0.25f).bin, 3);
}

class AtlasTest : public ::testing::Test {
  protected:
    void SetUp() override {
        VELLUM_REQUIRE_DEJAVU();
        font_ = testing::load_or_fail(testing::dejavu("DejaVuSans.ttf"));
        ASSERT_TRUE(font_);
    }
    std::uint32_t glyph(char32_t c) const { return *font_->glyph_for(c); }
    FontPtr font_;
};

TEST_F(AtlasTest, RandomInsertsDoNotOverlapAndKeepPadding) {
    GlyphAtlas atlas(GlyphAtlasOptions{.page_width = 256, .page_height = 256, .max_pages = 8});
    std::mt19937 rng(99);
    std::uniform_int_distribution<int> letter('!', '~');
    std::uniform_real_distribution<float> size(6.0f, 40.0f);
    std::uniform_int_distribution<int> bin(0, 3);
    std::vector<AtlasGlyph> placed;
    int new_pages = 0;
    for (int i = 0; i < 300; ++i) {
        const AtlasResult r =
            atlas.insert(*font_, glyph(static_cast<char32_t>(letter(rng))), size(rng), bin(rng));
        ASSERT_NE(r.status, AtlasStatus::kFull);
        ASSERT_NE(r.status, AtlasStatus::kNoGlyph);
        if (r.status == AtlasStatus::kNewPage) ++new_pages;
        if (r.status == AtlasStatus::kCached || r.glyph->rect.is_empty()) continue;
        placed.push_back(*r.glyph);
    }
    EXPECT_GT(new_pages, 0) << "the test should fill at least one 256² page";
    EXPECT_EQ(atlas.page_count(), static_cast<std::size_t>(new_pages) + 1);
    for (std::size_t i = 0; i < placed.size(); ++i) {
        const AtlasPage& page = atlas.page(placed[i].page);
        const PixelRect padded = inflate(placed[i].rect, GlyphAtlas::kPadding);
        ASSERT_TRUE((PixelRect{0, 0, page.width, page.height}).contains(padded));
        for (std::size_t j = i + 1; j < placed.size(); ++j) {
            if (placed[i].page != placed[j].page) continue;
            // Padded rects are disjoint, so 1 px of padding around each glyph is its own.
            ASSERT_FALSE(padded.overlaps(inflate(placed[j].rect, GlyphAtlas::kPadding)))
                << i << " vs " << j;
        }
        // The padding ring stays transparent.
        for (int x = padded.x; x < padded.x + padded.width; ++x) {
            for (int y : {padded.y, padded.y + padded.height - 1}) {
                ASSERT_EQ(page.pixels[static_cast<std::size_t>(y * page.width + x)], 0);
            }
        }
        for (int y = padded.y; y < padded.y + padded.height; ++y) {
            for (int x : {padded.x, padded.x + padded.width - 1}) {
                ASSERT_EQ(page.pixels[static_cast<std::size_t>(y * page.width + x)], 0);
            }
        }
    }
}

TEST_F(AtlasTest, CachedLookupAndSubpixelBinsDiffer) {
    GlyphAtlas atlas;
    const std::uint32_t a = glyph(U'A');
    const AtlasResult first = atlas.insert(*font_, a, 24.0f, 0);
    ASSERT_EQ(first.status, AtlasStatus::kInserted);
    const AtlasResult again = atlas.insert(*font_, a, 24.0f, 0);
    EXPECT_EQ(again.status, AtlasStatus::kCached);
    EXPECT_EQ(again.glyph->rect, first.glyph->rect);
    ASSERT_TRUE(atlas.find(*font_, a, 24.0f, 0).has_value());
    EXPECT_FALSE(atlas.find(*font_, a, 24.0f, 2).has_value());
    EXPECT_FALSE(atlas.find(*font_, a, 25.0f, 0).has_value());

    const AtlasResult half = atlas.insert(*font_, a, 24.0f, 2);
    ASSERT_EQ(half.status, AtlasStatus::kInserted);
    // Shifted by half a px, the raster's coverage differs from bin 0's.
    const AtlasPage& page = atlas.page(0);
    auto column_sum = [&](const PixelRect& r, int col) {
        int s = 0;
        for (int y = r.y; y < r.y + r.height; ++y) {
            s += page.pixels[static_cast<std::size_t>(y * page.width + r.x + col)];
        }
        return s;
    };
    EXPECT_NE(column_sum(first.glyph->rect, 0), column_sum(half.glyph->rect, 0));
    // Total ink is (nearly) preserved by a shift: coverage is area.
    long ink0 = 0, ink2 = 0;
    for (int c = 0; c < first.glyph->rect.width; ++c) ink0 += column_sum(first.glyph->rect, c);
    for (int c = 0; c < half.glyph->rect.width; ++c) ink2 += column_sum(half.glyph->rect, c);
    EXPECT_NEAR(static_cast<double>(ink2), static_cast<double>(ink0),
                0.03 * static_cast<double>(ink0));  // AA rounding at the edges
    // An 'A' sits on the baseline: its bitmap bottom is at bearing_y + height ≈ 0.
    EXPECT_NEAR(first.glyph->bearing_y + first.glyph->rect.height, 0, 1);

    const AtlasResult space = atlas.insert(*font_, glyph(U' '), 24.0f, 0);
    EXPECT_EQ(space.status, AtlasStatus::kInserted);
    EXPECT_TRUE(space.glyph->rect.is_empty());
    EXPECT_EQ(atlas.insert(*font_, 999999u, 24.0f, 0).status, AtlasStatus::kNoGlyph);
}

TEST_F(AtlasTest, RasterBoxMatchesOutlineBounds) {
    // The atlas quad (pen + bearing, size of the rect) must cover the outline the Cairo and
    // path pipelines draw, so atlas text and outline text land on the same pixels.
    GlyphAtlas atlas;
    for (char32_t c : std::u32string(U"Og.|")) {
        for (int bin = 0; bin < GlyphAtlas::kSubpixelBins; ++bin) {
            const float size = 37.5f;
            const AtlasResult r = atlas.insert(*font_, glyph(c), size, bin);
            ASSERT_TRUE(r.glyph.has_value());
            const Rect ink = glyph_outline(*font_, glyph(c), size)->tight_bounds();
            const float shift = static_cast<float>(bin) / GlyphAtlas::kSubpixelBins;
            const AtlasGlyph& g = *r.glyph;
            // The raster box is the outline's box rounded out to whole px: within 1 px of it on
            // every side (and never inside it by more than FreeType's 26.6 rounding, 1/64 px).
            const float left = static_cast<float>(g.bearing_x);
            const float top = static_cast<float>(g.bearing_y);
            const float right = left + static_cast<float>(g.rect.width);
            const float bottom = top + static_cast<float>(g.rect.height);
            EXPECT_LE(left, ink.left + shift + 1.0f / 64) << char(c) << " bin " << bin;
            EXPECT_GT(left, ink.left + shift - 1.0f);
            EXPECT_LE(top, ink.top + 1.0f / 64) << char(c);
            EXPECT_GT(top, ink.top - 1.0f);
            EXPECT_GE(right, ink.right + shift - 1.0f / 64) << char(c);
            EXPECT_LT(right, ink.right + shift + 1.0f);
            EXPECT_GE(bottom, ink.bottom - 1.0f / 64) << char(c);
            EXPECT_LT(bottom, ink.bottom + 1.0f);
        }
    }
}

TEST_F(AtlasTest, SurvivesAtlasFull) {
    GlyphAtlas atlas(GlyphAtlasOptions{.page_width = 64, .page_height = 64, .max_pages = 2});
    std::vector<AtlasStatus> seen;
    char32_t c = 'A';
    AtlasResult r;
    int inserted = 0;
    for (; c <= 'Z'; ++c) {
        r = atlas.insert(*font_, glyph(c), 30.0f, 0);
        if (r.status == AtlasStatus::kFull) break;
        ++inserted;
        seen.push_back(r.status);
    }
    ASSERT_EQ(r.status, AtlasStatus::kFull) << "26 letters at 30 px cannot fit two 64² pages";
    EXPECT_FALSE(r.glyph.has_value());
    EXPECT_EQ(std::count(seen.begin(), seen.end(), AtlasStatus::kNewPage), 1);
    EXPECT_EQ(atlas.page_count(), 2u);
    EXPECT_EQ(atlas.glyph_count(), static_cast<std::size_t>(inserted));
    // The caller flushes, clears, and tries again.
    atlas.clear();
    EXPECT_EQ(atlas.page_count(), 1u);
    EXPECT_EQ(atlas.glyph_count(), 0u);
    r = atlas.insert(*font_, glyph(c), 30.0f, 0);
    EXPECT_EQ(r.status, AtlasStatus::kInserted);
    EXPECT_EQ(atlas.insert(*font_, glyph(U'W'), 200.0f, 0).status, AtlasStatus::kTooLarge);
}

TEST_F(AtlasTest, DirtyRectCoversInsertsSinceClear) {
    GlyphAtlas atlas(GlyphAtlasOptions{.page_width = 512, .page_height = 512, .max_pages = 1});
    EXPECT_EQ(atlas.page(0).dirty, (PixelRect{0, 0, 512, 512}));  // new page: upload it all
    atlas.clear_dirty(0);
    EXPECT_TRUE(atlas.page(0).dirty.is_empty());
    std::vector<PixelRect> rects;
    for (char32_t c : std::u32string(U"Hello")) {
        const AtlasResult r = atlas.insert(*font_, glyph(c), 20.0f, 1);
        if (r.status == AtlasStatus::kInserted) rects.push_back(r.glyph->rect);
    }
    ASSERT_EQ(rects.size(), 4u);  // the second 'l' is cached
    for (const auto& r : rects) EXPECT_TRUE(atlas.page(0).dirty.contains(r));
    atlas.clear_dirty(0);
    const AtlasResult w = atlas.insert(*font_, glyph(U'W'), 20.0f, 1);
    ASSERT_EQ(w.status, AtlasStatus::kInserted);
    const PixelRect dirty = atlas.page(0).dirty;
    EXPECT_TRUE(dirty.contains(w.glyph->rect));
    // Only the new glyph (and its padding) is dirty now.
    EXPECT_EQ(dirty, inflate(w.glyph->rect, GlyphAtlas::kPadding));
    for (const auto& r : rects) EXPECT_FALSE(dirty.overlaps(r));
}

}  // namespace
}  // namespace vellum::text
