// <text> as glyph outlines (issue #5): placement, text-anchor, letter-spacing, x/dx lists,
// xml:space, tspan style runs, and the missing-font diagnostics. Fonts: DejaVu Sans from
// fonts-dejavu-core, through a FontDatabase without system fonts (reproducible).

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <optional>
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
    Rect bounds;                         // In document coordinates.
    std::shared_ptr<const Shape> owner;  // For text: the TextRun's outline shape.
};

void collect(const Group& g, const Transform& to_doc, std::vector<PlacedShape>& out) {
    const Transform t = to_doc * g.transform;
    for (const Node& n : g.children) {
        if (const Group* cg = std::get_if<Group>(&n.item)) {
            collect(*cg, t, out);
        } else if (const Shape* s = std::get_if<Shape>(&n.item)) {
            out.push_back({s, t.map_rect(s->path->tight_bounds()), nullptr});
        } else if (const TextRun* r = std::get_if<TextRun>(&n.item)) {
            // Text arrives as TextRuns; their outline shapes stand for them here.
            if (std::optional<Shape> os = r->as_shape()) {
                auto owned = std::make_shared<const Shape>(std::move(*os));
                out.push_back({owned.get(), t.map_rect(owned->path->tight_bounds()), owned});
            }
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

// The first TextRun of the document and its group's transform.
const TextRun* first_run(const Group& g) {
    for (const Node& n : g.children) {
        if (const auto* r = std::get_if<TextRun>(&n.item)) return r;
        if (const auto* child = std::get_if<Group>(&n.item)) {
            if (const TextRun* r = first_run(*child)) return r;
        }
    }
    return nullptr;
}

TEST(SvgText, TextBecomesTextRunsWithGlyphsAndOutlines) {
    REQUIRE_DEJAVU();
    text::FontDatabase db = dejavu_database();
    const Parsed p = parse("<text x='10' y='50' fill='red' stroke='blue'>Hello</text>", &db);
    const TextRun* run = first_run(p.doc.scene.root);
    ASSERT_NE(run, nullptr);
    EXPECT_EQ(run->glyphs.size(), 5u);
    EXPECT_FLOAT_EQ(run->size_px, 20.0f);
    ASSERT_FALSE(run->fonts.empty());
    EXPECT_EQ(run->fonts[0]->family(), "DejaVu Sans");
    EXPECT_NEAR(run->glyphs[0].position.x, 10.0f, 1e-4f);
    EXPECT_NEAR(run->glyphs[0].position.y, 50.0f, 1e-4f);
    EXPECT_GT(run->glyphs[1].position.x, run->glyphs[0].position.x);
    ASSERT_NE(run->outline, nullptr);
    EXPECT_TRUE(run->fill.has_value());
    EXPECT_TRUE(run->stroke.has_value());
    // The stored outline is the glyphs' own outline, placed: recomputing it gives the same box.
    TextRun copy = *run;
    copy.update_outline();
    ASSERT_NE(copy.outline, nullptr);
    const Rect a = run->outline->tight_bounds(), b = copy.outline->tight_bounds();
    EXPECT_NEAR(a.left, b.left, 1e-3f);
    EXPECT_NEAR(a.right, b.right, 1e-3f);
    EXPECT_NEAR(a.top, b.top, 1e-3f);
}

TEST(SvgText, RotateListsReachTheGlyphs) {
    REQUIRE_DEJAVU();
    text::FontDatabase db = dejavu_database();
    const Parsed p = parse("<text x='10' y='50' rotate='30 0'>Hi</text>", &db);
    const TextRun* run = first_run(p.doc.scene.root);
    ASSERT_NE(run, nullptr);
    ASSERT_EQ(run->glyphs.size(), 2u);
    EXPECT_FLOAT_EQ(run->glyphs[0].rotate_deg, 30.0f);
    EXPECT_FLOAT_EQ(run->glyphs[1].rotate_deg, 0.0f);
    EXPECT_TRUE(run->has_rotation());
}

// resvg's font sizes (svg.cpp's parse_font_size): medium = 12 px, steps of 1.2, and a root
// without font-size at 12 px, as the conformance references are drawn.
TEST(SvgText, FontSizeKeywordsFollowResvg) {
    REQUIRE_DEJAVU();
    text::FontDatabase db = dejavu_database();
    const auto size_of = [&](const std::string& attrs) {
        SvgOptions options;
        options.fonts = &db;
        Result<SvgDocument> doc = parse_svg(
            "<svg xmlns='http://www.w3.org/2000/svg' width='200' height='100' "
            "font-family='DejaVu Sans'><text x='1' y='50' " +
                attrs + ">Hi</text></svg>",
            options);
        EXPECT_TRUE(doc.ok());
        const TextRun* run = doc.ok() ? first_run(doc.value().scene.root) : nullptr;
        return run != nullptr ? run->size_px : -1.0f;
    };
    EXPECT_NEAR(size_of(""), 12.0f, 1e-4f);
    EXPECT_NEAR(size_of("font-size='medium'"), 12.0f, 1e-4f);
    EXPECT_NEAR(size_of("font-size='small'"), 10.0f, 1e-4f);
    EXPECT_NEAR(size_of("font-size='xx-small'"), 12.0f / 1.728f, 1e-4f);
    EXPECT_NEAR(size_of("font-size='x-large'"), 17.28f, 1e-4f);
    EXPECT_NEAR(size_of("font-size='xx-large'"), 20.736f, 1e-4f);
    EXPECT_NEAR(size_of("font-size='2em'"), 24.0f, 1e-4f);
}

TEST(SvgText, RunsCarryTheirElementsPositions) {
    REQUIRE_DEJAVU();
    text::FontDatabase db = dejavu_database();
    SvgOptions options;
    options.fonts = &db;
    // The text on line 2 at column 3, its tspan at column 25.
    Result<SvgDocument> d = parse_svg(
        "<svg xmlns='http://www.w3.org/2000/svg' width='200' height='100'>\n"
        "  <text x='0' y='50'>Hi <tspan fill='red'>there</tspan></text>\n"
        "</svg>\n",
        options);
    ASSERT_TRUE(d.ok());
    const std::vector<Node>& top = d->scene.root.children;
    ASSERT_EQ(top.size(), 1u);
    EXPECT_EQ(top[0].source.line, 2);
    EXPECT_EQ(top[0].source.column, 3);
    const Group& g = std::get<Group>(top[0].item);
    std::vector<int> columns;
    for (const Node& n : g.children) {
        ASSERT_TRUE(std::holds_alternative<TextRun>(n.item));
        EXPECT_EQ(n.source.line, 2);
        columns.push_back(n.source.column);
    }
    EXPECT_EQ(columns, (std::vector<int>{3, 25}));
}

}  // namespace
}  // namespace vellum
