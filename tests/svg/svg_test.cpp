// SVG document → Scene: colours, transform lists, units, viewBox and preserveAspectRatio,
// style precedence, inheritance, shapes and error positions.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "style.h"
#include "vellum/svg/svg.h"

namespace vellum {
namespace {

using detail::parse_color;
using detail::parse_transform;

// Colours round-trip through 8 bits, so compare within half a step.
constexpr float kColorEps = 0.5f / 255.0f;

void expect_color(std::optional<Color> c, int r, int g, int b, float a = 1.0f) {
    ASSERT_TRUE(c.has_value());
    EXPECT_NEAR(c->r, static_cast<float>(r) / 255.0f, kColorEps);
    EXPECT_NEAR(c->g, static_cast<float>(g) / 255.0f, kColorEps);
    EXPECT_NEAR(c->b, static_cast<float>(b) / 255.0f, kColorEps);
    EXPECT_NEAR(c->a, a, kColorEps);
}

TEST(SvgColor, HexForms) {
    expect_color(parse_color("#f00"), 255, 0, 0);
    expect_color(parse_color("#00800080"), 0, 128, 0, 128.0f / 255.0f);
    expect_color(parse_color("#0F08"), 0, 255, 0, 136.0f / 255.0f);
    expect_color(parse_color("#ABCDEF"), 171, 205, 239);
    EXPECT_FALSE(parse_color("#12345"));
    EXPECT_FALSE(parse_color("#gg0000"));
    EXPECT_FALSE(parse_color("#"));
}

TEST(SvgColor, NamedColorsAnyCase) {
    expect_color(parse_color("green"), 0, 128, 0);
    expect_color(parse_color("GREEN"), 0, 128, 0);
    expect_color(parse_color("LightGoldenRodYellow"), 250, 250, 210);
    expect_color(parse_color("  seagreen \n"), 46, 139, 87);
    expect_color(parse_color("aliceblue"), 240, 248, 255);
    expect_color(parse_color("yellowgreen"), 154, 205, 50);
    expect_color(parse_color("transparent"), 0, 0, 0, 0.0f);
    EXPECT_FALSE(parse_color("greenish"));
    EXPECT_FALSE(parse_color(""));
}

TEST(SvgColor, FunctionalForms) {
    expect_color(parse_color("rgb(0, 128, 0)"), 0, 128, 0);
    expect_color(parse_color("RGB(0,128,0)"), 0, 128, 0);
    expect_color(parse_color("rgb(0%, 50%, 0%)"), 0, 128, 0);
    expect_color(parse_color("rgb(300, -5, 0)"), 255, 0, 0);   // Clamped.
    expect_color(parse_color("rgb(0, 127.6, 0)"), 0, 128, 0);  // Rounded.
    expect_color(parse_color("rgba(0, 127, 0, 0.5)"), 0, 127, 0, 0.5f);
    expect_color(parse_color("rgba(0, 127, 0, 2)"), 0, 127, 0, 1.0f);
    expect_color(parse_color("rgba(0, 127, 0, -1)"), 0, 127, 0, 0.0f);
    expect_color(parse_color("hsl(120, 100%, 25%)"), 0, 128, 0);
    expect_color(parse_color("hsla(120, 100%, 25%, 0.5)"), 0, 128, 0, 0.5f);
    expect_color(parse_color("hsl(480, 100%, 25%)"), 0, 128, 0);  // Hue wraps.
    EXPECT_FALSE(parse_color("rgba(0, 50%, 0, 0.5)"));            // Numbers and percentages mixed.
    EXPECT_FALSE(parse_color("rgb(0, 128)"));
    EXPECT_FALSE(parse_color("rgb(0, 128, 0"));
    EXPECT_FALSE(parse_color("cmyk(0, 0, 0, 0)"));
}

void expect_transform(std::optional<Transform> t, double a, double b, double c, double d, double e,
                      double f) {
    ASSERT_TRUE(t.has_value());
    constexpr double kEps = 1e-9;  // Exact up to the rounding of sin/cos/tan.
    EXPECT_NEAR(t->a(), a, kEps);
    EXPECT_NEAR(t->b(), b, kEps);
    EXPECT_NEAR(t->c(), c, kEps);
    EXPECT_NEAR(t->d(), d, kEps);
    EXPECT_NEAR(t->e(), e, kEps);
    EXPECT_NEAR(t->f(), f, kEps);
}

TEST(SvgTransform, Functions) {
    expect_transform(parse_transform("matrix(1 2 3 4 5 6)"), 1, 2, 3, 4, 5, 6);
    expect_transform(parse_transform("translate(5)"), 1, 0, 0, 1, 5, 0);
    expect_transform(parse_transform("scale(2)"), 2, 0, 0, 2, 0, 0);
    expect_transform(parse_transform("scale(2, 3)"), 2, 0, 0, 3, 0, 0);
    expect_transform(parse_transform("rotate(90)"), 0, 1, -1, 0, 0, 0);
    // rotate(a cx cy) = translate(cx cy) rotate(a) translate(-cx -cy).
    expect_transform(parse_transform("rotate(90 10 0)"), 0, 1, -1, 0, 10, -10);
    expect_transform(parse_transform("skewX(45)"), 1, 0, 1, 1, 0, 0);
    expect_transform(parse_transform("skewY(45)"), 1, 1, 0, 1, 0, 0);
}

TEST(SvgTransform, ListsWithCommasAndWhitespace) {
    // "A B" applies B first: translate(10) scale(2) maps (1, 0) to (12, 0).
    expect_transform(parse_transform("translate(10) scale(2)"), 2, 0, 0, 2, 10, 0);
    expect_transform(parse_transform("translate(10),scale(2)"), 2, 0, 0, 2, 10, 0);
    expect_transform(parse_transform("  translate ( 10 , 0 ) ,  scale(2)  "), 2, 0, 0, 2, 10, 0);
    expect_transform(parse_transform(""), 1, 0, 0, 1, 0, 0);
    expect_transform(parse_transform("matrix(1,0,0,1,0,0)"), 1, 0, 0, 1, 0, 0);
}

TEST(SvgTransform, InvalidLists) {
    EXPECT_FALSE(parse_transform("qwe"));
    EXPECT_FALSE(parse_transform("scale()"));
    EXPECT_FALSE(parse_transform("matrix(1 2 3)"));
    EXPECT_FALSE(parse_transform("translate(1 2) scale(2"));
    EXPECT_FALSE(parse_transform("rotate(1 2)"));
    EXPECT_FALSE(parse_transform("translate(1e999)"));
}

TEST(SvgLength, Units) {
    const detail::LengthContext ctx{200.0, 100.0, 16.0};
    auto px = [&](const char* s, detail::LengthAxis axis = detail::LengthAxis::kX) {
        const std::optional<detail::Length> l = detail::parse_length(s);
        EXPECT_TRUE(l.has_value()) << s;
        return l ? detail::resolve_length(*l, axis, ctx) : -1.0;
    };
    EXPECT_DOUBLE_EQ(px("10"), 10.0);
    EXPECT_DOUBLE_EQ(px("10px"), 10.0);
    EXPECT_DOUBLE_EQ(px("1in"), 96.0);
    EXPECT_DOUBLE_EQ(px("72pt"), 96.0);
    EXPECT_DOUBLE_EQ(px("6pc"), 96.0);
    EXPECT_DOUBLE_EQ(px("25.4mm"), 96.0);
    EXPECT_DOUBLE_EQ(px("2.54cm"), 96.0);
    EXPECT_DOUBLE_EQ(px("101.6Q"), 96.0);
    EXPECT_DOUBLE_EQ(px("2em"), 32.0);
    EXPECT_DOUBLE_EQ(px("50%"), 100.0);
    EXPECT_DOUBLE_EQ(px("50%", detail::LengthAxis::kY), 50.0);
    // Non-directional percentages use the diagonal / √2.
    EXPECT_DOUBLE_EQ(px("100%", detail::LengthAxis::kOther),
                     std::sqrt((200.0 * 200.0 + 100.0 * 100.0) / 2.0));
    EXPECT_FALSE(detail::parse_length("10 px"));
    EXPECT_FALSE(detail::parse_length("ten"));
    EXPECT_FALSE(detail::parse_length("10furlongs"));
}

TEST(SvgDeclarations, CommentsAndImportant) {
    const auto decls = detail::parse_declarations(
        "/*a*/fill: green /*b*/; STROKE:red!important;;bad;  stroke-width : 2 ");
    ASSERT_EQ(decls.size(), 3u);
    EXPECT_EQ(decls[0].name, "fill");
    EXPECT_EQ(decls[0].value, "green");
    EXPECT_EQ(decls[1].name, "stroke");
    EXPECT_EQ(decls[1].value, "red");
    EXPECT_TRUE(decls[1].important);
    EXPECT_EQ(decls[2].value, "2");
}

// ------------------------------------------------------------------------- documents

SvgDocument parse_ok(const std::string& text) {
    Result<SvgDocument> r = parse_svg(text);
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
    return r.ok() ? std::move(r).value() : SvgDocument{};
}

std::string doc(const std::string& body, const std::string& root_attrs = "") {
    return "<svg xmlns='http://www.w3.org/2000/svg' width='200' height='100' " + root_attrs + ">" +
           body + "</svg>";
}

// The first shape in document order and the transform to it from the root group's parent.
const Shape* first_shape(const Group& g, Transform* to_shape = nullptr,
                         const Transform& parent = Transform()) {
    const Transform t = parent * g.transform;
    for (const Node& n : g.children) {
        if (const Shape* s = std::get_if<Shape>(&n.item)) {
            if (to_shape) *to_shape = t;
            return s;
        }
        const Group* child = std::get_if<Group>(&n.item);  // TextRuns are skipped
        if (child == nullptr) continue;
        if (const Shape* s = first_shape(*child, to_shape, t)) return s;
    }
    return nullptr;
}

Color fill_color(const Shape& s) { return std::get<SolidPaint>(s.fill.value().paint).color; }

TEST(SvgDocument, SizeWithUnits) {
    SvgDocument d =
        parse_ok("<svg xmlns='http://www.w3.org/2000/svg' width='1in' height='72pt'></svg>");
    EXPECT_FLOAT_EQ(d.scene.width, 96.0f);
    EXPECT_FLOAT_EQ(d.scene.height, 96.0f);
}

TEST(SvgDocument, SizeFromViewBox) {
    SvgDocument d =
        parse_ok("<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 300 150'></svg>");
    EXPECT_FLOAT_EQ(d.scene.width, 300.0f);
    EXPECT_FLOAT_EQ(d.scene.height, 150.0f);
    // One dimension given: the other keeps the viewBox aspect.
    SvgDocument w = parse_ok(
        "<svg xmlns='http://www.w3.org/2000/svg' width='600' viewBox='0 0 300 150'></svg>");
    EXPECT_FLOAT_EQ(w.scene.height, 300.0f);
    SvgDocument p = parse_ok(
        "<svg xmlns='http://www.w3.org/2000/svg' width='50%' viewBox='0 0 300 150'></svg>");
    EXPECT_FLOAT_EQ(p.scene.width, 150.0f);
}

TEST(SvgDocument, NoSizeNoViewBoxUsesContentBounds) {
    SvgDocument d = parse_ok(
        "<svg xmlns='http://www.w3.org/2000/svg'><rect x='10' y='10' width='50' height='30' "
        "stroke='black' stroke-width='2'/></svg>");
    EXPECT_FLOAT_EQ(d.scene.width, 61.0f);  // 60 + half the stroke
    EXPECT_FLOAT_EQ(d.scene.height, 41.0f);
}

TEST(SvgDocument, ViewBoxMeetCentres) {
    // A 100×100 viewBox in a 200×100 viewport: scale 1, centred horizontally by 50.
    SvgDocument d = parse_ok(doc("", "viewBox='0 0 100 100'"));
    const Transform& t = d.scene.root.transform;
    EXPECT_DOUBLE_EQ(t.a(), 1.0);
    EXPECT_DOUBLE_EQ(t.d(), 1.0);
    EXPECT_DOUBLE_EQ(t.e(), 50.0);
    EXPECT_DOUBLE_EQ(t.f(), 0.0);
}

TEST(SvgDocument, PreserveAspectRatioVariants) {
    auto root_transform = [](const std::string& par) {
        SvgDocument d =
            parse_ok(doc("", "viewBox='10 10 100 100' preserveAspectRatio='" + par + "'"));
        return d.scene.root.transform;
    };
    const Transform min = root_transform("xMinYMin meet");
    EXPECT_DOUBLE_EQ(min.a(), 1.0);
    EXPECT_DOUBLE_EQ(min.e(), -10.0);
    const Transform max = root_transform("xMaxYMax");
    EXPECT_DOUBLE_EQ(max.e(), 90.0);  // 200 − 100 − 10
    const Transform slice = root_transform("xMidYMid slice");
    EXPECT_DOUBLE_EQ(slice.a(), 2.0);
    EXPECT_DOUBLE_EQ(slice.d(), 2.0);
    EXPECT_DOUBLE_EQ(slice.e(), -20.0);
    EXPECT_DOUBLE_EQ(slice.f(), -20.0 - 50.0);  // (100 − 200) / 2 − 10·2
    const Transform none = root_transform("none");
    EXPECT_DOUBLE_EQ(none.a(), 2.0);
    EXPECT_DOUBLE_EQ(none.d(), 1.0);
    const Transform bad = root_transform("sideways");  // Ignored: xMidYMid meet.
    EXPECT_DOUBLE_EQ(bad.e(), 40.0);
}

TEST(SvgDocument, StyleAttributeBeatsPresentationAttribute) {
    SvgDocument d = parse_ok(doc("<rect width='10' height='10' fill='red' style='fill:green'/>"));
    const Shape* s = first_shape(d.scene.root);
    ASSERT_NE(s, nullptr);
    expect_color(fill_color(*s), 0, 128, 0);
    // An invalid style value is dropped, so the presentation attribute stands.
    SvgDocument e =
        parse_ok(doc("<rect width='10' height='10' fill='green' style='fill:nonsense'/>"));
    expect_color(fill_color(*first_shape(e.scene.root)), 0, 128, 0);
}

TEST(SvgDocument, InheritanceAndCurrentColor) {
    SvgDocument d = parse_ok(
        doc("<g fill='blue' stroke='currentColor' stroke-width='3' opacity='0.5'>"
            "<g color='green'><rect width='10' height='10' fill-opacity='0.25'/></g></g>"));
    const Shape* s = first_shape(d.scene.root);
    ASSERT_NE(s, nullptr);
    expect_color(fill_color(*s), 0, 0, 255);
    EXPECT_FLOAT_EQ(s->fill->opacity, 0.25f);
    ASSERT_TRUE(s->stroke);
    // currentColor resolves where it is used, with the inner g's colour.
    expect_color(std::get<SolidPaint>(s->stroke->paint).color, 0, 128, 0);
    EXPECT_FLOAT_EQ(s->stroke->style.width, 3.0f);
    // Opacity is not inherited: it sits on the outer group only.
    const Group& outer = std::get<Group>(d.scene.root.children.at(0).item);
    EXPECT_FLOAT_EQ(outer.opacity, 0.5f);
    const Group& inner = std::get<Group>(outer.children.at(0).item);
    EXPECT_FLOAT_EQ(inner.opacity, 1.0f);
}

TEST(SvgDocument, DefaultPaintIsBlackFillNoStroke) {
    SvgDocument d = parse_ok(doc("<circle cx='5' cy='5' r='5'/>"));
    const Shape* s = first_shape(d.scene.root);
    ASSERT_NE(s, nullptr);
    expect_color(fill_color(*s), 0, 0, 0);
    EXPECT_FALSE(s->stroke);
}

TEST(SvgDocument, ShapeOpacityBecomesAGroup) {
    SvgDocument d = parse_ok(doc("<rect width='10' height='10' opacity='0.5'/>"));
    ASSERT_EQ(d.scene.root.children.size(), 1u);
    const Group* g = std::get_if<Group>(&d.scene.root.children[0].item);
    ASSERT_NE(g, nullptr);
    EXPECT_FLOAT_EQ(g->opacity, 0.5f);
}

TEST(SvgDocument, InvalidTransformIsIgnoredAndTheElementRenders) {
    SvgDocument d = parse_ok(doc("<rect width='10' height='10' transform='qwe'/>"));
    Transform t;
    const Shape* s = first_shape(d.scene.root, &t);
    ASSERT_NE(s, nullptr);
    EXPECT_TRUE(t.is_identity());
    ASSERT_FALSE(d.diagnostics.empty());
}

TEST(SvgDocument, RectRadiiAutoAndClamp) {
    // ry auto = rx; rx 80 clamps to half the width (10).
    SvgDocument d = parse_ok(doc("<rect width='20' height='100' rx='80'/>"));
    const Shape* s = first_shape(d.scene.root);
    ASSERT_NE(s, nullptr);
    const Rect b = s->path->tight_bounds();
    EXPECT_NEAR(b.width(), 20.0f, 1e-3f);
    // A rounded rect has curves; a plain one does not.
    bool has_curve = false;
    for (Verb v : s->path->verbs()) has_curve = has_curve || v == Verb::kCubic;
    EXPECT_TRUE(has_curve);
    SvgDocument plain = parse_ok(doc("<rect width='20' height='100' rx='-5'/>"));
    for (Verb v : first_shape(plain.scene.root)->path->verbs()) EXPECT_NE(v, Verb::kCubic);
}

TEST(SvgDocument, DegenerateShapesDrawNothing) {
    SvgDocument d =
        parse_ok(doc("<rect width='0' height='10'/><rect width='10'/>"
                     "<circle r='-1'/><ellipse rx='0' ry='5'/>"
                     "<polyline points='5 5'/><path d=''/>"));
    EXPECT_TRUE(d.scene.root.children.empty());
}

TEST(SvgDocument, PolygonOddCoordinateDropped) {
    SvgDocument d = parse_ok(doc("<polygon points='0,0 10,0 10,10 5'/>"));
    const Shape* s = first_shape(d.scene.root);
    ASSERT_NE(s, nullptr);
    EXPECT_EQ(s->path->points().size(), 3u);
    EXPECT_EQ(s->path->verbs().back(), Verb::kClose);
}

TEST(SvgDocument, PercentLengthsUseTheViewport) {
    SvgDocument d =
        parse_ok(doc("<rect x='10%' y='10%' width='50%' height='50%'/>", "viewBox='0 0 400 200'"));
    const Rect b = first_shape(d.scene.root)->path->tight_bounds();
    EXPECT_FLOAT_EQ(b.left, 40.0f);
    EXPECT_FLOAT_EQ(b.top, 20.0f);
    EXPECT_FLOAT_EQ(b.width(), 200.0f);
    EXPECT_FLOAT_EQ(b.height(), 100.0f);
}

TEST(SvgDocument, DashArrayWithUnitsAndCommas) {
    SvgDocument d = parse_ok(
        doc("<line x2='100' stroke='black' stroke-dasharray='5, 1in 2' stroke-dashoffset='3'/>"));
    const Shape* s = first_shape(d.scene.root);
    ASSERT_NE(s, nullptr);
    ASSERT_TRUE(s->stroke);
    // Odd arrays repeat to even length.
    EXPECT_EQ(s->stroke->style.dashes, (std::vector<float>{5, 96, 2, 5, 96, 2}));
    EXPECT_FLOAT_EQ(s->stroke->style.dash_offset, 3.0f);
    EXPECT_FALSE(s->fill);  // A line has no interior.
}

TEST(SvgDocument, DefsAndForeignElementsAreNotRendered) {
    SvgDocument d =
        parse_ok(doc("<defs><rect width='5' height='5'/></defs>"
                     "<x:rect xmlns:x='urn:other' width='5' height='5'/>"
                     "<unknown/>"));
    EXPECT_TRUE(d.scene.root.children.empty());
    ASSERT_EQ(d.diagnostics.size(), 1u);  // <unknown>
}

TEST(SvgDocument, LinkRendersAsGroup) {
    SvgDocument d = parse_ok(doc("<a transform='translate(5 0)'><rect width='5' height='5'/></a>"));
    Transform t;
    ASSERT_NE(first_shape(d.scene.root, &t), nullptr);
    EXPECT_DOUBLE_EQ(t.e(), 5.0);
}

TEST(SvgDocument, InternalEntitiesExpand) {
    SvgDocument d = parse_ok(
        "<!DOCTYPE svg [<!ENTITY c 'green'>]>"
        "<svg xmlns='http://www.w3.org/2000/svg' width='10' height='10'>"
        "<rect width='5' height='5' fill='&c;'/></svg>");
    expect_color(fill_color(*first_shape(d.scene.root)), 0, 128, 0);
}

TEST(SvgErrors, MalformedXmlCarriesLineAndColumn) {
    SvgOptions o;
    o.filename = "bad.svg";
    Result<SvgDocument> r =
        parse_svg("<svg xmlns='http://www.w3.org/2000/svg'>\n  <rect width='5'\n  <g/></svg>", o);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::kParse);
    // "bad.svg:3:N: ..." — the error is on line 3.
    EXPECT_EQ(r.error().message.rfind("bad.svg:3:", 0), 0u) << r.error().message;
}

TEST(SvgErrors, RootMustBeSvg) {
    Result<SvgDocument> r = parse_svg("<html/>");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().message.rfind("<stdin>:1:1:", 0), 0u) << r.error().message;
    // An svg element outside the SVG namespace is not SVG either.
    EXPECT_FALSE(parse_svg("<svg width='10' height='10'/>").ok());
}

