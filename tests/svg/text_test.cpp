// <text> as glyph outlines (issue #5): placement, text-anchor, letter-spacing, x/dx lists,
// xml:space, tspan style runs, and the missing-font diagnostics. Fonts: DejaVu Sans from
// fonts-dejavu-core, through a FontDatabase without system fonts (reproducible).

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "vellum/svg/svg.h"
#include "vellum/text/font_database.h"

namespace vellum {
namespace {

const std::filesystem::path kDejaVuDir = "/usr/share/fonts/truetype/dejavu";

#define REQUIRE_DEJAVU()                                                        \
    do {                                                                        \
        if (!std::filesystem::exists(kDejaVuDir / "DejaVuSans.ttf"))            \
            GTEST_SKIP() << "DejaVu fonts missing (install fonts-dejavu-core)"; \
    } while (0)

text::FontDatabase dejavu_database() {
    text::FontDatabase db(text::FontDatabaseOptions{.skip_system_fonts = true});
    EXPECT_TRUE(db.add_font_dir(kDejaVuDir).ok());
    db.set_default_family("DejaVu Sans");
    return db;
}

struct PlacedShape {
    const Shape* shape;
    Rect bounds;  // In document coordinates.
};

void collect(const Group& g, const Transform& to_doc, std::vector<PlacedShape>& out) {
    const Transform t = to_doc * g.transform;
    for (const Node& n : g.children) {
        if (const Group* cg = std::get_if<Group>(&n.item)) {
            collect(*cg, t, out);
        } else if (const Shape* s = std::get_if<Shape>(&n.item)) {
            out.push_back({s, t.map_rect(s->path->tight_bounds())});
        }
    }
}

struct Parsed {
    std::vector<PlacedShape> shapes;
    std::vector<Diagnostic> diagnostics;
    SvgDocument doc;  // Owns the shapes.
    Rect bounds = Rect::empty();
};

Parsed parse(const std::string& body, text::FontDatabase* fonts) {
    SvgOptions options;
    options.fonts = fonts;
    Result<SvgDocument> doc = parse_svg(
        "<svg xmlns='http://www.w3.org/2000/svg' width='200' height='100' "
        "font-family='DejaVu Sans' font-size='20'>" +
            body + "</svg>",
        options);
    Parsed p;
    EXPECT_TRUE(doc.ok());
    if (!doc.ok()) return p;
    p.doc = std::move(doc.value());
    collect(p.doc.scene.root, Transform(), p.shapes);
    p.diagnostics = p.doc.diagnostics;
    for (const PlacedShape& s : p.shapes) p.bounds = p.bounds.joined(s.bounds);
    return p;
}

// DejaVu Sans at 20 px: cap height 0.729 em = 14.6 px; "Hello" advances
// (0.752 + 0.615 + 0.278 + 0.278 + 0.612) em = 50.7 px. Ink bounds sit inside the advances
// by the side bearings (about 2 px at each end), hence the 3 px slack below.
constexpr float kSlackPx = 3.0f;

TEST(SvgText, ProducesOutlinesNearTheExpectedBounds) {
    REQUIRE_DEJAVU();
    text::FontDatabase db = dejavu_database();
    const Parsed p = parse("<text x='10' y='50'>Hello</text>", &db);
    ASSERT_EQ(p.shapes.size(), 1u);
    ASSERT_TRUE(p.shapes[0].shape->fill.has_value());
    EXPECT_FALSE(p.shapes[0].shape->path->empty());
    const Rect b = p.bounds;
    EXPECT_NEAR(b.left, 10.0f, kSlackPx);
    EXPECT_NEAR(b.right, 10.0f + 50.7f, kSlackPx);
    EXPECT_NEAR(b.top, 50.0f - 14.6f, kSlackPx);  // 'H' and 'l' reach the cap/ascender.
    EXPECT_NEAR(b.bottom, 50.0f, 0.5f);           // No descenders: the baseline.
}

TEST(SvgText, TextAnchorMiddleCentresTheChunk) {
    REQUIRE_DEJAVU();
    text::FontDatabase db = dejavu_database();
    const Parsed p = parse("<text x='100' y='50' text-anchor='middle'>Hello</text>", &db);
    ASSERT_FALSE(p.bounds.is_empty());
    // Centred on the advances; the ink is symmetric within a px for "Hello".
    EXPECT_NEAR((p.bounds.left + p.bounds.right) / 2.0f, 100.0f, 1.5f);
    const Parsed end = parse("<text x='100' y='50' text-anchor='end'>Hello</text>", &db);
    EXPECT_NEAR(end.bounds.right, 100.0f, kSlackPx);
}

TEST(SvgText, LetterSpacingWidensByTheGaps) {
    REQUIRE_DEJAVU();
    text::FontDatabase db = dejavu_database();
    const Parsed base = parse("<text x='10' y='50'>Hello</text>", &db);
    const Parsed spaced = parse("<text x='10' y='50' letter-spacing='5'>Hello</text>", &db);
    // Four gaps between five letters' ink; float outline maths only, so 0.01 px.
    EXPECT_NEAR(spaced.bounds.width() - base.bounds.width(), 20.0f, 0.01f);
}

TEST(SvgText, XAndDxListsMoveCharacters) {
    REQUIRE_DEJAVU();
    text::FontDatabase db = dejavu_database();
    const Parsed abs = parse("<text x='10 150' y='50'>AB</text>", &db);
    // Each absolute x starts a chunk: one shape each, B at 150.
    ASSERT_EQ(abs.shapes.size(), 2u);
    EXPECT_NEAR(abs.shapes[1].bounds.left, 150.0f, kSlackPx);
    EXPECT_LT(abs.shapes[0].bounds.right, 30.0f);
    const Parsed base = parse("<text x='10' y='50'>AB</text>", &db);
    const Parsed rel = parse("<text x='10' y='50' dx='0 30' dy='0 -10'>AB</text>", &db);
    // Outline maths only: the shift is exact to float rounding.
    EXPECT_NEAR(rel.bounds.right - base.bounds.right, 30.0f, 0.01f);
    EXPECT_NEAR(rel.bounds.top - base.bounds.top, -10.0f, 0.01f);
}

TEST(SvgText, DefaultXmlSpaceCollapsesAndTrims) {
    REQUIRE_DEJAVU();
    text::FontDatabase db = dejavu_database();
    const Parsed plain = parse("<text x='10' y='50'>A B</text>", &db);
    const Parsed messy = parse("<text x='10' y='50'>\n   A \t\n   B   </text>", &db);
    EXPECT_EQ(messy.bounds, plain.bounds);
    const Parsed kept = parse("<text x='10' y='50' xml:space='preserve'>A   B</text>", &db);
    EXPECT_GT(kept.bounds.width(), plain.bounds.width() + 10.0f);  // Two more spaces (12.7 px).
}

TEST(SvgText, TspanStyleRunsBecomeShapes) {
    REQUIRE_DEJAVU();
    text::FontDatabase db = dejavu_database();
    const Parsed p = parse(
        "<text x='10' y='50' fill='blue'>Ab<tspan fill='red' stroke='green'>cd</tspan></text>",
        &db);
    ASSERT_EQ(p.shapes.size(), 2u);
    EXPECT_FALSE(p.shapes[0].shape->stroke.has_value());
    ASSERT_TRUE(p.shapes[1].shape->stroke.has_value());
    EXPECT_LT(p.shapes[0].bounds.left, p.shapes[1].bounds.left);
    const Parsed hidden =
        parse("<text x='10' y='50'>Ab<tspan display='none'>cd</tspan></text>", &db);
    EXPECT_EQ(hidden.shapes.size(), 1u);
}

TEST(SvgText, TransformAndBoldApply) {
    REQUIRE_DEJAVU();
    text::FontDatabase db = dejavu_database();
    const Parsed base = parse("<text x='10' y='50'>Hello</text>", &db);
    const Parsed moved = parse("<text x='10' y='50' transform='translate(5 7)'>Hello</text>", &db);
    EXPECT_NEAR(moved.bounds.left - base.bounds.left, 5.0f, 0.01f);
    EXPECT_NEAR(moved.bounds.top - base.bounds.top, 7.0f, 0.01f);
    // DejaVu Sans Bold is wider than Book for the same text.
    const Parsed bold = parse("<text x='10' y='50' font-weight='bold'>Hello</text>", &db);
    EXPECT_GT(bold.bounds.width(), base.bounds.width() + 1.0f);
}

TEST(SvgText, NoDatabaseIsADiagnosticNotACrash) {
    const Parsed p = parse("<text x='10' y='50'>Hello</text><rect width='5' height='5'/>", nullptr);
    EXPECT_EQ(p.shapes.size(), 1u);  // The rect only.
    ASSERT_FALSE(p.diagnostics.empty());
    EXPECT_NE(p.diagnostics[0].message.find("font"), std::string::npos);
}

TEST(SvgText, EmptyDatabaseIsADiagnosticNotACrash) {
    text::FontDatabase db(text::FontDatabaseOptions{.skip_system_fonts = true});
    const Parsed p = parse("<text x='10' y='50'>Hello</text>", &db);
    EXPECT_TRUE(p.shapes.empty());
    EXPECT_FALSE(p.diagnostics.empty());
}

}  // namespace
}  // namespace vellum
