#pragma once

#include <memory>
#include <optional>
#include <variant>
#include <vector>

#include "vellum/fill/paint.h"
#include "vellum/vector/path.h"
#include "vellum/vector/stroke.h"
#include "vellum/vector/transform.h"

namespace vellum {

/// How a shape's interior is painted.
struct FillStyle {
    Paint paint;
    /// Default: kNonZero.
    FillRule rule = FillRule::kNonZero;
    /// Multiplies the paint's alpha. Range [0, 1]. Default: 1.
    float opacity = 1.0f;
};

/// How a shape's outline is painted.
struct StrokeFill {
    Paint paint;
    StrokeStyle style;
    /// Multiplies the paint's alpha. Range [0, 1]. Default: 1.
    float opacity = 1.0f;
};

/// A path with an optional fill and an optional stroke, painted fill first (SVG's default
/// paint order). The path is in the coordinates of the enclosing group.
struct Shape {
    std::shared_ptr<const Path> path;
    std::optional<FillStyle> fill;
    std::optional<StrokeFill> stroke;
};

struct Node;

/// A group of nodes with its own transform and opacity. A group with opacity < 1 is composited
/// as an isolated layer (its children blend with each other first), as SVG requires.
struct Group {
    /// Maps the group's coordinates to its parent's. Default: identity.
    Transform transform;
    /// Range [0, 1]. Default: 1.
    float opacity = 1.0f;
    std::vector<Node> children;

    /// True when the group must be rendered into a layer (opacity below 1).
    bool needs_layer() const { return opacity < 1.0f; }
};

/// One element of the scene tree.
struct Node {
    std::variant<Shape, Group> item;
};

/// A document ready to render: a size in user units and a root group. A renderer maps the
/// rectangle [0, width] × [0, height] onto its output through RenderOptions::view.
struct Scene {
    /// The document's size in user units (px). Default: 0 × 0.
    float width = 0.0f;
    float height = 0.0f;
    Group root;
};

}  // namespace vellum
