// Hit testing (hit_test.h): the scene walked top to bottom (last child first), each group
// entered only where its clip and mask cover the point, each node tested in its own
// coordinates with the point mapped back through the inverse of its transform, so fills are
// the exact winding test and strokes the stroker's outline at the node's own scale.

#include "vellum/scene/hit_test.h"

#include <algorithm>
#include <variant>

#include "vellum/vector/contains.h"

namespace vellum {
namespace {

// True when `paint` can put colour on the page (at least some pixel with alpha > 0).
bool paint_visible(const Paint& paint) {
    if (const auto* solid = std::get_if<SolidPaint>(&paint)) return solid->color.a > 0.0f;
    if (const auto* image = std::get_if<ImagePaint>(&paint)) {
        return image->image != nullptr && image->image->width() > 0 && image->image->height() > 0 &&
               image->opacity > 0.0f;
    }
    return true;
}

struct NodeHit {
    HitPart part = HitPart::kFill;
    const Paint* paint = nullptr;
};

class HitTester {
  public:
    HitTester(Point point, const HitTestOptions& options)
        : point_(point), tolerance_(options.tolerance) {}

    // The topmost hit in `group` (whose parent maps to the document by `parent`), its index
    // path appended to `path` in reverse (innermost first).
    std::optional<HitResult> group(const Group& g, const Transform& parent) {
        if (!(g.opacity > 0.0f)) return std::nullopt;
        const Transform t = parent * g.transform;
        if (g.clip != nullptr && !mask_covers(*g.clip, t)) return std::nullopt;
        if (g.mask != nullptr && !mask_covers(*g.mask, t)) return std::nullopt;
        for (std::size_t i = g.children.size(); i-- > 0;) {
            const Node& child = g.children[i];
            std::optional<HitResult> hit;
            if (const auto* sub = std::get_if<Group>(&child.item)) {
                hit = group(*sub, t);
            } else if (std::optional<NodeHit> h = leaf(child, t)) {
                hit = HitResult{&child, {}, h->part, t};
                last_paint_ = h->paint;
            }
            if (hit) {
                hit->path.push_back(i);
                return hit;
            }
        }
        return std::nullopt;
    }

  private:
    std::optional<NodeHit> leaf(const Node& node, const Transform& t) const {
        if (const auto* s = std::get_if<Shape>(&node.item)) {
            return painted(s->path.get(), s->fill, s->stroke, t);
        }
        if (const auto* run = std::get_if<TextRun>(&node.item)) {
            // The glyph outlines, filled nonzero and stroked as a Shape would be.
            return painted(run->outline.get(), run->fill, run->stroke, t);
        }
        return std::nullopt;
    }

    // The part of a path painted with `fill` and `stroke` that holds the point.
    std::optional<NodeHit> painted(const Path* path, const std::optional<FillStyle>& fill,
                                   const std::optional<StrokeFill>& stroke,
                                   const Transform& t) const {
        if (path == nullptr) return std::nullopt;
        const std::optional<Transform> back = t.inverted();
        if (!back) return std::nullopt;  // A singular transform draws nothing.
        const Point p = back->map(point_);
        // The stroke is painted over the fill, so it is the topmost part where both are.
        if (stroke && stroke->opacity > 0.0f && paint_visible(stroke->paint)) {
            const double scale = t.max_scale();
            const float local =
                scale > 0.0 ? static_cast<float>(double{tolerance_} / scale) : tolerance_;
            if (stroke_contains(*path, stroke->style, p, local)) {
                return NodeHit{HitPart::kStroke, &stroke->paint};
            }
        }
        if (fill && fill->opacity > 0.0f && paint_visible(fill->paint) &&
            path->contains(p, fill->rule)) {
            return NodeHit{HitPart::kFill, &fill->paint};
        }
        return std::nullopt;
    }

    // True when `mask`, on a group mapped to the document by `t`, lets the point through.
    bool mask_covers(const Mask& mask, const Transform& t) {
        if (mask.content == nullptr) return false;
        HitTester inner(point_, HitTestOptions{tolerance_});
        if (!inner.group(*mask.content, t)) return false;
        if (mask.kind == Mask::Kind::kLuminance && inner.last_paint_ != nullptr) {
            if (const auto* solid = std::get_if<SolidPaint>(inner.last_paint_)) {
                const Color& c = solid->color;
                return 0.2125f * c.r + 0.7154f * c.g + 0.0721f * c.b > 0.0f;
            }
        }
        return true;
    }

    Point point_;
    float tolerance_;
    // The paint of the part the last successful leaf test hit (for luminance masks).
    const Paint* last_paint_ = nullptr;
};

}  // namespace

std::optional<HitResult> hit_test(const Group& group, Point point, const HitTestOptions& options) {
    std::optional<HitResult> hit = HitTester(point, options).group(group, Transform{});
    if (hit) std::reverse(hit->path.begin(), hit->path.end());
    return hit;
}

std::optional<HitResult> hit_test(const Scene& scene, Point point, const HitTestOptions& options) {
    return hit_test(scene.root, point, options);
}

}  // namespace vellum
