#include "vellum/scene/canvas.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <utility>

#include "vellum/vector/path_builder.h"

namespace vellum {
namespace {

text::ShapeOptions shape_options(float size, const TextOptions& options) {
    text::ShapeOptions out;
    out.size_px = size;
    out.kerning = options.kerning;
    out.ligatures = options.ligatures;
    out.features = options.features;
    out.letter_spacing_px = options.letter_spacing;
    out.word_spacing_px = options.word_spacing;
    out.direction = options.direction;
    out.language = options.language;
    return out;
}

// The glyphs draw_text() records, pen at `origin`: shaping and make_text_run() in one place,
// so measure_text() measures exactly what is drawn. nullopt when nothing would be shaped.
std::optional<std::pair<text::GlyphRun, TextRun>> shaped_text(std::string_view utf8,
                                                              const text::FontPtr& font, float size,
                                                              Point origin,
                                                              const TextOptions& options) {
    if (font == nullptr || utf8.empty() || !(size > 0.0f) || !std::isfinite(size)) {
        return std::nullopt;
    }
    text::GlyphRun run = text::shape(font, utf8, shape_options(size, options));
    if (run.glyphs.empty()) return std::nullopt;
    TextRun glyphs = make_text_run(run, origin);
    return std::make_pair(std::move(run), std::move(glyphs));
}

// `content` as seen from the canvas under `t`: wrapped in a group carrying t unless t is the
// identity.
std::shared_ptr<const Group> placed(std::shared_ptr<const Group> content, const Transform& t) {
    if (content == nullptr || t.is_identity()) return content;
    auto wrapper = std::make_shared<Group>();
    wrapper->transform = t;
    wrapper->children.push_back(Node{Group(*content)});
    return wrapper;
}

}  // namespace

Canvas::Canvas(float width, float height) {
    scene_.width = width;
    scene_.height = height;
}

void Canvas::save() { saves_.push_back(Frame{transform_, open_.size()}); }

void Canvas::save_layer(float opacity) { save_layer(LayerOptions{opacity, nullptr}); }

void Canvas::save_layer(const LayerOptions& options) {
    save();
    Group layer;
    layer.opacity = std::isnan(options.opacity) ? 1.0f : std::clamp(options.opacity, 0.0f, 1.0f);
    if (options.mask != nullptr) {
        auto mask = std::make_shared<Mask>();
        mask->kind = options.mask->kind;
        mask->content = placed(options.mask->content, transform_);
        layer.mask = std::move(mask);
    }
    open_.push_back(std::move(layer));
}

void Canvas::restore() {
    if (saves_.empty()) return;
    const Frame frame = saves_.back();
    saves_.pop_back();
    while (open_.size() > frame.open_groups) close_group();
    transform_ = frame.transform;
}

void Canvas::close_group() {
    Group group = std::move(open_.back());
    open_.pop_back();
    // An empty layer or clip draws nothing; leaving it out keeps layers off the renderers.
    if (!group.children.empty()) current_group().children.push_back(Node{std::move(group)});
}

void Canvas::translate(float dx, float dy) { concat(Transform::translate(dx, dy)); }
void Canvas::scale(float sx, float sy) { concat(Transform::scale(sx, sy)); }
void Canvas::rotate(float angle_rad) { concat(Transform::rotate(angle_rad)); }
void Canvas::concat(const Transform& t) { transform_ = transform_ * t; }
const Transform& Canvas::transform() const { return transform_; }

Group& Canvas::current_group() { return open_.empty() ? scene_.root : open_.back(); }

void Canvas::clip(const Path& path, FillRule rule) {
    // The clip is an alpha mask of the opaque path; nesting one clip group per call inside
    // the previous ones intersects them, and restore() closes the groups its save() saw
    // opened, which is what undoes them.
    auto content = std::make_shared<Group>();
    content->transform = transform_;
    if (!path.empty()) {
        Shape shape;
        shape.path = std::make_shared<const Path>(path);
        shape.fill = FillStyle{SolidPaint{Color::black()}, rule, 1.0f};
        content->children.push_back(Node{std::move(shape)});
    }
    auto mask = std::make_shared<Mask>();
    mask->kind = Mask::Kind::kAlpha;
    mask->content = std::move(content);
    Group group;
    group.clip = std::move(mask);
    open_.push_back(std::move(group));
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

void Canvas::draw(Shape shape) { draw(Node{std::move(shape)}); }

void Canvas::draw(TextRun run) { draw(Node{std::move(run)}); }

void Canvas::draw(Node node) {
    // Nodes are recorded in document space relative to the innermost open group, whose own
    // transform is identity: the current transform is baked into a wrapping group only when
    // it is not the identity, keeping scenes from the common untransformed case flat.
    Group& parent = current_group();
    if (transform_.is_identity()) {
        parent.children.push_back(std::move(node));
        return;
    }
    Group wrapper;
    wrapper.transform = transform_;
    wrapper.children.push_back(std::move(node));
    parent.children.push_back(Node{std::move(wrapper)});
}

void Canvas::draw_text(std::string_view utf8, const text::FontPtr& font, float size, Point origin,
                       const Paint& paint, const TextOptions& options) {
    std::optional<std::pair<text::GlyphRun, TextRun>> text =
        shaped_text(utf8, font, size, origin, options);
    if (!text || text->second.glyphs.empty()) return;
    text->second.fill = FillStyle{paint, FillRule::kNonZero, 1.0f};
    draw(std::move(text->second));
}

TextMetrics Canvas::measure_text(std::string_view utf8, const text::FontPtr& font, float size,
                                 const TextOptions& options) {
    const std::optional<std::pair<text::GlyphRun, TextRun>> text =
        shaped_text(utf8, font, size, Point{}, options);
    TextMetrics out;
    if (!text) return out;
    out.advance = text->first.total_advance().x;
    if (text->second.outline != nullptr) out.ink_bounds = text->second.outline->tight_bounds();
    const text::FontMetrics m = font->metrics(size);
    out.logical_bounds = Rect::from_ltrb(std::min(0.0f, out.advance), -m.ascent_px,
                                         std::max(0.0f, out.advance), m.descent_px);
    return out;
}

void Canvas::draw_image(std::shared_ptr<const Pixmap> image, const Rect& dst,
                        ImageFilter sampling) {
    if (image == nullptr || image->width() <= 0 || image->height() <= 0) return;
    if (!(dst.width() > 0.0f) || !(dst.height() > 0.0f)) return;
    std::optional<Path> rect = PathBuilder().add_rect(dst).finish();
    if (!rect) return;
    ImagePaint paint;
    const double sx = static_cast<double>(dst.width()) / image->width();
    const double sy = static_cast<double>(dst.height()) / image->height();
    paint.transform = Transform::translate(dst.left, dst.top) * Transform::scale(sx, sy);
    paint.image = std::move(image);
    paint.filter = sampling;
    // The rectangle bounds the image exactly; padding keeps bilinear samples at its edges from
    // fading into the transparency outside (as the SVG reader's <image> does).
    paint.extend = Extend::kPad;
    fill(*rect, Paint{std::move(paint)});
}

void Canvas::draw_scene(const Scene& scene) { draw(Node{scene.root}); }

Scene Canvas::finish() {
    while (!saves_.empty()) restore();
    // clip() outside any save() leaves groups only finish() closes.
    while (!open_.empty()) close_group();
    transform_ = Transform{};
    Scene out = std::move(scene_);
    scene_ = Scene{};
    scene_.width = out.width;
    scene_.height = out.height;
    return out;
}

}  // namespace vellum
