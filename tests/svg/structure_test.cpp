// SVG structure (issue #6): use, nested svg, symbol, switch, display and visibility, <style>
// sheets and the cascade, font-relative units, and the limits on hostile input.

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "css.h"
#include "vellum/svg/svg.h"

namespace vellum {
namespace {

SvgDocument parse_ok(const std::string& text) {
    Result<SvgDocument> r = parse_svg(text);
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
    return r.ok() ? std::move(r).value() : SvgDocument{};
}

std::string doc(const std::string& body, const std::string& root_attrs = "") {
    return "<svg xmlns='http://www.w3.org/2000/svg' xmlns:xlink='http://www.w3.org/1999/xlink' "
           "width='200' height='100' " +
           root_attrs + ">" + body + "</svg>";
}

// Every shape in paint order with the transform from its coordinates to the document's.
struct PlacedShape {
    const Shape* shape;
    Transform to_doc;
};

void collect(const Group& g, const Transform& parent, std::vector<PlacedShape>& out) {
    const Transform t = parent * g.transform;
    for (const Node& n : g.children) {
        if (const Shape* s = std::get_if<Shape>(&n.item)) {
            out.push_back({s, t});
        } else if (const Group* child = std::get_if<Group>(&n.item)) {
            collect(*child, t, out);
        }  // TextRuns are not shapes here.
    }
}

std::vector<PlacedShape> shapes(const SvgDocument& d) {
    std::vector<PlacedShape> out;
    collect(d.scene.root, Transform(), out);
    return out;
}

// The fill colour of a shape; colours come through 8 bits, so tests compare within 1/255.
Color fill_of(const PlacedShape& s) {
    return std::get<SolidPaint>(s.shape->fill.value().paint).color;
}

// The shape's bounds in document coordinates.
Rect doc_bounds(const PlacedShape& s) { return s.to_doc.map_rect(s.shape->path->tight_bounds()); }

// Diagnostics whose message contains `part`.
int count_diagnostics(const SvgDocument& d, const std::string& part) {
    int n = 0;
    for (const Diagnostic& diag : d.diagnostics) {
        if (diag.message.find(part) != std::string::npos) ++n;
    }
    return n;
}

bool has_diagnostic(const SvgDocument& d, const std::string& part) {
    return count_diagnostics(d, part) > 0;
}

constexpr float kEps = 1e-4f;  // Float coordinates of small integers are exact; margin only.
constexpr float kColorEps = 1.0f / 255.0f;

// ------------------------------------------------------------------------- use

TEST(SvgUse, TranslatesByXYAndPrefersHrefOverXlink) {
    SvgDocument d =
        parse_ok(doc("<defs><rect id='a' width='10' height='10' fill='red'/>"
                     "<rect id='b' width='10' height='10' fill='lime'/></defs>"
                     "<use href='#b' xlink:href='#a' x='30' y='5'/>"));
    const std::vector<PlacedShape> s = shapes(d);
    ASSERT_EQ(s.size(), 1u);
    EXPECT_NEAR(fill_of(s[0]).g, 1.0f, kColorEps);
    EXPECT_NEAR(fill_of(s[0]).r, 0.0f, kColorEps);
    const Rect r = doc_bounds(s[0]);
    EXPECT_NEAR(r.left, 30.0f, kEps);
    EXPECT_NEAR(r.top, 5.0f, kEps);
}

TEST(SvgUse, TransformAppliesBeforeTheXYTranslation) {
    SvgDocument d =
        parse_ok(doc("<rect id='a' width='10' height='10'/>"
                     "<use href='#a' x='10' transform='scale(2)'/>"));
    const std::vector<PlacedShape> s = shapes(d);
    ASSERT_EQ(s.size(), 2u);
    EXPECT_NEAR(doc_bounds(s[1]).left, 20.0f, kEps);  // scale(2) · translate(10, 0).
    EXPECT_NEAR(doc_bounds(s[1]).right, 40.0f, kEps);
}

TEST(SvgUse, PathDataIsReadOncePerElementWhateverTheInstances) {
    // Three uses of a path whose data breaks off: every instance draws what parsed (the
    // triangle), each at its own place, and the error is one diagnostic, not one per instance.
    SvgDocument d =
        parse_ok(doc("<defs><path id='p' d='M0 0 L10 0 L10 10 Z L 5'/></defs>"
                     "<use href='#p'/><use href='#p' x='20'/><use href='#p' x='40'/>"));
    const std::vector<PlacedShape> s = shapes(d);
    ASSERT_EQ(s.size(), 3u);
    for (std::size_t i = 0; i < s.size(); ++i) {
        const Rect r = doc_bounds(s[i]);
        EXPECT_NEAR(r.left, 20.0f * static_cast<float>(i), kEps);
        EXPECT_NEAR(r.right, 20.0f * static_cast<float>(i) + 10.0f, kEps);
        EXPECT_NEAR(r.bottom, 10.0f, kEps);
    }
    EXPECT_EQ(count_diagnostics(d, "path data error"), 1);
}

TEST(SvgUse, InheritsFromTheUseElementNotTheOriginalParent) {
    SvgDocument d =
        parse_ok(doc("<g fill='red'><rect id='a' width='10' height='10'/></g>"
                     "<use href='#a' fill='blue'/>"));
    const std::vector<PlacedShape> s = shapes(d);
    ASSERT_EQ(s.size(), 2u);
    EXPECT_NEAR(fill_of(s[0]).r, 1.0f, kColorEps);
    EXPECT_NEAR(fill_of(s[1]).b, 1.0f, kColorEps);
    EXPECT_NEAR(fill_of(s[1]).r, 0.0f, kColorEps);
}

TEST(SvgUse, SelfAndMutualRecursionAreDiagnosedNotRendered) {
    SvgDocument self = parse_ok(doc("<use id='u' href='#u'/><rect width='1' height='1'/>"));
    EXPECT_EQ(shapes(self).size(), 1u);
    EXPECT_TRUE(has_diagnostic(self, "recursive"));

    SvgDocument mutual =
        parse_ok(doc("<g id='a'><rect width='1' height='1'/><use href='#b'/></g>"
                     "<g id='b'><use href='#a'/></g>"));
    EXPECT_EQ(shapes(mutual).size(), 1u);  // Only g#a's own rect.
    EXPECT_TRUE(has_diagnostic(mutual, "recursive"));

    SvgDocument ancestor =
        parse_ok(doc("<g id='g'><rect width='1' height='1'/>"
                     "<g><use href='#g'/></g></g>"));
    EXPECT_EQ(shapes(ancestor).size(), 1u);
    EXPECT_TRUE(has_diagnostic(ancestor, "recursive"));
}

TEST(SvgUse, MissingAndExternalTargetsAreDiagnosed) {
    SvgDocument d = parse_ok(doc("<use href='#nothing'/><use href='other.svg#a'/>"));
    EXPECT_TRUE(shapes(d).empty());
    EXPECT_TRUE(has_diagnostic(d, "missing"));
    EXPECT_TRUE(has_diagnostic(d, "external"));
}

TEST(SvgUse, ExponentialExpansionIsRefusedWithALimitError) {
    // Ten levels of ten uses each: 10^10 rectangles.
    std::string body = "<defs><rect id='l0' width='1' height='1'/>";
    for (int level = 1; level <= 10; ++level) {
        body += "<g id='l" + std::to_string(level) + "'>";
        for (int i = 0; i < 10; ++i) body += "<use href='#l" + std::to_string(level - 1) + "'/>";
        body += "</g>";
    }
    body += "</defs><use href='#l10'/>";
    Result<SvgDocument> r = parse_svg(doc(body));
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::kLimit);
    EXPECT_NE(r.error().message.find("expands to more than 1000000 elements"), std::string::npos)
        << r.error().message;
}

TEST(SvgUse, LongUseChainHitsTheDepthLimitNotTheStack) {
    auto chain = [](int n) {
        std::string body = "<defs><rect id='u0' width='1' height='1'/>";
        for (int i = 1; i <= n; ++i) {
            body += "<use id='u" + std::to_string(i) + "' href='#u" + std::to_string(i - 1) + "'/>";
        }
        return body + "</defs><use href='#u" + std::to_string(n) + "'/>";
    };
    SvgDocument ok = parse_ok(doc(chain(500)));
    EXPECT_EQ(shapes(ok).size(), 1u);
    Result<SvgDocument> deep = parse_svg(doc(chain(600)));
    ASSERT_FALSE(deep.ok());
    EXPECT_EQ(deep.error().code, ErrorCode::kLimit);
    EXPECT_NE(deep.error().message.find("nested deeper than 512"), std::string::npos)
        << deep.error().message;
}

// ------------------------------------------------------------------------- viewports

TEST(SvgViewport, NestedSvgMapsItsViewBoxIntoItsRect) {
    SvgDocument d =
        parse_ok(doc("<svg x='10' y='20' width='50' height='50' viewBox='0 0 10 10'>"
                     "<rect width='100%' height='5'/></svg>"));
    const std::vector<PlacedShape> s = shapes(d);
    ASSERT_EQ(s.size(), 1u);
    const Rect r = doc_bounds(s[0]);
    EXPECT_NEAR(r.left, 10.0f, kEps);
    EXPECT_NEAR(r.top, 20.0f, kEps);
    EXPECT_NEAR(r.right, 60.0f, kEps);  // 100% of the inner viewBox width 10, times 5.
    EXPECT_NEAR(r.bottom, 45.0f, kEps);
    // The viewport clips now (a Mask on its group; tests/svg/masking_test.cpp probes it).
    EXPECT_FALSE(has_diagnostic(d, "not clipped"));
}

TEST(SvgViewport, ZeroSizedNestedSvgDrawsNothing) {
    SvgDocument d = parse_ok(doc("<svg width='0' height='10'><rect width='5' height='5'/></svg>"));
    EXPECT_TRUE(shapes(d).empty());
}

TEST(SvgViewport, SymbolRendersOnlyThroughUseWithTheUseSize) {
    SvgDocument d =
        parse_ok(doc("<symbol id='s' viewBox='0 0 10 10' overflow='visible'>"
                     "<rect width='10' height='10'/></symbol>"
                     "<use href='#s' x='5' width='20' height='20'/>"));
    const std::vector<PlacedShape> s = shapes(d);
    ASSERT_EQ(s.size(), 1u);
    const Rect r = doc_bounds(s[0]);
    EXPECT_NEAR(r.left, 5.0f, kEps);
    EXPECT_NEAR(r.right, 25.0f, kEps);
    EXPECT_FALSE(has_diagnostic(d, "not clipped"));  // overflow visible: nothing to clip.
}

TEST(SvgViewport, UseOnSvgOverridesItsSize) {
    SvgDocument d =
        parse_ok(doc("<defs><svg id='v' width='10' height='10' viewBox='0 0 1 1'>"
                     "<rect width='1' height='1'/></svg></defs>"
                     "<use href='#v' width='40' height='40'/>"));
    const std::vector<PlacedShape> s = shapes(d);
    ASSERT_EQ(s.size(), 1u);
    EXPECT_NEAR(doc_bounds(s[0]).right, 40.0f, kEps);
}

// ------------------------------------------------------------------------- switch, display

TEST(SvgSwitch, FirstChildWhoseConditionsPass) {
    SvgDocument d = parse_ok(
        doc("<switch><rect systemLanguage='ru' width='1' height='1' fill='red'/>"
            "<rect requiredExtensions='http://example.org/x' width='1' height='1' fill='red'/>"
            "<unknown/>"
            "<rect systemLanguage='fr, en-GB' requiredFeatures='#x' width='1' height='1' "
            "fill='lime'/>"
            "<rect width='1' height='1' fill='blue'/></switch>"));
    const std::vector<PlacedShape> s = shapes(d);
    ASSERT_EQ(s.size(), 1u);
    EXPECT_NEAR(fill_of(s[0]).g, 1.0f, kColorEps);
}

TEST(SvgSwitch, SystemLanguageOutsideSwitchHidesTheElement) {
    SvgDocument d =
        parse_ok(doc("<rect systemLanguage='de' width='1' height='1'/>"
                     "<rect systemLanguage='EN-us' width='1' height='1'/>"));
    EXPECT_EQ(shapes(d).size(), 1u);
}

TEST(SvgDisplay, NoneHidesTheSubtreeAndIsNotInherited) {
    SvgDocument d =
        parse_ok(doc("<g display='none'><rect width='1' height='1'/></g>"
                     "<g style='display:inline'><rect width='1' height='1'/></g>"));
    EXPECT_EQ(shapes(d).size(), 1u);
}

TEST(SvgDisplay, VisibleChildOfAHiddenGroupDraws) {
    SvgDocument d =
        parse_ok(doc("<g visibility='hidden'><rect width='1' height='1'/>"
                     "<rect visibility='visible' width='2' height='2'/></g>"));
    const std::vector<PlacedShape> s = shapes(d);
    ASSERT_EQ(s.size(), 1u);
    EXPECT_NEAR(doc_bounds(s[0]).right, 2.0f, kEps);
}

// ------------------------------------------------------------------------- CSS

TEST(SvgCss, ParsesRulesSkippingCommentsAndAtRules) {
    const std::vector<detail::CssRule> rules = detail::parse_style_sheet(
        "@import url(x.css); /* c */ @media print { rect { fill: red } }\n"
        "rect, .a > #b { fill: green; stroke: blue !important }\n"
        "rect::before { fill: red } g + rect { fill: red }");
    ASSERT_EQ(rules.size(), 2u);  // The two of the list; the unsupported rules are dropped.
    EXPECT_EQ(rules[0].selector.specificity, 1u);
    EXPECT_EQ(rules[1].selector.specificity, (1u << 20) | (1u << 10));
    ASSERT_EQ(rules[1].declarations.size(), 2u);
    EXPECT_TRUE(rules[1].declarations[1].important);
    EXPECT_LT(rules[0].order, rules[1].order);
}

// A fake element for the matcher: a chain of (name, class) pairs, index 0 the root.
struct FakeTree {
    std::vector<std::pair<std::string, std::string>> chain;
};
struct FakeElement {
    const FakeTree* tree;
    std::size_t index;
    std::string_view name() const { return tree->chain[index].first; }
    std::optional<std::string> attribute(std::string_view n) const {
        if (n == "class") return tree->chain[index].second;
        return std::nullopt;
    }
    std::optional<FakeElement> parent() const {
        if (index == 0) return std::nullopt;
        return FakeElement{tree, index - 1};
    }
    bool is_first_child() const { return index % 2 == 0; }
};

TEST(SvgCss, SelectorMatching) {
    const FakeTree tree{{{"svg", ""}, {"g", "outer big"}, {"g", ""}, {"rect", "x-y"}}};
    const FakeElement rect{&tree, 3};
    auto matches = [&](const char* sel) {
        const std::optional<detail::Selector> s = detail::parse_selector(sel);
        EXPECT_TRUE(s.has_value()) << sel;
        return s && detail::selector_matches(*s, rect);
    };
    EXPECT_TRUE(matches("rect"));
    EXPECT_TRUE(matches("*"));
    EXPECT_TRUE(matches("svg rect"));
    EXPECT_TRUE(matches(".big rect"));
    EXPECT_TRUE(matches("g > rect"));
    EXPECT_FALSE(matches(".outer > rect"));
    EXPECT_TRUE(matches(".outer > g > rect"));
    EXPECT_TRUE(matches("[class|=x]"));
    EXPECT_TRUE(matches("[class^='x-']"));
    EXPECT_FALSE(matches("[class=x]"));
    EXPECT_FALSE(matches("rect:first-child"));  // Index 3: not a first child here.
    EXPECT_FALSE(matches("circle"));
    EXPECT_FALSE(detail::parse_selector("rect:hover").has_value());
}

TEST(SvgCss, SpecificityOrderAndTheCascade) {
    SvgDocument d =
        parse_ok(doc("<style>"
                     "#r { fill: lime } rect.c { fill: red } rect { fill: blue } .c { fill: red }"
                     "#s { fill: red !important } rect { stroke: blue }"
                     "</style>"
                     "<rect id='r' class='c' fill='yellow' width='1' height='1'/>"
                     "<rect id='s' style='fill: blue' width='1' height='1'/>"
                     "<rect style='stroke: lime' stroke='red' width='1' height='1'/>"));
    const std::vector<PlacedShape> s = shapes(d);
    ASSERT_EQ(s.size(), 3u);
    EXPECT_NEAR(fill_of(s[0]).g, 1.0f, kColorEps);  // The id rule wins over classes and types.
    EXPECT_NEAR(fill_of(s[0]).r, 0.0f, kColorEps);
    EXPECT_NEAR(fill_of(s[1]).r, 1.0f, kColorEps);  // !important in the sheet beats style=.
    const Color stroke = std::get<SolidPaint>(s[2].shape->stroke.value().paint).color;
    EXPECT_NEAR(stroke.g, 1.0f, kColorEps);  // style= beats the sheet, which beats stroke=.
}

TEST(SvgCss, EveryClassOfAnElementIsLookedUp) {
    SvgDocument d =
        parse_ok(doc("<style>.b { fill: lime } * { stroke: blue }</style>"
                     "<rect class=' a  b ' width='1' height='1'/>"));
    ASSERT_EQ(shapes(d).size(), 1u);
    EXPECT_NEAR(fill_of(shapes(d)[0]).g, 1.0f, kColorEps);
    EXPECT_TRUE(shapes(d)[0].shape->stroke.has_value());  // The universal rule.
}

TEST(SvgCss, NonCssStyleSheetsAreIgnored) {
    SvgDocument d =
        parse_ok(doc("<style type='text/other'>rect { fill: red }</style>"
                     "<rect width='1' height='1'/>"));
    ASSERT_EQ(shapes(d).size(), 1u);
    EXPECT_NEAR(fill_of(shapes(d)[0]).r, 0.0f, kColorEps);  // Default black.
}

// ------------------------------------------------------------------------- units

TEST(SvgUnits, EmExAndPercentFontSizes) {
    SvgDocument d =
        parse_ok(doc("<g font-size='20'><rect width='2em' height='1ex'/>"
                     "<g font-size='50%'><rect width='1em' height='1em'/></g>"
                     "<rect font-size='2em' width='1em' height='1'/></g>"
                     "<rect width='10%' height='10%'/>"));
    const std::vector<PlacedShape> s = shapes(d);
    ASSERT_EQ(s.size(), 4u);
    EXPECT_NEAR(doc_bounds(s[0]).right, 40.0f, kEps);
    EXPECT_NEAR(doc_bounds(s[0]).bottom, 10.0f, kEps);  // ex = em / 2.
    EXPECT_NEAR(doc_bounds(s[1]).right, 10.0f, kEps);   // 50% of the inherited 20.
    EXPECT_NEAR(doc_bounds(s[2]).right, 40.0f, kEps);   // 2em of the parent's 20, then 1em.
    EXPECT_NEAR(doc_bounds(s[3]).right, 20.0f, kEps);   // 10% of the 200 wide viewport.
    EXPECT_NEAR(doc_bounds(s[3]).bottom, 10.0f, kEps);  // 10% of the 100 high viewport.
}

// ------------------------------------------------------------------------- source positions

// Node::source is the start tag of the element each node was made from (line and column read
// off the text below, 1-based).
TEST(SvgSource, NodesCarryTheirElementsPositions) {
    const SvgDocument d = parse_ok(
        "<svg xmlns='http://www.w3.org/2000/svg' xmlns:xlink='http://www.w3.org/1999/xlink' "
        "width='200' height='100'>\n"
        "  <rect id='r' width='10' height='10'/>\n"
        "  <g opacity='0.5'>\n"
        "    <circle cx='5' cy='5' r='4' transform='translate(1 1)'/>\n"
        "  </g>\n"
        "  <use xlink:href='#r' x='20'/>\n"
        "  <rect width='5' height='5' clip-path='url(#c)'/>\n"
        "  <clipPath id='c'>\n"
        "    <circle r='3'/>\n"
        "  </clipPath>\n"
        "  <image width='4' height='4' href=\"data:image/svg+xml,%3Csvg "
        "xmlns='http://www.w3.org/2000/svg' width='4' height='4'%3E%3Crect width='4' "
        "height='4'/%3E%3C/svg%3E\"/>\n"
        "</svg>\n");
    const auto at = [](const Node& n) { return std::make_pair(n.source.line, n.source.column); };
    using P = std::pair<int, int>;
    const std::vector<Node>& top = d.scene.root.children;
    ASSERT_EQ(top.size(), 5u);
    // A shape.
    ASSERT_TRUE(std::holds_alternative<Shape>(top[0].item));
    EXPECT_EQ(at(top[0]), P(2, 3));
    // A group, and a shape's transform group with the shape in it.
    const auto* g = std::get_if<Group>(&top[1].item);
    ASSERT_TRUE(g != nullptr);
    EXPECT_EQ(at(top[1]), P(3, 3));
    ASSERT_EQ(g->children.size(), 1u);
    EXPECT_EQ(at(g->children[0]), P(4, 5));
    const auto* moved = std::get_if<Group>(&g->children[0].item);
    ASSERT_TRUE(moved != nullptr && moved->children.size() == 1u);
    EXPECT_EQ(at(moved->children[0]), P(4, 5));
    // A use: its group at the use, the instance at the element it copies.
    const auto* use = std::get_if<Group>(&top[2].item);
    ASSERT_TRUE(use != nullptr && use->children.size() == 1u);
    EXPECT_EQ(at(top[2]), P(6, 3));
    EXPECT_EQ(at(use->children[0]), P(2, 3));
    // A clipped shape: the clip's group at the element, the clip content at its own element.
    const auto* clipped = std::get_if<Group>(&top[3].item);
    ASSERT_TRUE(clipped != nullptr && clipped->clip != nullptr);
    EXPECT_EQ(at(top[3]), P(7, 3));
    ASSERT_EQ(clipped->children.size(), 1u);
    EXPECT_EQ(at(clipped->children[0]), P(7, 3));
    const Group& clip_content = *clipped->clip->content;
    ASSERT_EQ(clip_content.children.size(), 1u);
    EXPECT_EQ(at(clip_content.children[0]), P(9, 5));
    // An image: its groups at the element; the nodes of the image's own document unknown
    // (their lines are not this file's).
    const auto* image = std::get_if<Group>(&top[4].item);
    ASSERT_TRUE(image != nullptr && image->children.size() == 1u);
    EXPECT_EQ(at(top[4]), P(11, 3));
    EXPECT_EQ(at(image->children[0]), P(11, 3));
    const auto* placed = std::get_if<Group>(&image->children[0].item);
    ASSERT_TRUE(placed != nullptr && !placed->children.empty());
    const auto* nested = std::get_if<Group>(&placed->children[0].item);
    ASSERT_TRUE(nested != nullptr && !nested->children.empty());
    EXPECT_EQ(at(nested->children[0]), P(0, 0));
}

TEST(SvgSource, ColumnsOnOneLine) {
    // A minified document: different elements on one line keep their own columns.
    const SvgDocument d = parse_ok(
        "<svg xmlns='http://www.w3.org/2000/svg' width='20' height='20'><rect width='1' "
        "height='1'/><g><circle r='1'/></g></svg>");
    const std::vector<Node>& top = d.scene.root.children;
    ASSERT_EQ(top.size(), 2u);
    EXPECT_EQ(top[0].source.line, 1);
    EXPECT_EQ(top[0].source.column, 64);
    EXPECT_EQ(top[1].source.column, 92);
    const Group& g = std::get<Group>(top[1].item);
    ASSERT_EQ(g.children.size(), 1u);
    EXPECT_EQ(g.children[0].source.line, 1);
    EXPECT_EQ(g.children[0].source.column, 95);
}

// ------------------------------------------------------------------------- hostile input

TEST(SvgHardening, NonFiniteAndHugeNumbersAreIgnored) {
    SvgDocument d =
        parse_ok(doc("<rect x='nan' y='1e400' width='inf' height='10'/>"
                     "<rect width='1e38in' height='5'/>"
                     "<rect width='5' height='5' transform='scale(1e300)'/>"
                     "<svg width='1e39' viewBox='0 0 1e300 1'/>"
                     "<circle r='5' stroke-width='1e999' stroke='red'/>"));
    for (const PlacedShape& s : shapes(d)) {
        const Rect r = doc_bounds(s);
        EXPECT_TRUE(std::isfinite(r.left) && std::isfinite(r.right) && std::isfinite(r.top) &&
                    std::isfinite(r.bottom));
    }
    EXPECT_FALSE(d.diagnostics.empty());
}

TEST(SvgHardening, MalformedUtf8IsAParseError) {
    Result<SvgDocument> r = parse_svg(doc("<rect id='\xff\xfe' width='1' height='1'/>"));
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::kParse);
}

