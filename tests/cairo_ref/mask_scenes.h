#pragma once

// Scenes with clips and masks (scene.h's Mask), shared by the Cairo probes
// (cairo_mask_test.cpp) and the GL-against-Cairo comparison (gl_mask_test.cpp). Each is
// 100 × 100 user units on a white background, rendered at 1 px per unit.

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "vellum/scene/scene.h"
#include "vellum/vector/path_builder.h"

namespace vellum::mask_scenes {

inline std::shared_ptr<const Path> rect_path(float x, float y, float w, float h) {
    std::optional<Path> p = PathBuilder().add_rect(Rect::from_xywh(x, y, w, h)).finish();
    return std::make_shared<const Path>(p.value_or(Path{}));
}

inline Node fill(std::shared_ptr<const Path> path, Color color,
                 FillRule rule = FillRule::kNonZero) {
    Shape shape;
    shape.path = std::move(path);
    shape.fill = FillStyle{SolidPaint{color}, rule, 1.0f};
    return Node{std::move(shape)};
}

inline std::shared_ptr<const Mask> mask_of(Mask::Kind kind, std::vector<Node> content,
                                           Transform transform = {}) {
    auto group = std::make_shared<Group>();
    group->transform = transform;
    group->children = std::move(content);
    auto mask = std::make_shared<Mask>();
    mask->kind = kind;
    mask->content = std::move(group);
    return mask;
}

inline Scene wrap(Group g) {
    Scene s;
    s.width = 100;
    s.height = 100;
    s.root.children.push_back(Node{std::move(g)});
    return s;
}

/// A blue square over everything, clipped to [20, 80]², the clip drawn under a translation so
/// the mask content's transform is exercised.
inline Scene clip_edge() {
    Group g;
    g.children.push_back(fill(rect_path(0, 0, 100, 100), Color{0, 0, 1, 1}));
    g.clip = mask_of(Mask::Kind::kAlpha, {fill(rect_path(0, 0, 60, 60), Color::black())},
                     Transform::translate(20, 20));
    return wrap(std::move(g));
}

/// The clip is a square [10, 90]² with a hole [30, 70]² under even-odd: a ring.
inline Scene clip_even_odd() {
    PathBuilder b;
    b.add_rect(Rect::from_xywh(10, 10, 80, 80)).add_rect(Rect::from_xywh(30, 30, 40, 40));
    std::optional<Path> ring = b.finish();
    Group g;
    g.children.push_back(fill(rect_path(0, 0, 100, 100), Color{0, 0, 1, 1}));
    g.clip = mask_of(Mask::Kind::kAlpha, {fill(std::make_shared<const Path>(ring.value_or(Path{})),
                                               Color::black(), FillRule::kEvenOdd)});
    return wrap(std::move(g));
}

/// A luminance mask of three columns: white [0, 30), grey #808080 [30, 70), black [70, 100).
inline Scene luminance() {
    Group g;
    g.children.push_back(fill(rect_path(0, 0, 100, 100), Color{0, 0, 1, 1}));
    const float grey = 128.0f / 255.0f;
    g.mask = mask_of(Mask::Kind::kLuminance,
                     {fill(rect_path(0, 0, 30, 100), Color::white()),
                      fill(rect_path(30, 0, 40, 100), Color{grey, grey, grey, 1}),
                      fill(rect_path(70, 0, 30, 100), Color::black())});
    return wrap(std::move(g));
}

/// An alpha mask: red at alpha 0.5 on the left half (colour ignored), nothing on the right.
inline Scene alpha_mask() {
    Group g;
    g.children.push_back(fill(rect_path(0, 0, 100, 100), Color{0, 0, 1, 1}));
    g.mask = mask_of(Mask::Kind::kAlpha, {fill(rect_path(0, 0, 50, 100), Color{1, 0, 0, 0.5f})});
    return wrap(std::move(g));
}

/// Clips nested two ways: a group clipped to x ∈ [0, 60) holding a group clipped to
/// x ∈ [40, 100), and a clip whose content has a clip of its own (y ∈ [0, 50) ∩ y ∈ [30, 100)),
/// so blue shows only in [40, 60) × [30, 50).
inline Scene nested_clip() {
    Group inner;
    inner.children.push_back(fill(rect_path(0, 0, 100, 100), Color{0, 0, 1, 1}));
    inner.clip = mask_of(Mask::Kind::kAlpha, {fill(rect_path(40, 0, 60, 100), Color::black())});
    auto clip_content = std::make_shared<Group>();
    clip_content->children.push_back(fill(rect_path(0, 0, 100, 50), Color::black()));
    clip_content->clip =
        mask_of(Mask::Kind::kAlpha, {fill(rect_path(0, 30, 100, 70), Color::black())});
    auto vertical = std::make_shared<Mask>();
    vertical->content = std::move(clip_content);
    Group middle;
    middle.children.push_back(Node{std::move(inner)});
    middle.clip = std::move(vertical);
    Group outer;
    outer.children.push_back(Node{std::move(middle)});
    outer.clip = mask_of(Mask::Kind::kAlpha, {fill(rect_path(0, 0, 60, 100), Color::black())});
    return wrap(std::move(outer));
}

/// Clip, mask and opacity together: layer × clip × mask × opacity. The clip keeps x < 50, the
/// luminance mask is white, the group opacity 0.5.
inline Scene clip_mask_opacity() {
    Group g;
    g.opacity = 0.5f;
    g.children.push_back(fill(rect_path(0, 0, 100, 100), Color{0, 0, 1, 1}));
    g.clip = mask_of(Mask::Kind::kAlpha, {fill(rect_path(0, 0, 50, 100), Color::black())});
    g.mask = mask_of(Mask::Kind::kLuminance, {fill(rect_path(0, 0, 100, 100), Color::white())});
    return wrap(std::move(g));
}

/// A clip with no content: nothing of the group shows.
inline Scene empty_clip() {
    Group g;
    g.children.push_back(fill(rect_path(0, 0, 100, 100), Color{0, 0, 1, 1}));
    g.clip = std::make_shared<Mask>();
    return wrap(std::move(g));
}

struct NamedScene {
    std::string name;
    Scene (*make)();
};

/// Every scene above, for the GL comparison.
inline std::vector<NamedScene> all() {
    return {{"clip_edge", clip_edge},     {"clip_even_odd", clip_even_odd},
            {"luminance", luminance},     {"alpha_mask", alpha_mask},
            {"nested_clip", nested_clip}, {"clip_mask_opacity", clip_mask_opacity},
            {"empty_clip", empty_clip}};
}

}  // namespace vellum::mask_scenes
