#pragma once

// Scenes with one degenerate part beside a normal blue square (issue #12): each renderer must
// draw the square, leave the degenerate part out alone (no red) and report it through
// RenderOptions::on_warning with the node's position. Shared by the Cairo tests and the GL
// tests (tests/gl_backend/gl_backend_test.cpp), so both renderers are held to the same rule.

#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "vellum/scene/renderer.h"
#include "vellum/vector/path_builder.h"

namespace vellum::test {

/// 40 × 40 px; the square covers (5..15, 5..15), the degenerate part would cover the rest.
inline constexpr int kDegenerateSize = 40;
/// The position the degenerate node carries.
inline constexpr SourcePos kDegenerateAt{7, 3};

inline std::shared_ptr<const Path> degenerate_rect(float x, float y, float w, float h) {
    return std::make_shared<const Path>(
        *PathBuilder().add_rect(Rect::from_xywh(x, y, w, h)).finish());
}

inline Node degenerate_fill(std::shared_ptr<const Path> path, Paint paint) {
    Shape shape;
    shape.path = std::move(path);
    shape.fill = FillStyle{std::move(paint), FillRule::kNonZero, 1.0f};
    return Node{std::move(shape)};
}

/// The blue square, then `degenerate` (with kDegenerateAt as its position).
inline Scene with_square(Node degenerate) {
    Scene scene;
    scene.width = scene.height = static_cast<float>(kDegenerateSize);
    scene.root.children.push_back(
        degenerate_fill(degenerate_rect(5, 5, 10, 10), SolidPaint{Color{0, 0, 1, 1}}));
    degenerate.source = kDegenerateAt;
    scene.root.children.push_back(std::move(degenerate));
    return scene;
}

/// scale(1e100) holding scale(1e100) (determinant 1e400: past a double) holding an opacity
/// layer and a red rectangle that would cover the canvas. The inner group is the degenerate
/// node; the outer one is ordinary.
inline Scene out_of_range_group() {
    Group inner;
    inner.transform = Transform::scale(1e100, 1e100);
    Group layer;
    layer.opacity = 0.5f;
    layer.children.push_back(
        degenerate_fill(degenerate_rect(-1, -1, 2, 2), SolidPaint{Color{1, 0, 0, 1}}));
    inner.children.push_back(Node{std::move(layer)});
    inner.children.push_back(
        degenerate_fill(degenerate_rect(-1, -1, 2, 2), SolidPaint{Color{1, 0, 0, 1}}));
    Group outer;
    outer.transform = Transform::scale(1e100, 1e100);
    Node inner_node{std::move(inner)};
    inner_node.source = kDegenerateAt;
    outer.children.push_back(std::move(inner_node));
    Scene scene = with_square(Node{std::move(outer)});
    scene.root.children.back().source = SourcePos{};  // only the inner group has a position
    return scene;
}

/// A group whose transform has a NaN entry (an API caller's mistake the SVG reader never
/// makes) over a red rectangle.
inline Scene non_finite_group() {
    Group g;
    g.transform = Transform(1.0, 0.0, 0.0, std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0);
    g.children.push_back(
        degenerate_fill(degenerate_rect(0, 0, 40, 40), SolidPaint{Color{1, 0, 0, 1}}));
    return with_square(Node{std::move(g)});
}

/// A group under scale(0): SVG renders nothing and nobody is warned.
inline Scene singular_group() {
    Group g;
    g.transform = Transform::scale(0.0, 1.0);
    g.children.push_back(
        degenerate_fill(degenerate_rect(0, 0, 40, 40), SolidPaint{Color{1, 0, 0, 1}}));
    return with_square(Node{std::move(g)});
}

/// A 1e-6 px pattern tile filled green all over, painting (20..40, 20..40): the tile's
/// average is green, which both renderers draw (neither leaves it out).
inline Scene tiny_pattern_tile() {
    auto content = std::make_shared<Group>();
    content->children.push_back(
        degenerate_fill(degenerate_rect(0, 0, 1e-6f, 1e-6f), SolidPaint{Color{0, 1, 0, 1}}));
    ScenePattern p;
    p.content = std::move(content);
    p.tile = Rect::from_xywh(0, 0, 1e-6f, 1e-6f);
    return with_square(degenerate_fill(degenerate_rect(20, 20, 20, 20), std::move(p)));
}

/// Empty when `out` shows the blue square and every pixel away from it is white (the
/// background the tests render on): the degenerate part was left out. Else what is wrong.
inline std::string square_alone_failure(const Pixmap& out) {
    const Rgba8 blue{0, 0, 255, 255};
    const Rgba8 white{255, 255, 255, 255};
    if (!(out.at(10, 10) == blue)) return "the square is not drawn";
    for (int y = 0; y < out.height(); ++y) {
        for (int x = 0; x < out.width(); ++x) {
            // One pixel of margin around the square for nothing: its edges are pixel-aligned.
            if (x >= 4 && x < 16 && y >= 4 && y < 16) continue;
            if (!(out.at(x, y) == white)) {
                return "pixel " + std::to_string(x) + "," + std::to_string(y) + " is painted";
            }
        }
    }
    return {};
}

/// Collects warnings from a render.
struct WarningLog {
    std::vector<RenderWarning> warnings;
    RenderWarningFn sink() {
        return [this](const RenderWarning& w) { warnings.push_back(w); };
    }
};

/// Options for kDegenerateSize on white, with the warnings collected by `log`.
inline RenderOptions degenerate_options(WarningLog& log) {
    RenderOptions o;
    o.width_px = o.height_px = kDegenerateSize;
    o.background = Color::white();
    o.on_warning = log.sink();
    return o;
}

}  // namespace vellum::test
