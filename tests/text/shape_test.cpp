// Shaping: kerning, ligatures, clusters, spacing, features, malformed UTF-8.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <thread>

#include "text_test_util.h"
#include "vellum/text/outline.h"
#include "vellum/text/shape.h"

namespace vellum::text {
namespace {

using testing::dejavu;

class ShapeTest : public ::testing::Test {
  protected:
    void SetUp() override {
        VELLUM_REQUIRE_DEJAVU();
        sans_ = testing::load_or_fail(dejavu("DejaVuSans.ttf"));
        ASSERT_TRUE(sans_);
    }
    FontPtr sans_;
};

TEST_F(ShapeTest, KerningTightensAV) {
    ShapeOptions kern;
    kern.size_px = 100.0f;
    ShapeOptions no_kern = kern;
    no_kern.kerning = false;

    const GlyphRun with = shape(sans_, "AV", kern);
    const GlyphRun without = shape(sans_, "AV", no_kern);
    ASSERT_EQ(with.glyphs.size(), 2u);
    ASSERT_EQ(without.glyphs.size(), 2u);
    const float a_advance = sans_->advance_px(*sans_->glyph_for(U'A'), 100.0f);
    // The pen position of V is A's (kerned) advance.
    const float v_pen_kerned = with.positions()[1].x;
    const float v_pen_plain = without.positions()[1].x;
    EXPECT_LT(v_pen_kerned, a_advance - 1.0f);  // DejaVu kerns AV by ~0.07 em; 1 px is safe
    EXPECT_NEAR(v_pen_plain, a_advance, 1e-3f);
    // Turning "kern" off through the general feature list does the same.
    ShapeOptions feature_off = kern;
    feature_off.features.push_back({"kern", 0});
    EXPECT_NEAR(shape(sans_, "AV", feature_off).positions()[1].x, a_advance, 1e-3f);
}

TEST_F(ShapeTest, LegacyKernTableWhenThereIsNoGpos) {
    // DejaVu Sans has both GPOS and a legacy `kern` table. Renaming GPOS to "GPOT" in the
    // table directory (keeps it sorted) hides it, so HarfBuzz must fall back to `kern`.
    std::ifstream in(dejavu("DejaVuSans.ttf"), std::ios::binary);
    std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in),
                                    std::istreambuf_iterator<char>()};
    ASSERT_GT(bytes.size(), 12u);
    const std::size_t tables = (std::size_t{bytes[4]} << 8) | bytes[5];
    bool renamed = false, has_kern = false;
    for (std::size_t t = 0; t < tables; ++t) {
        std::uint8_t* tag = bytes.data() + 12 + 16 * t;
        if (std::equal(tag, tag + 4, "GPOS")) {
            tag[3] = 'T';
            renamed = true;
        }
        has_kern = has_kern || std::equal(tag, tag + 4, "kern");
    }
    ASSERT_TRUE(renamed && has_kern);
    auto legacy = Font::from_memory(bytes);
    ASSERT_TRUE(legacy.ok()) << legacy.error().message;
    ShapeOptions kern;
    kern.size_px = 100.0f;
    ShapeOptions no_kern = kern;
    no_kern.kerning = false;
    const float a_advance = (*legacy)->advance_px(*(*legacy)->glyph_for(U'A'), 100.0f);
    EXPECT_LT(shape(*legacy, "AV", kern).positions()[1].x, a_advance - 1.0f);
    EXPECT_NEAR(shape(*legacy, "AV", no_kern).positions()[1].x, a_advance, 1e-3f);
}

TEST_F(ShapeTest, FiLigature) {
    const auto fi = sans_->glyph_for(0xFB01);
    if (!fi) GTEST_SKIP() << "DejaVu Sans has no fi ligature glyph";
    const GlyphRun lig = shape(sans_, "fi");
    ASSERT_EQ(lig.glyphs.size(), 1u) << "DejaVu Sans maps f+i to its fi ligature via liga";
    EXPECT_EQ(lig.glyphs[0].cluster, 0u);

    ShapeOptions off;
    off.ligatures = false;
    EXPECT_EQ(shape(sans_, "fi", off).glyphs.size(), 2u);
    ShapeOptions spaced;
    spaced.letter_spacing_px = 2.0f;  // CSS: no optional ligatures with letter-spacing
    EXPECT_EQ(shape(sans_, "fi", spaced).glyphs.size(), 2u);
}

TEST_F(ShapeTest, CombiningMarkSharesCluster) {
    // "e" + U+0301 COMBINING ACUTE ACCENT; the mark's UTF-8 starts at byte 1.
    const GlyphRun run = shape(sans_, "xe\u0301y");
    ASSERT_GE(run.glyphs.size(), 3u);
    // Every glyph of the e-acute cluster carries byte offset 1; no glyph starts at byte 2
    // (the mark's own offset), so both codepoints map to one cluster.
    int in_cluster = 0;
    for (const ShapedGlyph& g : run.glyphs) {
        EXPECT_NE(g.cluster, 2u);
        if (g.cluster == 1u) ++in_cluster;
    }
    EXPECT_GE(in_cluster, 1);
    EXPECT_EQ(run.glyphs.front().cluster, 0u);
    EXPECT_EQ(run.glyphs.back().cluster, 4u);  // 'y' after x(1) e(1) U+0301(2)
}