TEST(SvgErrors, ExternalEntitiesAreNotLoaded) {
    std::filesystem::create_directories(VELLUM_TEST_OUT_DIR);
    const std::string path = std::string(VELLUM_TEST_OUT_DIR) + "/svg_secret.txt";
    std::ofstream(path) << "green";
    const std::string text = "<!DOCTYPE svg [<!ENTITY c SYSTEM 'file://" + path +
                             "'>]><svg xmlns='http://www.w3.org/2000/svg' width='10' "
                             "height='10'><rect width='5' height='5' fill='&c;'/></svg>";
    Result<SvgDocument> r = parse_svg(text);
    // Either an error or a document where the entity stayed empty; never the file's text.
    if (r.ok()) {
        const Shape* s = first_shape(r->scene.root);
        if (s != nullptr && s->fill) {
            expect_color(fill_color(*s), 0, 0, 0);
        }
    }
}

TEST(SvgErrors, BillionLaughsIsRefused) {
    // Ten levels of ten-fold expansion would be 10^10 copies; the markup pre-scan counts the
    // references one use makes (markup_scan.h) and refuses it before libxml2 expands anything
    // (libxml2's amplification limit, XML_PARSE_HUGE off, would stop it later).
    std::string text = "<!DOCTYPE svg [<!ENTITY l0 'lol'>";
    for (int i = 1; i <= 10; ++i) {
        text += "<!ENTITY l" + std::to_string(i) + " '";
        for (int k = 0; k < 10; ++k) text += "&l" + std::to_string(i - 1) + ";";
        text += "'>";
    }
    text += "]><svg xmlns='http://www.w3.org/2000/svg'><desc>&l10;</desc></svg>";
    Result<SvgDocument> r = parse_svg(text);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::kLimit);
    EXPECT_NE(r.error().message.find("entity references in text (limit)"), std::string::npos);
}

TEST(SvgErrors, HugeDocumentIsRefused) {
    const std::string text(std::size_t{65} << 20, ' ');
    Result<SvgDocument> r = parse_svg(text);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::kLimit);
}

TEST(SvgErrors, DiagnosticsPointAtTheAttribute) {
    SvgDocument d = parse_ok(
        "<svg xmlns='http://www.w3.org/2000/svg' width='10' height='10'>\n"
        "  <rect width='5' height='5'\n"
        "        fill='nonsense'/>\n"
        "</svg>");
    ASSERT_EQ(d.diagnostics.size(), 1u);
    EXPECT_EQ(d.diagnostics[0].pos.line, 3);
    EXPECT_EQ(d.diagnostics[0].pos.column, 9);
}

TEST(SvgFixtures, BundledExampleParsesCleanly) {
    Result<SvgDocument> r = load_svg(std::string(VELLUM_SOURCE_DIR) + "/examples/shapes.svg");
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_GT(r->scene.width, 0.0f);
    EXPECT_FALSE(r->scene.root.children.empty());
    for (const Diagnostic& diag : r->diagnostics) ADD_FAILURE() << diag.message;
}

}  // namespace
}  // namespace vellum
