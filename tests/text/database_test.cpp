// FontDatabase: CSS matching (family list, generics, weight, style), per-character fallback.

#include <gtest/gtest.h>

#include "text_test_util.h"
#include "vellum/text/font_database.h"
#include "vellum/text/shape.h"

namespace vellum::text {
namespace {

FaceInfo face(int weight, FontStyle style = FontStyle::kNormal) {
    FaceInfo f;
    f.family = "Test";
    f.weight = weight;
    f.style = style;
    return f;
}

int matched_weight(const std::vector<FaceInfo>& faces, int weight) {
    auto i = match_style_and_weight(faces, weight, FontStyle::kNormal);
    return i ? faces[*i].weight : -1;
}

// CSS Fonts 4 §5.2 step 4 examples.
TEST(MatchStyleAndWeight, NearestWeightTheCssWay) {
    const std::vector<FaceInfo> faces = {face(100), face(300), face(400), face(700), face(900)};
    EXPECT_EQ(matched_weight(faces, 400), 400);
    EXPECT_EQ(matched_weight(faces, 500), 400);  // 400..500: up to 500, then down
    EXPECT_EQ(matched_weight(faces, 600), 700);  // > 500: up first
    EXPECT_EQ(matched_weight(faces, 800), 900);
    EXPECT_EQ(matched_weight(faces, 950), 900);  // nothing above: then down
    EXPECT_EQ(matched_weight(faces, 200), 100);  // < 400: down first
    EXPECT_EQ(matched_weight(faces, 50), 100);   // nothing below: then up
    const std::vector<FaceInfo> no_400 = {face(300), face(500), face(600)};
    EXPECT_EQ(matched_weight(no_400, 400), 500);  // 400 looks at 500 before going down
    const std::vector<FaceInfo> gap = {face(300), face(600)};
    EXPECT_EQ(matched_weight(gap, 450), 300);  // below before above 500
    EXPECT_FALSE(match_style_and_weight({}, 400, FontStyle::kNormal).has_value());
}

TEST(MatchStyleAndWeight, StyleBeforeWeight) {
    const std::vector<FaceInfo> faces = {face(400), face(700, FontStyle::kOblique),
                                         face(400, FontStyle::kItalic)};
    auto pick = [&](FontStyle s, int w) { return *match_style_and_weight(faces, w, s); };
    EXPECT_EQ(pick(FontStyle::kItalic, 700), 2u);  // italic face even at the wrong weight
    EXPECT_EQ(pick(FontStyle::kOblique, 400), 1u);
    EXPECT_EQ(pick(FontStyle::kNormal, 700), 0u);
    const std::vector<FaceInfo> only_oblique = {face(400), face(400, FontStyle::kOblique)};
    EXPECT_EQ(*match_style_and_weight(only_oblique, 400, FontStyle::kItalic), 1u);
}

class DatabaseTest : public ::testing::Test {
  protected:
    void SetUp() override {
        VELLUM_REQUIRE_DEJAVU();
        auto added = db_.add_font_dir(testing::kDejaVuDir);
        ASSERT_TRUE(added.ok()) << added.error().message;
        ASSERT_GE(*added, 6);
    }
    FontDatabase db_{FontDatabaseOptions{.skip_system_fonts = true}};
};

TEST_F(DatabaseTest, SkipsSystemFontsAndRepeatsSafely) {
    for (const FaceInfo& f : db_.faces()) EXPECT_FALSE(f.system);
    const std::size_t n = db_.faces().size();
    auto again = db_.add_font_dir(testing::kDejaVuDir);
    ASSERT_TRUE(again.ok());
    EXPECT_EQ(*again, 0);
    EXPECT_EQ(db_.faces().size(), n);
    EXPECT_FALSE(db_.add_font_dir("/nonexistent/fonts").ok());
}

TEST_F(DatabaseTest, FamilyListFallsThroughToAvailableFamily) {
    FontQuery q;
    q.families = {"No Such Font", "'DejaVu Serif'", "DejaVu Sans"};
    FontPtr f = db_.match(q);
    ASSERT_TRUE(f);
    EXPECT_EQ(f->family(), "DejaVu Serif");
    q.families = {"No Such Font"};
    f = db_.match(q);
    ASSERT_TRUE(f);
    EXPECT_EQ(f->family(), db_.default_family());
    db_.set_default_family("DejaVu Sans Mono");
    EXPECT_EQ(db_.match(q)->family(), "DejaVu Sans Mono");
}

TEST_F(DatabaseTest, GenericFamiliesMap) {
    FontQuery q;
    q.families = {"monospace"};
    EXPECT_EQ(db_.match(q)->family(), "DejaVu Sans Mono");
    q.families = {"Serif"};  // case-insensitive
    EXPECT_EQ(db_.match(q)->family(), "DejaVu Serif");
    db_.set_generic_family(GenericFamily::kCursive, "DejaVu Serif");
    q.families = {"cursive"};
    EXPECT_EQ(db_.match(q)->family(), "DejaVu Serif");
    EXPECT_EQ(parse_generic_family(" fantasy "), GenericFamily::kFantasy);
    EXPECT_FALSE(parse_generic_family("sans").has_value());
}

TEST_F(DatabaseTest, WeightAndStyleMatching) {
    FontQuery q;
    q.families = {"DejaVu Sans"};
    q.weight = 700;
    EXPECT_EQ(db_.match(q)->weight(), 700);
    q.weight = 600;  // > 500: the next heavier face
    EXPECT_EQ(db_.match(q)->weight(), 700);
    q.weight = 500;  // 400..500: down to Book
    EXPECT_EQ(db_.match(q)->weight(), 400);
    q.weight = 400;
    q.style = FontStyle::kItalic;  // DejaVu Sans has Oblique only: italic falls back to it
    FontPtr f = db_.match(q);
    EXPECT_EQ(f->style(), FontStyle::kOblique);
    EXPECT_EQ(f->weight(), 400);
}

TEST_F(DatabaseTest, NotoWeightsFromCorpus) {
    VELLUM_REQUIRE_CORPUS();
    ASSERT_TRUE(db_.add_font_dir(testing::kCorpusFontsDir).ok());
    FontQuery q;
    q.families = {"Noto Sans"};
    q.weight = 700;
    FontPtr bold = db_.match(q);
    ASSERT_TRUE(bold);
    EXPECT_EQ(bold->path().filename(), "NotoSans-Bold.ttf");
    q.weight = 400;
    EXPECT_EQ(db_.match(q)->path().filename(), "NotoSans-Regular.ttf");
    q.weight = 800;
    EXPECT_EQ(db_.match(q)->path().filename(), "NotoSans-Black.ttf");
    q.weight = 200;
    EXPECT_EQ(db_.match(q)->path().filename(), "NotoSans-Thin.ttf");
}

TEST_F(DatabaseTest, PerCharacterFallback) {
    FontQuery q;
    q.families = {"DejaVu Sans Mono"};
    auto chain = db_.fallback_chain(q);
    ASSERT_FALSE(chain.empty());
    const FontPtr mono = chain.front();
    // The first codepoint the monospace face lacks but another DejaVu face has.
    char32_t missing = 0;
    FontPtr other;
    for (char32_t cp = 0xA0; cp < 0x3000 && !other; ++cp) {
        if (mono->has_glyph(cp)) continue;
        other = db_.font_for_char(q, cp);
        if (other) missing = cp;
    }
    ASSERT_TRUE(other) << "every DejaVu face covers the same characters?";
    EXPECT_NE(other, mono);
    EXPECT_TRUE(other->has_glyph(missing));

    // Shaping "a<missing>b" puts the middle glyph in the other font, the rest in mono.
    std::string text = "a";
    // UTF-8 encode (missing < U+3000, so at most 3 bytes).
    if (missing < 0x800) {
        text += static_cast<char>(0xC0 | (missing >> 6));
    } else {
        text += static_cast<char>(0xE0 | (missing >> 12));
        text += static_cast<char>(0x80 | ((missing >> 6) & 0x3F));
    }
    text += static_cast<char>(0x80 | (missing & 0x3F));
    text += "b";
    const GlyphRun run = shape(db_, q, text);
    ASSERT_EQ(run.glyphs.size(), 3u);
    EXPECT_EQ(run.fonts[run.glyphs[0].font], mono);
    EXPECT_EQ(run.fonts[run.glyphs[1].font], other);
    EXPECT_NE(run.glyphs[1].glyph_id, 0u);
    EXPECT_EQ(run.fonts[run.glyphs[2].font], mono);
}

TEST_F(DatabaseTest, CharacterNoFontHasIsNotdefInFirstFont) {
    FontQuery q;
    q.families = {"DejaVu Sans"};
    const GlyphRun run = shape(db_, q, "\U0010FFFD");  // private use: nothing has it
    ASSERT_EQ(run.glyphs.size(), 1u);
    EXPECT_EQ(run.glyphs[0].glyph_id, 0u);
    EXPECT_EQ(run.glyphs[0].font, 0u);
    EXPECT_EQ(db_.font_for_char(q, 0x10FFFD), nullptr);
}

TEST_F(DatabaseTest, ControlsNeverTriggerFallback) {
    FontQuery q;
    q.families = {"DejaVu Serif"};
    const GlyphRun run = shape(db_, q, "\na\tb\u200b");  // LF, TAB, ZERO WIDTH SPACE
    ASSERT_EQ(run.glyphs.size(), 5u);
    EXPECT_EQ(run.fonts.size(), 1u);
    for (const ShapedGlyph& g : run.glyphs) EXPECT_EQ(g.font, 0u);
}

TEST_F(DatabaseTest, MalformedUtf8ThroughDatabase) {
    FontQuery q;
    q.families = {"DejaVu Serif"};
    const GlyphRun run = shape(db_, q, std::string("x\xC3y\xF8", 4));
    ASSERT_EQ(run.glyphs.size(), 4u);
    EXPECT_EQ(run.glyphs[1].cluster, 1u);
    EXPECT_EQ(run.glyphs[3].cluster, 3u);
}

TEST(Database, EmptyDatabaseMatchesNothing) {
    FontDatabase db(FontDatabaseOptions{.skip_system_fonts = true});
    EXPECT_EQ(db.match({}), nullptr);
    EXPECT_TRUE(db.fallback_chain({}).empty());
    EXPECT_TRUE(shape(db, {}, "abc").glyphs.empty());
}

TEST(Database, SystemFontsThroughFontconfig) {
    VELLUM_REQUIRE_DEJAVU();  // CI installs fonts-dejavu-core, so fontconfig knows DejaVu
    FontDatabase db;
    if (db.faces().empty()) GTEST_SKIP() << "fontconfig lists no fonts";
    bool any_system = false;
    for (const FaceInfo& f : db.faces()) any_system = any_system || f.system;
    EXPECT_TRUE(any_system);
    for (auto g : {GenericFamily::kSerif, GenericFamily::kSansSerif, GenericFamily::kMonospace}) {
        EXPECT_FALSE(db.generic_family(g).empty());
    }
    FontQuery q;
    q.families = {"DejaVu Sans"};
    q.weight = 700;
    FontPtr bold = db.match(q);
    ASSERT_TRUE(bold);
    EXPECT_EQ(bold->family(), "DejaVu Sans");
    EXPECT_EQ(bold->weight(), 700);
    // Added faces come before system ones.
    ASSERT_TRUE(db.add_font_file(testing::dejavu("DejaVuSerif.ttf")).ok());
    EXPECT_FALSE(db.faces().front().system);
}

TEST(Database, SystemFontsListedLateStillComeAfterAddedOnesAndKeepSetMappings) {
    // System faces are listed on first query, after these calls: the mapping set before must
    // survive fontconfig's answers, and faces added before must stay first.
    VELLUM_REQUIRE_DEJAVU();
    FontDatabase db;
    db.set_generic_family(GenericFamily::kMonospace, "No Such Family");
    db.set_default_family("DejaVu Serif");
    ASSERT_TRUE(db.add_font_file(testing::dejavu("DejaVuSerif.ttf")).ok());
    if (db.faces().size() <= 1) GTEST_SKIP() << "fontconfig lists no fonts";
    EXPECT_FALSE(db.faces().front().system);
    EXPECT_TRUE(db.faces().back().system);
    EXPECT_EQ(db.generic_family(GenericFamily::kMonospace), "No Such Family");
    EXPECT_EQ(db.default_family(), "DejaVu Serif");
    // The mappings not set are fontconfig's (or the DejaVu defaults): never empty.
    EXPECT_FALSE(db.generic_family(GenericFamily::kSerif).empty());
}

}  // namespace
}  // namespace vellum::text