TEST_F(ShapeTest, ClustersAreUtf8ByteOffsets) {
    const GlyphRun run = shape(sans_, "a\u00e9\u20acb");  // 1 + 2 + 3 + 1 bytes
    ASSERT_EQ(run.glyphs.size(), 4u);
    EXPECT_EQ(run.glyphs[0].cluster, 0u);
    EXPECT_EQ(run.glyphs[1].cluster, 1u);
    EXPECT_EQ(run.glyphs[2].cluster, 3u);
    EXPECT_EQ(run.glyphs[3].cluster, 6u);
}

TEST_F(ShapeTest, MalformedUtf8BecomesReplacementChars) {
    // A stray continuation byte, a truncated 3-byte sequence, an overlong, a surrogate, and a
    // truncated sequence at the very end.
    const std::string bad =
        std::string("a\x80") + "b\xE2\x82" + "c\xC0\xAF" + "\xED\xA0\x80" + "d\xF0\x9F";
    const GlyphRun run = shape(sans_, bad);
    ASSERT_FALSE(run.glyphs.empty());
    const auto replacement = sans_->glyph_for(0xFFFD);
    std::size_t replacements = 0;
    for (const ShapedGlyph& g : run.glyphs) {
        EXPECT_LT(g.cluster, bad.size());
        if (replacement && g.glyph_id == *replacement) ++replacements;
    }
    if (replacement) {
        // Maximal subparts: \x80 | \xE2\x82 | \xC0 | \xAF | \xED | \xA0 | \x80 | \xF0\x9F.
        EXPECT_EQ(replacements, 8u);
    }
    EXPECT_TRUE(shape(sans_, std::string("\xFF\xFE\xFD", 3)).glyphs.size() == 3u);
    EXPECT_TRUE(shape(sans_, std::string(1, '\0')).glyphs.size() == 1u);
}

TEST_F(ShapeTest, LetterAndWordSpacing) {
    ShapeOptions base;
    base.size_px = 20.0f;
    ShapeOptions letter = base;
    letter.letter_spacing_px = 3.0f;
    ShapeOptions word = base;
    word.word_spacing_px = 5.0f;
    const std::string text = "ab cd";
    const float w0 = shape(sans_, text, base).total_advance().x;
    EXPECT_NEAR(shape(sans_, text, letter).total_advance().x, w0 + 5 * 3.0f, 1e-3f);
    EXPECT_NEAR(shape(sans_, text, word).total_advance().x, w0 + 5.0f, 1e-3f);
}

TEST_F(ShapeTest, SizeScalesLinearlyAndDegenerateInputIsEmpty) {
    ShapeOptions small, big;
    small.size_px = 10.0f;
    big.size_px = 40.0f;
    const float w10 = shape(sans_, "Hello, world", small).total_advance().x;
    const float w40 = shape(sans_, "Hello, world", big).total_advance().x;
    EXPECT_NEAR(w40, 4.0f * w10, 1e-3f);  // unhinted: exactly linear up to float rounding

    ShapeOptions zero;
    zero.size_px = 0.0f;
    EXPECT_TRUE(shape(sans_, "abc", zero).glyphs.empty());
    EXPECT_TRUE(shape(sans_, "").glyphs.empty());
    EXPECT_TRUE(shape(FontPtr{}, "abc").glyphs.empty());
}

TEST_F(ShapeTest, RightToLeftRunIsReversed) {
    // Hebrew alef, bet, gimel: HarfBuzz returns RTL glyphs in visual order, so the clusters
    // (byte offsets 0, 2, 4) come out descending.
    const GlyphRun run = shape(sans_, "\u05d0\u05d1\u05d2");
    ASSERT_EQ(run.glyphs.size(), 3u);
    if (!sans_->has_glyph(0x05d0)) GTEST_SKIP() << "no Hebrew in this DejaVu Sans";
    EXPECT_EQ(run.glyphs[0].cluster, 4u);
    EXPECT_EQ(run.glyphs[2].cluster, 0u);
}

TEST_F(ShapeTest, OneFontFromSeveralThreads) {
    // Fonts are shared immutable assets: shaping (lock-free HarfBuzz) and outlines (FreeType
    // under the font's lock) may run concurrently. Under TSan this catches a missing lock.
    const GlyphRun reference = shape(sans_, "Thread-safe shaping");
    std::vector<std::thread> threads;
    std::vector<int> ok(4, 0);
    for (int t = 0; t < 4; ++t) {
        threads.emplace_back([&, t] {
            bool same = true;
            for (int i = 0; i < 20; ++i) {
                const GlyphRun run = shape(sans_, "Thread-safe shaping");
                same = same && run.glyphs.size() == reference.glyphs.size() &&
                       run.glyphs.back().glyph_id == reference.glyphs.back().glyph_id;
                same = same &&
                       glyph_outline(*sans_, run.glyphs[0].glyph_id, static_cast<float>(10 + t))
                           .has_value();
            }
            ok[static_cast<std::size_t>(t)] = same ? 1 : 0;
        });
    }
    for (auto& th : threads) th.join();
    for (int v : ok) EXPECT_EQ(v, 1);
}

}  // namespace
}  // namespace vellum::text
