// Glyph outlines: contours, bounds against FreeType's own unscaled metrics, linearity, CFF.

#include <gtest/gtest.h>

#include <ft2build.h>
#include FT_FREETYPE_H

#include "font_impl.h"
#include "text_test_util.h"
#include "vellum/text/outline.h"

namespace vellum::text {
namespace {

using testing::dejavu;

int count_verbs(const Path& p, Verb verb) {
    int n = 0;
    for (Verb v : p.verbs()) n += v == verb ? 1 : 0;
    return n;
}

// The glyph's ink box from FreeType's metrics in font units (FT_LOAD_NO_SCALE), y flipped.
Rect freetype_box_px(const Font& font, std::uint32_t glyph, float size_px) {
    const auto lock = font.lock_native_face();
    FT_Face face = font.impl().face.get();
    EXPECT_EQ(FT_Load_Glyph(face, glyph, FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING), 0);
    const FT_Glyph_Metrics& m = face->glyph->metrics;
    const float s = size_px / static_cast<float>(font.units_per_em());
    return Rect::from_ltrb(static_cast<float>(m.horiBearingX) * s,
                           -static_cast<float>(m.horiBearingY) * s,
                           static_cast<float>(m.horiBearingX + m.width) * s,
                           static_cast<float>(m.height - m.horiBearingY) * s);
}

TEST(Outline, LetterOHasTwoClosedContoursAndTightBounds) {
    VELLUM_REQUIRE_DEJAVU();
    FontPtr sans = testing::load_or_fail(dejavu("DejaVuSans.ttf"));
    ASSERT_TRUE(sans);
    const std::uint32_t o = *sans->glyph_for(U'O');
    const float size = 100.0f;
    auto path = glyph_outline(*sans, o, size);
    ASSERT_TRUE(path.has_value());
    EXPECT_EQ(count_verbs(*path, Verb::kMove), 2);
    EXPECT_EQ(count_verbs(*path, Verb::kClose), 2);
    EXPECT_GT(count_verbs(*path, Verb::kQuad), 4);  // TrueType curves arrive as quads
    EXPECT_EQ(count_verbs(*path, Verb::kCubic), 0);

    const Rect tight = path->tight_bounds();
    const Rect ft = freetype_box_px(*sans, o, size);
    // FreeType's box is the control-point box of on-curve-extrema outlines (TrueType fonts put
    // points at extrema), so they agree to float rounding; 0.01 px allows for that.
    EXPECT_NEAR(tight.left, ft.left, 0.01f);
    EXPECT_NEAR(tight.right, ft.right, 0.01f);
    EXPECT_NEAR(tight.top, ft.top, 0.01f);
    EXPECT_NEAR(tight.bottom, ft.bottom, 0.01f);
    // y down: the O sits above the baseline, so its top is negative and its bottom near 0.
    EXPECT_LT(tight.top, -60.0f);
    EXPECT_NEAR(tight.bottom, 0.0f, 3.0f);  // overshoot below the baseline is ~1.5 % em
    // Inside the font's bbox (head table, y up → flip).
    const Rect font_box = sans->bbox_font_units();
    const float s = size / static_cast<float>(sans->units_per_em());
    EXPECT_GE(tight.left, font_box.left * s - 1e-3f);
    EXPECT_LE(tight.right, font_box.right * s + 1e-3f);
    EXPECT_GE(tight.top, -font_box.bottom * s - 1e-3f);
    EXPECT_LE(tight.bottom, -font_box.top * s + 1e-3f);
}

TEST(Outline, ScalesLinearly) {
    VELLUM_REQUIRE_DEJAVU();
    FontPtr sans = testing::load_or_fail(dejavu("DejaVuSans.ttf"));
    ASSERT_TRUE(sans);
    const std::uint32_t g = *sans->glyph_for(U'g');
    auto a = glyph_outline(*sans, g, 10.0f);
    auto b = glyph_outline(*sans, g, 30.0f);
    ASSERT_TRUE(a && b);
    ASSERT_EQ(a->points().size(), b->points().size());
    for (std::size_t i = 0; i < a->points().size(); ++i) {
        EXPECT_NEAR(b->points()[i].x, 3.0f * a->points()[i].x, 1e-3f);
        EXPECT_NEAR(b->points()[i].y, 3.0f * a->points()[i].y, 1e-3f);
    }
}

TEST(Outline, EmptyAndInvalidGlyphs) {
    VELLUM_REQUIRE_DEJAVU();
    FontPtr sans = testing::load_or_fail(dejavu("DejaVuSans.ttf"));
    ASSERT_TRUE(sans);
    EXPECT_FALSE(glyph_outline(*sans, *sans->glyph_for(U' '), 16.0f).has_value());
    EXPECT_FALSE(glyph_outline(*sans, 999999u, 16.0f).has_value());
    EXPECT_FALSE(glyph_outline(*sans, *sans->glyph_for(U'O'), 0.0f).has_value());
}

TEST(Outline, RunOutlinePlacesGlyphs) {
    VELLUM_REQUIRE_DEJAVU();
    FontPtr sans = testing::load_or_fail(dejavu("DejaVuSans.ttf"));
    ASSERT_TRUE(sans);
    ShapeOptions opts;
    opts.size_px = 50.0f;
    const GlyphRun run = shape(sans, "OO", opts);
    auto both = run_outline(run, {10.0f, 100.0f});
    auto one = glyph_outline(*sans, run.glyphs[0].glyph_id, 50.0f);
    ASSERT_TRUE(both && one);
    EXPECT_EQ(count_verbs(*both, Verb::kMove), 4);
    const Rect b = both->tight_bounds(), o = one->tight_bounds();
    EXPECT_NEAR(b.left, o.left + 10.0f, 1e-3f);
    EXPECT_NEAR(b.top, o.top + 100.0f, 1e-3f);
    EXPECT_NEAR(b.right, o.right + 10.0f + run.glyphs[0].advance.x, 1e-3f);
}

TEST(Outline, CffGlyphsAreCubics) {
    VELLUM_REQUIRE_CORPUS();
    FontPtr cff = testing::load_or_fail(testing::corpus("CFF-and-SBIX.otf"));
    ASSERT_TRUE(cff);
    // Find any glyph with an outline: the corpus font is a subset.
    std::optional<Path> path;
    for (std::uint32_t g = 1; g < static_cast<std::uint32_t>(cff->glyph_count()) && !path; ++g) {
        path = glyph_outline(*cff, g, 64.0f);
    }
    ASSERT_TRUE(path.has_value());
    EXPECT_EQ(count_verbs(*path, Verb::kQuad), 0);
    EXPECT_GT(count_verbs(*path, Verb::kCubic) + count_verbs(*path, Verb::kLine), 0);
}

}  // namespace
}  // namespace vellum::text
