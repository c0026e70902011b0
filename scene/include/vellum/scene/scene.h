#pragma once

#include <cstdint>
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

}  // namespace vellum

// TextRun (text_run.h) uses FillStyle, StrokeFill and Shape above; the mark tells it they exist.
#define VELLUM_SCENE_STYLES_DEFINED
#include "vellum/scene/text_run.h"

namespace vellum {

struct Node;
struct Group;

/// A coverage mask for a group: `content` is rendered (in the group's own coordinates, after
/// Group::transform) into an isolated layer, and each pixel of the masked group is multiplied
/// by the layer's alpha (kAlpha) or by its luminance times alpha (kLuminance, SVG's
/// linearRGB-free luminance: 0.2125 R + 0.7154 G + 0.0721 B of the straight colour). SVG
/// clipPath is a kAlpha mask of opaque shapes; SVG mask is kLuminance or kAlpha (mask-type).
/// A clip or mask on `content` itself nests (a clip-path on a clipPath, a mask on a mask).
struct Mask {
    enum class Kind : std::uint8_t { kAlpha, kLuminance };
    /// Default: kAlpha.
    Kind kind = Kind::kAlpha;
    /// Null or empty: everything is masked out.
    std::shared_ptr<const Group> content;
};

/// A group of nodes with its own transform, opacity, clip and mask. A group with opacity < 1,
/// a clip or a mask is composited as an isolated layer (its children blend with each other
/// first), as SVG requires: layer × clip × mask × opacity, over what is below.
struct Group {
    /// Maps the group's coordinates to its parent's. Default: identity.
    Transform transform;
    /// Range [0, 1]. Default: 1.
    float opacity = 1.0f;
    /// Applied first. Default: none.
    std::shared_ptr<const Mask> clip;
    /// Applied after the clip. Default: none.
    std::shared_ptr<const Mask> mask;
    std::vector<Node> children;

    /// True when the group must be rendered into a layer.
    bool needs_layer() const { return opacity < 1.0f || clip != nullptr || mask != nullptr; }
};

/// A position in a document, 1-based. 0 means unknown.
struct SourcePos {
    int line = 0;
    int column = 0;
};

/// One element of the scene tree.
struct Node {
    std::variant<Shape, Group, TextRun> item;
    /// Where in its document the node came from: the SVG reader sets it to the start tag of
    /// the element the node was made from (a group made for a transform, an opacity or a clip
    /// names the element too; the nodes of an SVG image's own document stay unknown, their
    /// lines being another file's). Nodes built through the API leave it unknown, and the
    /// renderers ignore it; the work budget names it (WorkReport::first_over_source).
    /// Default: unknown (0:0). The braces keep `Node{item}` free of missing-initializer
    /// warnings.
    SourcePos source{};
};

/// `paint` with PaintUnits::kObjectBoundingBox geometry mapped into user space through
/// `bounds` (the painted shape's bounding box without stroke, SVG's objectBoundingBox), and
/// kUserSpace paints returned as they are. Gradients: transform = bbox · transform (SVG applies
/// gradientTransform inside the bbox mapping). ScenePattern: `tile` mapped to user units;
/// content_units kObjectBoundingBox wraps `content` in a group mapping bbox fractions to user
/// space (translate(left, top) · scale(width, height)). ImagePaint has no units. A gradient
/// that paints one colour (one stop, start == end, radius 0, end angle ≤ start angle) becomes
/// the SolidPaint of its last normalised stop. nullopt when the paint draws nothing: an
/// objectBoundingBox paint on a box of zero width or height (SVG: such a paint is not
/// rendered), a singular paint transform, a gradient without stops, a null or empty image or
/// pattern content, an empty tile.
std::optional<Paint> resolve_paint_units(const Paint& paint, const Rect& bounds);

/// A document ready to render: a size in user units and a root group. A renderer maps the
/// rectangle [0, width] × [0, height] onto its output through RenderOptions::view.
/// Threads: a Scene nobody modifies may be rendered by several threads at once (renderers
/// take it by const reference; its paths, images and fonts are shared immutable objects).
struct Scene {
    /// The document's size in user units (px). Default: 0 × 0.
    float width = 0.0f;
    float height = 0.0f;
    Group root;
    /// Where the size was declared: the SVG reader sets it to the root element's start tag, so
    /// an error about the output size can name FILE:LINE:COL. Default: 0:0 (unknown).
    SourcePos source;
};

}  // namespace vellum
