#include "vellum/scene/canvas.h"

#include <memory>
#include <utility>

namespace vellum {

Canvas::Canvas(float width, float height) {
    scene_.width = width;
    scene_.height = height;
}

void Canvas::save() { stack_.push_back(Frame{Group{}, transform_, false}); }

void Canvas::save_layer(float opacity) {
    Frame frame{Group{}, transform_, true};
    frame.group.opacity = opacity;
    stack_.push_back(std::move(frame));
}

void Canvas::restore() {
    if (stack_.empty()) return;
    Frame frame = std::move(stack_.back());
    stack_.pop_back();
    transform_ = frame.transform;
    if (frame.is_layer) current_group().children.push_back(Node{std::move(frame.group)});
}

void Canvas::translate(float dx, float dy) { concat(Transform::translate(dx, dy)); }
void Canvas::scale(float sx, float sy) { concat(Transform::scale(sx, sy)); }
void Canvas::rotate(float angle_rad) { concat(Transform::rotate(angle_rad)); }
void Canvas::concat(const Transform& t) { transform_ = transform_ * t; }
const Transform& Canvas::transform() const { return transform_; }

Group& Canvas::current_group() {
    // The innermost open layer collects; plain saves only scope the transform.
    for (auto it = stack_.rbegin(); it != stack_.rend(); ++it) {
        if (it->is_layer) return it->group;
    }
    return scene_.root;
}

void Canvas::fill(const Path& path, const Paint& paint, FillRule rule) {
    Shape shape;
    shape.path = std::make_shared<const Path>(path);
    shape.fill = FillStyle{paint, rule, 1.0f};
    draw(std::move(shape));
}

void Canvas::stroke(const Path& path, const Paint& paint, const StrokeStyle& style) {
    Shape shape;
    shape.path = std::make_shared<const Path>(path);
    shape.stroke = StrokeFill{paint, style, 1.0f};
    draw(std::move(shape));
}

void Canvas::draw(Shape shape) {
    // Shapes are recorded in document space relative to the innermost layer, whose own
    // transform is identity: the current transform is baked into a wrapping group only when
    // it is not the identity, keeping scenes from the common untransformed case flat.
    Group& parent = current_group();
    if (transform_.is_identity()) {
        parent.children.push_back(Node{std::move(shape)});
        return;
    }
    Group wrapper;
    wrapper.transform = transform_;
    wrapper.children.push_back(Node{std::move(shape)});
    parent.children.push_back(Node{std::move(wrapper)});
}

Scene Canvas::finish() {
    while (!stack_.empty()) restore();
    transform_ = Transform{};
    Scene out = std::move(scene_);
    scene_ = Scene{};
    scene_.width = out.width;
    scene_.height = out.height;
    return out;
}

}  // namespace vellum
