// SVG paint servers (svg/src/paint_server.cpp): the paints the reader builds for gradients and
// patterns — href inheritance and its cycles, url() fallbacks, units — and Cairo probes of a
// few of them.

#include <gtest/gtest.h>

#include <string>
#include <variant>

#include "paint_server.h"
#include "vellum/cairo_ref/cairo_renderer.h"
#include "vellum/svg/svg.h"

namespace vellum {
namespace {

// Float coordinates built from small exact inputs through double transforms.
constexpr float kEps = 1e-4f;

SvgDocument parse(const std::string& body, const std::string& size = "200") {
    const std::string text =
        "<svg xmlns='http://www.w3.org/2000/svg' "
        "xmlns:xlink='http://www.w3.org/1999/xlink' width='" +
        size + "' height='" + size + "'>" + body + "</svg>";
    auto doc = parse_svg(text, {});
    EXPECT_TRUE(doc.ok()) << (doc.ok() ? "" : doc.error().message);
    return doc.ok() ? std::move(*doc) : SvgDocument{};
}

// The n-th shape in document order (groups entered).
const Shape* find_shape(const Group& g, int& n) {
    for (const Node& node : g.children) {
        if (const auto* s = std::get_if<Shape>(&node.item)) {
            if (n-- == 0) return s;
        } else if (const auto* c = std::get_if<Group>(&node.item)) {
            if (const Shape* s2 = find_shape(*c, n)) return s2;
        }
    }
    return nullptr;
}

const Shape& shape(const SvgDocument& doc, int index = 0) {
    static const Shape kNone;
    int n = index;
    const Shape* s = find_shape(doc.scene.root, n);
    EXPECT_NE(s, nullptr) << "no shape " << index;
    return s != nullptr ? *s : kNone;
}

template <typename T>
const T& fill_as(const SvgDocument& doc, int index = 0) {
    static const T kEmpty{};
    const Shape& s = shape(doc, index);
    EXPECT_TRUE(s.fill.has_value());
    if (!s.fill) return kEmpty;
    const T* p = std::get_if<T>(&s.fill->paint);
    EXPECT_NE(p, nullptr) << "paint index " << s.fill->paint.index();
    return p != nullptr ? *p : kEmpty;
}

bool mentions(const SvgDocument& doc, const std::string& what) {
    for (const Diagnostic& d : doc.diagnostics) {
        if (d.message.find(what) != std::string::npos) return true;
    }
    return false;
}

void expect_point(Point got, Point want) {
    EXPECT_NEAR(got.x, want.x, kEps);
    EXPECT_NEAR(got.y, want.y, kEps);
}

constexpr const char* kStops =
    "<stop offset='0' stop-color='red'/><stop offset='1' "
    "stop-color='blue'/>";

TEST(PaintServerReference, Parses) {
    auto r = detail::parse_paint_reference(" url( '#a b' ) green ");
    ASSERT_TRUE(r.has_value());
    EXPECT_EQ(r->id, "a b");
    EXPECT_EQ(r->fallback, "green");
    EXPECT_FALSE(detail::parse_paint_reference("red").has_value());
    EXPECT_FALSE(detail::parse_paint_reference("url(#a").has_value());
    EXPECT_EQ(detail::parse_paint_reference("url(other.svg#a)")->id, "");
}

TEST(SvgGradient, BoundingBoxDefaultsMapOntoTheBox) {
    const SvgDocument doc = parse(std::string("<linearGradient id='g'>") + kStops +
                                  "</linearGradient><rect x='10' y='20' width='100' "
                                  "height='50' fill='url(#g)'/>");
    const auto& g = fill_as<LinearGradient>(doc);
    EXPECT_EQ(g.common.units, PaintUnits::kUserSpace);  // resolved by the reader
    // SVG stops interpolate straight, as browsers and resvg do (not the library default).
    EXPECT_EQ(g.common.interpolation, ColorInterpolation::kStraight);
    // Defaults x1 = 0, x2 = 100 %: across the box.
    expect_point(g.common.transform.map(g.start), {10, 20});
    expect_point(g.common.transform.map(g.end), {110, 20});
    ASSERT_EQ(g.common.stops.size(), 2u);
    EXPECT_EQ(g.common.stops[1].color, (Color{0, 0, 1, 1}));
}

TEST(SvgGradient, UserSpacePercentagesUseTheViewport) {
    const SvgDocument doc = parse(std::string("<linearGradient id='g' "
                                              "gradientUnits='userSpaceOnUse' x1='10%' "
                                              "x2='50%' gradientTransform='translate(5 0)'>") +
                                  kStops +
                                  "</linearGradient><rect width='10' height='10' "
                                  "fill='url(#g)'/>");
    const auto& g = fill_as<LinearGradient>(doc);
    EXPECT_NEAR(g.start.x, 20, kEps);
    EXPECT_NEAR(g.end.x, 100, kEps);
    expect_point(g.common.transform.map({0, 0}), {5, 0});
}

TEST(SvgGradient, HrefChainsInheritAttributesAndStops) {
    const SvgDocument doc =
        parse(std::string("<linearGradient id='a' x1='0.25' spreadMethod='reflect'>") + kStops +
              "</linearGradient><linearGradient id='b' xlink:href='#a' x2='0.5'/>"
              "<rect width='100' height='100' fill='url(#b)'/>");
    const auto& g = fill_as<LinearGradient>(doc);
    EXPECT_EQ(g.common.spread, Spread::kReflect);
    EXPECT_EQ(g.common.stops.size(), 2u);
    // In user units on the 100 × 100 box.
    expect_point(g.common.transform.map(g.start), {25, 0});
    expect_point(g.common.transform.map(g.end), {50, 0});
}

TEST(SvgGradient, RadialInheritsCommonAttributesFromLinear) {
    const SvgDocument doc =
        parse(std::string("<linearGradient id='a' gradientUnits='userSpaceOnUse' x1='7' "
                          "spreadMethod='repeat'>") +
              kStops +
              "</linearGradient><radialGradient id='b' href='#a' cx='30' cy='40' r='20' fx='35'/>"
              "<rect width='100' height='100' fill='url(#b)'/>");
    const auto& g = fill_as<RadialGradient>(doc);
    EXPECT_EQ(g.common.spread, Spread::kRepeat);
    EXPECT_EQ(g.common.stops.size(), 2u);
    expect_point(g.center, {30, 40});
    EXPECT_NEAR(g.radius, 20, kEps);
    expect_point(g.focal, {35, 40});  // fy defaults to cy
    EXPECT_NEAR(g.focal_radius, 0, kEps);
}

TEST(SvgGradient, HrefCyclesEndTheChain) {
    const SvgDocument doc = parse(std::string("<linearGradient id='a' href='#b'>") + kStops +
                                  "</linearGradient><linearGradient id='b' href='#a' x1='0.5'/>"
                                  "<linearGradient id='c' href='#c'>" +
                                  kStops +
                                  "</linearGradient><rect width='100' height='100' fill='url(#b)'/>"
                                  "<rect width='100' height='100' fill='url(#c)'/>");
    const auto& g = fill_as<LinearGradient>(doc, 0);
    EXPECT_EQ(g.common.stops.size(), 2u);  // b → a: a's stops, b's x1
    expect_point(g.common.transform.map(g.start), {50, 0});
    EXPECT_EQ(fill_as<LinearGradient>(doc, 1).common.stops.size(), 2u);
    EXPECT_TRUE(mentions(doc, "recursive href"));
}

TEST(SvgGradient, StopsFromStyleSheetStyleAndCurrentColor) {
    const SvgDocument doc = parse(
        "<style>stop.s { stop-color: lime }</style>"
        "<linearGradient id='g' color='yellow'>"
        "<stop class='s' offset='0'/>"
        "<stop offset='50%' style='stop-color: blue; stop-opacity: 0.5'/>"
        "<stop offset='2' stop-color='currentColor'/>"
        "<stop offset='0.1'/></linearGradient>"
        "<rect width='100' height='100' fill='url(#g)'/>");
    const auto& g = fill_as<LinearGradient>(doc);
    ASSERT_EQ(g.common.stops.size(), 4u);
    EXPECT_EQ(g.common.stops[0].color, (Color{0, 1, 0, 1}));
    EXPECT_EQ(g.common.stops[1].color, (Color{0, 0, 1, 0.5f}));
    EXPECT_EQ(g.common.stops[2].color, (Color{1, 1, 0, 1}));
    EXPECT_EQ(g.common.stops[3].color, Color::black());  // no stop-color: black
    // Offsets as written (normalize_stops clamps and orders them later).
    EXPECT_NEAR(g.common.stops[1].offset, 0.5f, kEps);
    EXPECT_NEAR(g.common.stops[2].offset, 2.0f, kEps);
}

TEST(SvgGradient, OneStopIsSolidAndNoStopsUsesTheFallback) {
    const SvgDocument doc = parse(
        "<linearGradient id='one'><stop offset='0.3' stop-color='red' stop-opacity='0.5'/>"
        "</linearGradient><linearGradient id='none'/>"
        "<rect width='10' height='10' fill='url(#one)'/>"
        "<rect width='10' height='10' fill='url(#none) green' stroke='url(#none)'/>");
    EXPECT_EQ(fill_as<SolidPaint>(doc, 0).color, (Color{1, 0, 0, 0.5f}));
    EXPECT_EQ(fill_as<SolidPaint>(doc, 1).color, Color::from_rgba8(0, 128, 0));
    EXPECT_FALSE(shape(doc, 1).stroke.has_value());  // no stops, no fallback: none
}

TEST(SvgGradient, InvalidReferences) {
    const SvgDocument doc =
        parse(std::string("<rect id='r' width='5' height='5'/>") +
              "<rect width='10' height='10' fill='url(#missing) blue'/>"
              "<rect width='10' height='10' fill='url(#missing)' stroke='red'/>"
              "<rect width='10' height='10' fill='url(#r) blue' stroke='red'/>");
    EXPECT_EQ(fill_as<SolidPaint>(doc, 1).color, (Color{0, 0, 1, 1}));  // missing: fallback
    EXPECT_FALSE(shape(doc, 2).fill.has_value());  // missing, no fallback: none
    EXPECT_FALSE(shape(doc, 3).fill.has_value());  // not a paint server: none
    EXPECT_TRUE(mentions(doc, "'#missing' is missing"));
}

TEST(SvgGradient, BoundingBoxUnitsOnALineUseTheFallback) {
    const SvgDocument doc = parse(std::string("<linearGradient id='g'>") + kStops +
                                  "</linearGradient>"
                                  "<line x1='0' y1='5' x2='50' y2='5' stroke='url(#g) green'/>"
                                  "<path d='M0 5 H50' stroke='url(#g)' fill='blue'/>");
    const Shape& a = shape(doc, 0);
    ASSERT_TRUE(a.stroke.has_value());
    EXPECT_EQ(std::get<SolidPaint>(a.stroke->paint).color, Color::from_rgba8(0, 128, 0));
    EXPECT_FALSE(shape(doc, 1).stroke.has_value());
}

TEST(SvgPattern, BoundingBoxTileAndContentUnits) {
    const SvgDocument doc = parse(
        "<pattern id='p' x='0.1' width='0.5' height='0.5' patternContentUnits='objectBoundingBox'"
        " patternTransform='scale(2)'><rect width='0.2' height='0.2'/></pattern>"
        "<rect x='10' y='20' width='100' height='50' fill='url(#p)'/>");
    const auto& p = fill_as<ScenePattern>(doc);
    EXPECT_NEAR(p.tile.left, 20, kEps);  // 10 + 0.1 · 100
    EXPECT_NEAR(p.tile.top, 20, kEps);
    EXPECT_NEAR(p.tile.width(), 50, kEps);
    EXPECT_NEAR(p.tile.height(), 25, kEps);
    EXPECT_EQ(p.transform, Transform::scale(2, 2));
    ASSERT_NE(p.content, nullptr);
    // Content from the tile's corner, scaled by the box size (not offset by its origin).
    expect_point(p.content->transform.map({1, 1}), {120, 70});
}

TEST(SvgPattern, ViewBoxAndHrefInheritance) {
    const SvgDocument doc = parse(
        "<pattern id='a' patternUnits='userSpaceOnUse' width='20' height='10' "
        "viewBox='0 0 2 1'><rect width='1' height='1'/></pattern>"
        "<pattern id='b' href='#a' x='5'/>"
        "<rect width='100' height='100' fill='url(#b)'/>");
    const auto& p = fill_as<ScenePattern>(doc);
    EXPECT_NEAR(p.tile.left, 5, kEps);
    EXPECT_NEAR(p.tile.width(), 20, kEps);
    ASSERT_NE(p.content, nullptr);
    EXPECT_EQ(p.content->children.size(), 1u);  // children inherited from a
    // viewBox 2 × 1 onto 20 × 10, from the corner (5, 0).
    expect_point(p.content->transform.map({2, 1}), {25, 10});
}

TEST(SvgPattern, ZeroSizeOrNoChildrenPaintsNothing) {
    const SvgDocument doc = parse(
        "<pattern id='a' width='0.5'><rect width='1' height='1'/></pattern>"
        "<pattern id='b' width='0.5' height='0.5'/>"
        "<rect width='10' height='10' fill='url(#a)' stroke='red'/>"
        "<rect width='10' height='10' fill='url(#b)' stroke='red'/>");
    EXPECT_FALSE(shape(doc, 0).fill.has_value());
    EXPECT_FALSE(shape(doc, 1).fill.has_value());
}

TEST(SvgPattern, NestedAndRecursivePatterns) {
    const SvgDocument doc = parse(
        "<pattern id='inner' width='0.5' height='0.5'><rect width='1' height='1'/></pattern>"
        "<pattern id='outer' patternUnits='userSpaceOnUse' width='10' height='10'>"
        "<rect width='5' height='5' fill='url(#inner)'/></pattern>"
        "<pattern id='self' patternUnits='userSpaceOnUse' width='10' height='10'>"
        "<rect width='5' height='5' fill='url(#self)' stroke='green'/></pattern>"
        "<rect width='100' height='100' fill='url(#outer)'/>"
        "<rect width='100' height='100' fill='url(#self)'/>");
    const auto& outer = fill_as<ScenePattern>(doc, 0);
    ASSERT_NE(outer.content, nullptr);
    ASSERT_EQ(outer.content->children.size(), 1u);
    const Shape* child = std::get_if<Shape>(&outer.content->children[0].item);
    ASSERT_NE(child, nullptr);
    ASSERT_TRUE(child->fill.has_value());
    const auto* inner = std::get_if<ScenePattern>(&child->fill->paint);
    ASSERT_NE(inner, nullptr);
    EXPECT_NEAR(inner->tile.width(), 2.5f, kEps);  // half of the 5 × 5 child's box
    // The self-reference is dropped (usvg's repair): the child keeps its stroke only.
    const auto& self = fill_as<ScenePattern>(doc, 1);
    ASSERT_NE(self.content, nullptr);
    const Shape* s = std::get_if<Shape>(&self.content->children.at(0).item);
    ASSERT_NE(s, nullptr);
    EXPECT_FALSE(s->fill.has_value());
    EXPECT_TRUE(s->stroke.has_value());
}

TEST(SvgPattern, ChainsOfPatternsBuildEachContentOnce) {
    // 20 patterns, each with 4 children painted with the next: 4^20 shapes if every reference
    // rebuilt its pattern's children, past the element limit; built once each, it parses.
    std::string body;
    for (int i = 0; i < 20; ++i) {
        const std::string next = i + 1 < 20 ? "url(#p" + std::to_string(i + 1) + ")" : "red";
        body += "<pattern id='p" + std::to_string(i) +
                "' patternUnits='userSpaceOnUse' width='10' height='10'>";
        for (int k = 0; k < 4; ++k) {
            body +=
                "<rect x='" + std::to_string(k) + "' width='1' height='1' fill='" + next + "'/>";
        }
        body += "</pattern>";
    }
    body += "<rect width='100' height='100' fill='url(#p0)'/>";
    const SvgDocument doc = parse(body);
    EXPECT_EQ(fill_as<ScenePattern>(doc).tile.width(), 10.0f);
}

TEST(SvgPaint, RendersThroughCairo) {
    // userSpaceOnUse red → blue across 0..100; pad past the ends. Pixel 0 is t = 0.005.
    const SvgDocument doc = parse(
        std::string("<linearGradient id='g' gradientUnits='userSpaceOnUse' x1='0' x2='100'>") +
            kStops + "</linearGradient><rect width='100' height='10' fill='url(#g)'/>",
        "100");
    RenderOptions o;
    o.width_px = 100;
    o.height_px = 100;
    o.background = Color::white();
    CairoRenderer cairo;
    auto px = cairo.render(doc.scene, o);
    ASSERT_TRUE(px.ok());
    // 8-bit ramp evaluation in pixman: ±2.
    EXPECT_NEAR(px->at(0, 5).r, 254, 2);
    EXPECT_NEAR(px->at(99, 5).b, 254, 2);
    EXPECT_NEAR(px->at(50, 5).r, 126, 2);
    EXPECT_EQ(px->at(50, 50), (Rgba8{255, 255, 255, 255}));  // outside the rect
}

}  // namespace
}  // namespace vellum