TEST(SvgHardening, DeepXmlNestingIsAnErrorNotACrash) {
    std::string body;
    for (int i = 0; i < 3000; ++i) body += "<g>";
    for (int i = 0; i < 3000; ++i) body += "</g>";
    EXPECT_FALSE(parse_svg(doc(body)).ok());
}

TEST(SvgHardening, OverlongPathDataIsSkippedWithADiagnostic) {
    // 9 MiB: over the 8 MiB path limit, under libxml2's 10,000,000-byte attribute limit.
    const std::string d = "M0 0 L1 1" + std::string(std::size_t{9} << 20, ' ');
    SvgDocument doc_ = parse_ok(doc("<path d='" + d + "' stroke='black'/>"));
    EXPECT_TRUE(shapes(doc_).empty());
    EXPECT_TRUE(has_diagnostic(doc_, "path data longer than"));
}

TEST(SvgFixtures, StructureFixtureRendersEverySupportedPart) {
    Result<SvgDocument> r = load_svg(std::string(VELLUM_FIXTURES_DIR) + "/svg/structure.svg");
    ASSERT_TRUE(r.ok()) << r.error().message;
    const std::vector<PlacedShape> s = shapes(*r);
    // Two tile instances, #special, the badge circle, the nested svg's rect, the switch's rect.
    ASSERT_EQ(s.size(), 6u);
    EXPECT_NEAR(fill_of(s[0]).g, 128.0f / 255.0f, kColorEps);  // .tile from the sheet.
    // Selectors match the original tree: the template is the first child of defs.
    EXPECT_TRUE(s[0].shape->stroke.has_value());
    EXPECT_FALSE(s[2].shape->stroke.has_value());
    EXPECT_NEAR(doc_bounds(s[1]).left, 20.0f, kEps);           // x = 1em at font-size 20.
    EXPECT_NEAR(fill_of(s[2]).b, 1.0f, kColorEps);             // !important over style="".
    EXPECT_NEAR(doc_bounds(s[4]).right, 75.0f, kEps);          // 50% of the 10-wide viewBox.
    EXPECT_NEAR(fill_of(s[5]).b, 128.0f / 255.0f, kColorEps);  // teal, the switch's fallback.
    for (const PlacedShape& p : s) EXPECT_GT(fill_of(p).a, 0.0f);
    for (const PlacedShape& p : s) EXPECT_LT(fill_of(p).r, 0.99f);  // No red anywhere.
}

}  // namespace
}  // namespace vellum
