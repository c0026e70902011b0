// clip-path and mask references (masking.h). The semantics follow CSS Masking 1 (§6 clipPath,
// §7 mask) where resvg's reference images agree with it, and resvg where the spec leaves room:
// a reference to a missing element is ignored (resvg's clipPath/invalid-FuncIRI), recursive
// links are repaired as usvg does (idea only), and objectBoundingBox units on an empty box
// hide the element (mask/on-a-horizontal-line).

#include "masking.h"

#include <algorithm>
#include <cmath>
#include <variant>

#include "vellum/text/font.h"
#include "vellum/vector/path_builder.h"
#include "xml.h"

namespace vellum::detail {
namespace {

std::string_view trim_ws(std::string_view s) {
    const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
    while (!s.empty() && space(s.front())) s.remove_prefix(1);
    while (!s.empty() && space(s.back())) s.remove_suffix(1);
    return s;
}

std::string_view name_of(const xmlNode* n) { return xml::name(n); }

std::optional<std::string> raw_attribute(const xmlNode* n, const char* name) {
    return xml::attribute(n, name);
}

// Calls f on n and on every element below it, in document order.
template <typename F>
void for_each_element(const xmlNode* n, F&& f) {
    if (n == nullptr || n->type != XML_ELEMENT_NODE) return;
    f(n);
    for (const xmlNode* c = n->children; c != nullptr; c = c->next) for_each_element(c, f);
}

// Maps the unit square onto `b` (objectBoundingBox units).
Transform bbox_transform(const Rect& b) {
    return Transform(static_cast<double>(b.width()), 0, 0, static_cast<double>(b.height()),
                     static_cast<double>(b.left), static_cast<double>(b.top));
}

bool is_usable_box(const std::optional<Rect>& b) {
    return b && !b->is_empty() && b->width() > 0.0f && b->height() > 0.0f;
}

// `units` attribute: true for objectBoundingBox, `fallback` when absent or invalid.
bool object_bounding_box_units(const xmlNode* n, const char* name, bool fallback) {
    const std::optional<std::string> v = raw_attribute(n, name);
    if (!v) return fallback;
    const std::string_view t = trim_ws(*v);
    if (t == "objectBoundingBox") return true;
    if (t == "userSpaceOnUse") return false;
    return fallback;
}

// An objectBoundingBox length: a number is a fraction, a percentage a hundredth of one.
double fraction_attr(const xmlNode* n, const char* name, double fallback) {
    const std::optional<std::string> v = raw_attribute(n, name);
    if (!v) return fallback;
    const std::optional<Length> len = parse_length(*v);
    if (!len || !std::isfinite(len->value)) return fallback;
    return len->unit == LengthUnit::kPercent ? len->value / 100.0 : len->value;
}

// A run's bounding box as resvg measures text (its text/text/real-text-height and
// clipPath/clip-path-with-transform-on-text): each glyph's cell of the line box, its advance
// wide and ascent to descent tall, as text.cpp's paint box; the outline when no font says.
Rect text_box(const TextRun& run) {
    Rect box = Rect::empty();
    for (const TextGlyph& g : run.glyphs) {
        if (g.font >= run.fonts.size() || run.fonts[g.font] == nullptr) continue;
        const text::Font& font = *run.fonts[g.font];
        const text::FontMetrics m = font.metrics(run.size_px);
        const float advance = std::max(font.advance_px(g.glyph_id, run.size_px), 0.0f);
        box = box.joined(Rect::from_ltrb(g.position.x, g.position.y - m.ascent_px,
                                         g.position.x + advance, g.position.y + m.descent_px));
    }
    if (box.is_empty() && run.outline != nullptr) box = run.outline->tight_bounds();
    return box;
}

}  // namespace

std::optional<std::string> parse_func_iri(std::string_view value) {
    std::string_view t = trim_ws(value);
    if (t == "none") return std::string();
    if (t.substr(0, 4) != "url(" || t.back() != ')') return std::nullopt;
    t = trim_ws(t.substr(4, t.size() - 5));
    if (t.size() >= 2 && (t.front() == '"' || t.front() == '\'') && t.back() == t.front()) {
        t = trim_ws(t.substr(1, t.size() - 2));
    }
    if (t.size() < 2 || t.front() != '#') return std::nullopt;
    return std::string(t.substr(1));
}

Rect fill_bounds(const std::vector<Node>& nodes, std::size_t first, const Transform& xf) {
    Rect r = Rect::empty();
    for (std::size_t i = first; i < nodes.size(); ++i) {
        const Node& node = nodes[i];
        if (const auto* shape = std::get_if<Shape>(&node.item)) {
            if (shape->path != nullptr && !shape->path->empty()) {
                r = r.joined(xf.map_rect(shape->path->tight_bounds()));
            }
        } else if (const auto* group = std::get_if<Group>(&node.item)) {
            r = r.joined(fill_bounds(group->children, 0, xf * group->transform));
        } else if (const auto* run = std::get_if<TextRun>(&node.item)) {
            r = r.joined(xf.map_rect(text_box(*run)));
        }
    }
    return r;
}

void Masking::drop_recursive_links(const xmlNode* root) {
    struct Kind {
        std::string_view element;
        MaskLink link;
    };
    // The scan is resources × the elements of what they reference: quadratic for a hostile
    // document, so it stops after this many lookups (real documents need a few per element).
    // What it leaves, the build-time stack check catches (masking.h).
    constexpr std::size_t kMaxLookups = 2'000'000;
    std::size_t lookups = 0;
    for (const Kind kind : {Kind{"clipPath", MaskLink::kClipPath}, Kind{"mask", MaskLink::kMask}}) {
        const auto target_of = [&](const xmlNode* n) -> const xmlNode* {
            if (++lookups > kMaxLookups || dropped(n, kind.link)) return nullptr;
            const std::string id = host_.declared_link(n, kind.link);
            return id.empty() ? nullptr : host_.element_by_id(id);
        };
        for_each_element(root, [&](const xmlNode* resource) {
            if (name_of(resource) != kind.element) return;
            for_each_element(resource, [&](const xmlNode* inside) {
                const xmlNode* link = target_of(inside);
                if (link == nullptr) return;
                if (link == resource) {
                    dropped_.insert({inside, kind.link});
                    return;
                }
                for_each_element(link, [&](const xmlNode* back) {
                    if (target_of(back) == resource) dropped_.insert({back, kind.link});
                });
            });
        });
    }
}

std::shared_ptr<const Mask> Masking::rect_clip(const Rect& r, const Transform& to_group) {
    auto content = std::make_shared<Group>();
    content->transform = to_group;
    if (std::optional<Path> path = PathBuilder()
                                       .move_to({r.left, r.top})
                                       .line_to({r.right, r.top})
                                       .line_to({r.right, r.bottom})
                                       .line_to({r.left, r.bottom})
                                       .close()
                                       .finish()) {
        Shape shape;
        shape.path = std::make_shared<const Path>(std::move(*path));
        shape.fill = FillStyle{SolidPaint{Color::black()}, FillRule::kNonZero, 1.0f};
        content->children.push_back(Node{std::move(shape)});
    }
    auto mask = std::make_shared<Mask>();
    mask->kind = Mask::Kind::kAlpha;
    mask->content = std::move(content);
    return mask;
}

bool Masking::on_stack(const xmlNode* n) const {
    return std::find(stack_.begin(), stack_.end(), n) != stack_.end();
}

const xmlNode* Masking::resolve(const xmlNode* n, const std::string& id, std::string_view property,
                                std::string_view element) {
    const xmlNode* target = host_.element_by_id(id);
    if (target == nullptr) {
        host_.warn(n, property,
                   std::string(property) + " references a missing element '#" + id + "'; ignored");
        return nullptr;
    }
    if (name_of(target) != element) {
        host_.warn(n, property,
                   std::string(property) + " '#" + id + "' is not a <" + std::string(element) +
                       ">; ignored");
        return nullptr;
    }
    return target;
}

Masking::Outcome Masking::clip_mask(const xmlNode* clip, const Target& target,
                                    std::shared_ptr<const Mask>& out) {
    if (on_stack(clip)) {
        host_.warn(clip, "", "recursive clip-path reference; the element is not rendered");
        return Outcome::kHide;
    }
    const bool obb = object_bounding_box_units(clip, "clipPathUnits", false);
    if (obb && !is_usable_box(target.bbox)) return Outcome::kHide;
    stack_.push_back(clip);
    auto inner = std::make_shared<Group>();
    // The clipPath's transform applies inside the referencing element's user space, before
    // the bounding-box units (CSS Masking 1 §6.1).
    inner->transform = target.to_parent * host_.transform_attr(clip);
    if (obb) inner->transform = inner->transform * bbox_transform(*target.bbox);
    host_.build_resource_children(clip, true, inner->transform, inner->children);
    Outcome outcome = inner->children.empty() ? Outcome::kHide : Outcome::kOk;
    // A clip-path on the clipPath itself intersects, in the same user space as this one.
    std::shared_ptr<const Mask> nested;
    if (outcome == Outcome::kOk) {
        const std::string nested_id = host_.declared_link(clip, MaskLink::kClipPath);
        if (!nested_id.empty() && !dropped(clip, MaskLink::kClipPath)) {
            if (const xmlNode* c = resolve(clip, nested_id, "clip-path", "clipPath")) {
                if (clip_mask(c, target, nested) == Outcome::kHide) outcome = Outcome::kHide;
            }
        }
    }
    stack_.pop_back();
    if (outcome != Outcome::kOk) return outcome;
    auto mask = std::make_shared<Mask>();
    mask->kind = Mask::Kind::kAlpha;
    if (nested != nullptr) {
        auto outer = std::make_shared<Group>();
        outer->clip = std::move(nested);
        outer->children.push_back(Node{std::move(*inner), host_.source_of(clip)});
        mask->content = std::move(outer);
    } else {
        mask->content = std::move(inner);
    }
    out = std::move(mask);
    return Outcome::kOk;
}

Masking::Outcome Masking::mask_mask(const xmlNode* mask_element, const Target& target,
                                    std::shared_ptr<const Mask>& out) {
    if (on_stack(mask_element)) {
        host_.warn(mask_element, "", "recursive mask reference; the element is not rendered");
        return Outcome::kHide;
    }
    // The mask region (CSS Masking 1 §7.1): objectBoundingBox by default, −10 % / 120 %.
    const bool obb_region = object_bounding_box_units(mask_element, "maskUnits", true);
    const bool obb_content = object_bounding_box_units(mask_element, "maskContentUnits", false);
    if ((obb_region || obb_content) && !is_usable_box(target.bbox)) return Outcome::kHide;
    Rect region;
    if (obb_region) {
        const Rect& b = *target.bbox;
        const auto left = static_cast<double>(b.left);
        const auto top = static_cast<double>(b.top);
        const auto bw = static_cast<double>(b.width());
        const auto bh = static_cast<double>(b.height());
        const double x = fraction_attr(mask_element, "x", -0.1);
        const double y = fraction_attr(mask_element, "y", -0.1);
        const double w = fraction_attr(mask_element, "width", 1.2);
        const double h = fraction_attr(mask_element, "height", 1.2);
        region =
            Rect::from_xywh(static_cast<float>(left + x * bw), static_cast<float>(top + y * bh),
                            static_cast<float>(w * bw), static_cast<float>(h * bh));
    } else {
        // Percentages of the viewport; the defaults are the same fractions of it.
        const auto [vw, vh] = host_.viewport_size();
        const double x = host_.user_length(mask_element, "x", LengthAxis::kX, -0.1 * vw);
        const double y = host_.user_length(mask_element, "y", LengthAxis::kY, -0.1 * vh);
        const double w = host_.user_length(mask_element, "width", LengthAxis::kX, 1.2 * vw);
        const double h = host_.user_length(mask_element, "height", LengthAxis::kY, 1.2 * vh);
        region = Rect::from_xywh(static_cast<float>(x), static_cast<float>(y),
                                 static_cast<float>(w), static_cast<float>(h));
    }
    if (!(region.width() > 0.0f) || !(region.height() > 0.0f)) return Outcome::kHide;

    stack_.push_back(mask_element);
    // The mask's own transform has no effect (resvg's mask/transform-has-no-effect; SVG 2
    // lists no transform on mask).
    Group inner;
    inner.transform = target.to_parent;
    if (obb_content) inner.transform = inner.transform * bbox_transform(*target.bbox);
    host_.build_resource_children(mask_element, false, inner.transform, inner.children);
    Outcome outcome = Outcome::kOk;
    // A mask on the mask multiplies in, resolved against the same element.
    std::shared_ptr<const Mask> nested;
    const std::string nested_id = host_.declared_link(mask_element, MaskLink::kMask);
    if (!nested_id.empty() && !dropped(mask_element, MaskLink::kMask)) {
        if (const xmlNode* m = resolve(mask_element, nested_id, "mask", "mask")) {
            if (mask_mask(m, target, nested) == Outcome::kHide) outcome = Outcome::kHide;
        }
    }
    stack_.pop_back();
    if (outcome != Outcome::kOk) return outcome;

    auto content = std::make_shared<Group>();
    content->clip = rect_clip(region, target.to_parent);
    content->mask = std::move(nested);
    content->children.push_back(Node{std::move(inner), host_.source_of(mask_element)});
    auto mask = std::make_shared<Mask>();
    // mask-type (CSS Masking 1 §7.3): alpha or luminance, luminance for anything else.
    const std::optional<std::string> type = host_.property(mask_element, "mask-type");
    mask->kind = type && trim_ws(*type) == "alpha" ? Mask::Kind::kAlpha : Mask::Kind::kLuminance;
    mask->content = std::move(content);
    out = std::move(mask);
    return Outcome::kOk;
}

void Masking::apply(const xmlNode* n, const std::string& clip_id, const std::string& mask_id,
                    const Transform& to_parent, std::vector<Node>& nodes, std::size_t first) {
    if ((clip_id.empty() && mask_id.empty()) || first >= nodes.size()) return;
    const auto hide = [&] {
        nodes.erase(nodes.begin() + static_cast<std::ptrdiff_t>(first), nodes.end());
    };
    const std::optional<Transform> inverse = to_parent.inverted();
    if (!inverse) {
        hide();
        return;
    }
    Target target;
    target.to_parent = to_parent;
    const Rect b = fill_bounds(nodes, first, *inverse);
    if (!b.is_empty()) target.bbox = b;

    std::shared_ptr<const Mask> clip;
    std::shared_ptr<const Mask> mask;
    if (!clip_id.empty() && !dropped(n, MaskLink::kClipPath)) {
        if (const xmlNode* c = resolve(n, clip_id, "clip-path", "clipPath")) {
            if (clip_mask(c, target, clip) == Outcome::kHide) {
                hide();
                return;
            }
        }
    }
    if (!mask_id.empty() && !dropped(n, MaskLink::kMask)) {
        if (const xmlNode* m = resolve(n, mask_id, "mask", "mask")) {
            if (mask_mask(m, target, mask) == Outcome::kHide) {
                hide();
                return;
            }
        }
    }
    if (clip == nullptr && mask == nullptr) return;
    Group g;
    g.clip = std::move(clip);
    g.mask = std::move(mask);
    for (std::size_t i = first; i < nodes.size(); ++i) g.children.push_back(std::move(nodes[i]));
    hide();
    nodes.push_back(Node{std::move(g), host_.source_of(n)});
}

}  // namespace vellum::detail
