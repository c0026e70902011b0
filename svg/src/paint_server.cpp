// SVG paint servers (paint_server.h). The attribute and stop rules follow SVG 1.1 §13.2 and
// SVG 2 §13–14 where resvg's reference images agree with them; usvg's handling (ideas only,
// no code) decides what the specs leave open: an unusable server (no stops, an
// objectBoundingBox box without area) paints the url() fallback, else nothing; an href to an
// element of another kind ends the inheritance chain; recursive patterns are repaired.

#include "paint_server.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <unordered_set>

#include "hatch.h"
#include "number_parser.h"
#include "vellum/fill/gradient.h"
#include "xml.h"

namespace vellum::detail {
namespace {

std::string_view name_of(const xmlNode* n) { return xml::name(n); }
std::optional<std::string> attr(const xmlNode* n, const char* name) {
    return xml::attribute(n, name);
}
using xml::href;

bool is_gradient(const xmlNode* n) {
    return n != nullptr && n->type == XML_ELEMENT_NODE &&
           (name_of(n) == "linearGradient" || name_of(n) == "radialGradient");
}

// A number or a percentage ("0.5", "50%"), as offsets and opacities are written.
std::optional<double> number_or_percent(std::string_view text) {
    NumberScanner s(trim(text));
    const std::optional<double> v = s.number();
    if (!v || !std::isfinite(*v)) return std::nullopt;
    double value = *v;
    if (s.consume('%')) value /= 100.0;
    if (!s.at_end()) return std::nullopt;
    return value;
}

template <typename F>
void for_each_element(const xmlNode* n, F&& f) {
    if (n == nullptr || n->type != XML_ELEMENT_NODE) return;
    f(n);
    for (const xmlNode* c = n->children; c != nullptr; c = c->next) for_each_element(c, f);
}

bool usable_box(const Rect& b) { return !b.is_empty() && b.width() > 0.0f && b.height() > 0.0f; }

}  // namespace

std::optional<PaintReference> parse_paint_reference(std::string_view text) {
    const std::string_view t = trim(text);
    if (t.substr(0, 4) != "url(") return std::nullopt;
    const std::size_t close = t.find(')');
    if (close == std::string_view::npos) return std::nullopt;
    std::string_view ref = trim(t.substr(4, close - 4));
    if (ref.size() >= 2 && (ref.front() == '"' || ref.front() == '\'') &&
        ref.back() == ref.front()) {
        ref = trim(ref.substr(1, ref.size() - 2));
    }
    PaintReference out;
    if (ref.size() > 1 && ref.front() == '#') out.id = std::string(ref.substr(1));
    out.fallback = std::string(trim(t.substr(close + 1)));
    return out;
}

bool PaintServers::is_paint_server(const xmlNode* n) {
    return is_gradient(n) || (n != nullptr && n->type == XML_ELEMENT_NODE &&
                              (name_of(n) == "pattern" || name_of(n) == "hatch"));
}

void PaintServers::drop_recursive_patterns(const xmlNode* root) {
    std::vector<const xmlNode*> patterns;
    for_each_element(root, [&](const xmlNode* n) {
        if (name_of(n) == "pattern") patterns.push_back(n);
    });
    if (patterns.empty()) return;
    // The id each element's fill or stroke links to, memoised (the cascade is not free).
    std::map<std::pair<const xmlNode*, std::string>, std::string> links;
    const auto link = [&](const xmlNode* n, const std::string& property) -> std::string {
        const auto key = std::make_pair(n, property);
        if (dropped_.count(key)) return {};
        const auto found = links.find(key);
        if (found != links.end()) return found->second;
        std::string id;
        if (const std::optional<std::string> v = host_.property(n, property)) {
            if (const std::optional<PaintReference> ref = parse_paint_reference(*v)) id = ref->id;
        }
        links.emplace(key, id);
        return id;
    };
    for (const std::string property : {"fill", "stroke"}) {
        // Each round drops one reference and starts over, as usvg does, so the order in
        // which cycles are broken (and so what renders) matches resvg.
        while (true) {
            const xmlNode* found = nullptr;
            for (const xmlNode* p : patterns) {
                const std::optional<std::string> pid = attr(p, "id");
                if (!pid || pid->empty()) continue;
                const std::function<void(const xmlNode*)> visit = [&](const xmlNode* d) {
                    if (found != nullptr) return;
                    const std::string id = link(d, property);
                    if (id.empty()) return;
                    if (id == *pid) {
                        found = d;
                        return;
                    }
                    const xmlNode* linked = host_.element_by_id(id);
                    for_each_element(linked, [&](const xmlNode* d2) {
                        if (found == nullptr && link(d2, property) == *pid) found = d2;
                    });
                };
                for_each_element(p, visit);
                if (found != nullptr) break;
            }
            if (found == nullptr) break;
            dropped_.insert({found, property});
        }
    }
}

Transform PaintServers::server_transform(const xmlNode* server, const char* name) {
    if (const xmlNode* n = chains_.with_attribute(server, name)) {
        if (std::optional<Transform> t = host_.transform_attr(n, name)) {
            // A singular transform is ignored, as resvg's invalid-gradientTransform and
            // invalid-patternTransform references show (the paint renders untransformed).
            if (t->inverted()) return *t;
            host_.warn(n, name, std::string(name) + " is not invertible; ignored");
            return Transform();
        }
    }
    return Transform();
}

const std::vector<ColorStop>& PaintServers::stops_of(const xmlNode* g) {
    if (const auto it = stops_.find(g); it != stops_.end()) return it->second;
    // stop-color and stop-opacity are not inherited; "inherit" takes the parent's value.
    const std::function<std::optional<std::string>(const xmlNode*, const char*)> specified =
        [&](const xmlNode* n, const char* name) -> std::optional<std::string> {
        for (; n != nullptr && n->type == XML_ELEMENT_NODE; n = n->parent) {
            std::optional<std::string> v = host_.property(n, name);
            if (!v) return std::nullopt;
            if (trim(*v) != "inherit") return v;
        }
        return std::nullopt;
    };
    std::vector<ColorStop> stops;
    for (const xmlNode* c = g->children; c != nullptr; c = c->next) {
        if (c->type != XML_ELEMENT_NODE || name_of(c) != "stop") continue;
        ColorStop s;
        if (const std::optional<std::string> off = attr(c, "offset")) {
            // An invalid offset counts as 0 (resvg's stop/invalid-offset-*).
            s.offset = static_cast<float>(number_or_percent(*off).value_or(0.0));
        }
        Color color = Color::black();
        if (const std::optional<std::string> v = specified(c, "stop-color")) {
            const std::string_view t = trim(*v);
            if (t == "currentColor") {
                color = host_.current_color(c);
            } else if (const std::optional<Color> parsed = parse_color(t)) {
                color = *parsed;
            } else {
                host_.warn(c, "stop-color", "invalid stop-color '" + *v + "'; using black");
            }
        }
        if (const std::optional<std::string> v = specified(c, "stop-opacity")) {
            if (const std::optional<double> o = number_or_percent(*v)) {
                color = color.with_opacity(static_cast<float>(std::clamp(*o, 0.0, 1.0)));
            }
        }
        s.color = color;
        stops.push_back(s);
    }
    return stops_.emplace(g, std::move(stops)).first->second;
}

PaintServers::Resolved PaintServers::gradient(const xmlNode* server, const Rect& bbox) {
    // The first element of the chain that has the attribute; `only`: of that element kind
    // (x1… belong to linearGradient, cx… to radialGradient; the rest to both).
    const auto find = [&](const char* name,
                          std::string_view only = {}) -> std::optional<std::string> {
        const xmlNode* n = chains_.with_attribute(server, name, only);
        return n != nullptr ? attr(n, name) : std::nullopt;
    };
    GradientCommon common;
    // Chrome/Skia, Firefox, resvg and librsvg all interpolate SVG stops in straight colour
    // (SVG 1.1 §13.2 does not say premultiplied), and resvg's tests expect it.
    common.interpolation = ColorInterpolation::kStraight;
    common.units = PaintUnits::kObjectBoundingBox;
    // An invalid gradientUnits or spreadMethod is looked past, up the chain.
    if (const xmlNode* n =
            chains_.with_value(server, "gradientUnits", {"userSpaceOnUse", "objectBoundingBox"})) {
        if (trim(*attr(n, "gradientUnits")) == "userSpaceOnUse") {
            common.units = PaintUnits::kUserSpace;
        }
    }
    if (const xmlNode* n =
            chains_.with_value(server, "spreadMethod", {"pad", "reflect", "repeat"})) {
        // Held: trim's view must not outlive the attribute's string.
        const std::string value = *attr(n, "spreadMethod");
        const std::string_view t = trim(value);
        if (t == "reflect") common.spread = Spread::kReflect;
        if (t == "repeat") common.spread = Spread::kRepeat;
    }
    common.transform = server_transform(server, "gradientTransform");
    // The first element with <stop> children has the stops (stops_of makes one per child).
    if (const xmlNode* n = chains_.with_child(server, "stop")) common.stops = stops_of(n);
    if (common.stops.empty()) return {std::nullopt, true};
    if (common.units == PaintUnits::kObjectBoundingBox && !usable_box(bbox)) {
        return {std::nullopt, true};
    }

    const bool bbox_units = common.units == PaintUnits::kObjectBoundingBox;
    const LengthContext context = host_.length_context();
    // A coordinate: in bbox units a number or a percentage of the box; in user space a length
    // with percentages of the viewport.
    const auto coord = [&](const char* name, std::string_view only, LengthAxis axis,
                           double fallback) -> double {
        const std::optional<std::string> v = find(name, only);
        if (!v) return fallback;
        const std::optional<Length> len = parse_length(*v);
        if (!len) return fallback;
        if (bbox_units) {
            return len->unit == LengthUnit::kPercent ? len->value / 100.0
                                                     : resolve_length(*len, axis, context);
        }
        return resolve_length(*len, axis, context);
    };
    // "50%" and friends as the defaults say, in the units in force.
    const auto percent = [&](double p, LengthAxis axis) {
        return bbox_units ? p / 100.0
                          : resolve_length(Length{p, LengthUnit::kPercent}, axis, context);
    };
    const auto f = [](double v) { return static_cast<float>(v); };

    Paint paint;
    if (name_of(server) == "linearGradient") {
        LinearGradient g;
        g.common = std::move(common);
        g.start = {f(coord("x1", "linearGradient", LengthAxis::kX, 0.0)),
                   f(coord("y1", "linearGradient", LengthAxis::kY, 0.0))};
        g.end = {f(coord("x2", "linearGradient", LengthAxis::kX, percent(100, LengthAxis::kX))),
                 f(coord("y2", "linearGradient", LengthAxis::kY, 0.0))};
        paint = std::move(g);
    } else {
        RadialGradient g;
        g.common = std::move(common);
        const double cx =
            coord("cx", "radialGradient", LengthAxis::kX, percent(50, LengthAxis::kX));
        const double cy =
            coord("cy", "radialGradient", LengthAxis::kY, percent(50, LengthAxis::kY));
        const double r =
            coord("r", "radialGradient", LengthAxis::kOther, percent(50, LengthAxis::kOther));
        // fx and fy default to the resolved cx and cy (SVG 1.1 §13.2.3).
        const double fx = coord("fx", "radialGradient", LengthAxis::kX, cx);
        const double fy = coord("fy", "radialGradient", LengthAxis::kY, cy);
        const double fr = coord("fr", "radialGradient", LengthAxis::kOther, 0.0);
        // A negative radius is an error (SVG 2 §14.3.4): the element is not rendered.
        if (r < 0.0 || fr < 0.0) return {std::nullopt, false};
        g.center = {f(cx), f(cy)};
        g.radius = f(r);
        g.focal = {f(fx), f(fy)};
        g.focal_radius = f(fr);
        paint = std::move(g);
    }
    return {resolve_paint_units(paint, bbox), false};
}

PaintServers::Resolved PaintServers::pattern(const xmlNode* server, const Rect& bbox) {
    const auto find_node = [&](const char* name) -> const xmlNode* {
        return chains_.with_attribute(server, name);
    };
    const auto units = [&](const char* name, PaintUnits fallback) {
        const xmlNode* n =
            chains_.with_value(server, name, {"userSpaceOnUse", "objectBoundingBox"});
        if (n == nullptr) return fallback;
        return trim(*attr(n, name)) == "userSpaceOnUse" ? PaintUnits::kUserSpace
                                                        : PaintUnits::kObjectBoundingBox;
    };
    const PaintUnits tile_units = units("patternUnits", PaintUnits::kObjectBoundingBox);
    const PaintUnits content_units = units("patternContentUnits", PaintUnits::kUserSpace);
    const bool bbox_tile = tile_units == PaintUnits::kObjectBoundingBox;
    if (bbox_tile && !usable_box(bbox)) return {std::nullopt, true};

    const LengthContext context = host_.length_context();
    const auto coord = [&](const char* name, LengthAxis axis) -> double {
        const xmlNode* n = find_node(name);
        if (n == nullptr) return 0.0;
        const std::optional<Length> len = parse_length(*attr(n, name));
        if (!len) return 0.0;
        if (bbox_tile && len->unit == LengthUnit::kPercent) return len->value / 100.0;
        return resolve_length(*len, axis, context);
    };
    double x = coord("x", LengthAxis::kX);
    double y = coord("y", LengthAxis::kY);
    double w = coord("width", LengthAxis::kX);
    double h = coord("height", LengthAxis::kY);
    if (bbox_tile) {
        const auto d = [](float v) { return static_cast<double>(v); };
        x = d(bbox.left) + x * d(bbox.width());
        y = d(bbox.top) + y * d(bbox.height());
        w *= d(bbox.width());
        h *= d(bbox.height());
    }
    // A zero or missing width or height disables the pattern (SVG 1.1 §13.3).
    if (!(w > 0.0) || !(h > 0.0) || !std::isfinite(w) || !std::isfinite(h)) {
        return {std::nullopt, true};
    }

    // Pattern content is placed from the tile's corner: translate(x, y), then the viewBox
    // (which overrides patternContentUnits) or the bbox scale (usvg: the box's size, without
    // its origin).
    Transform content = Transform::translate(x, y);
    if (const xmlNode* vb = find_node("viewBox")) {
        const xmlNode* aspect = find_node("preserveAspectRatio");
        const std::optional<Transform> t =
            host_.view_box(vb, aspect != nullptr ? aspect : vb, w, h);
        if (!t) return {std::nullopt, false};
        content = content * *t;
    } else if (content_units == PaintUnits::kObjectBoundingBox) {
        if (!usable_box(bbox)) return {std::nullopt, true};
        content = content * Transform::scale(bbox.width(), bbox.height());
    }

    const xmlNode* source = chains_.with_child(server, "");
    if (source == nullptr) return {std::nullopt, false};  // no children: transparent
    if (std::find(stack_.begin(), stack_.end(), server) != stack_.end()) {
        host_.warn(server, "", "recursive pattern reference; painted none");
        return {std::nullopt, false};
    }
    auto group = std::make_shared<Group>();
    group->transform = content;
    // The children do not depend on the painted element (only the bbox-dependent transform
    // above does), so each pattern's are built once per viewport and font size: a chain of
    // patterns each painting several children costs linear time, not exponential.
    const ContentKey key{source, context.viewport_width, context.viewport_height,
                         context.font_size};
    auto cached = content_cache_.find(key);
    if (cached == content_cache_.end()) {
        stack_.push_back(server);
        std::vector<Node> children;
        host_.build_pattern_children(source, children);
        stack_.pop_back();
        cached = content_cache_.emplace(key, std::move(children)).first;
    }
    group->children = cached->second;
    if (group->children.empty()) return {std::nullopt, false};

    ScenePattern p;
    p.content = std::move(group);
    p.tile = Rect::from_xywh(static_cast<float>(x), static_cast<float>(y), static_cast<float>(w),
                             static_cast<float>(h));
    p.transform = server_transform(server, "patternTransform");
    return {resolve_paint_units(Paint{std::move(p)}, bbox), false};
}

std::optional<Paint> PaintServers::resolve(const xmlNode* server, const Rect& bbox,
                                           const std::optional<Paint>& fallback) {
    chains_.warn_cycle(server);
    if (name_of(server) == "hatch") {  // hatch.h
        const HatchBuild h = build_hatch(host_, chains_, server, bbox);
        return h.use_fallback ? fallback : h.paint;
    }
    const Resolved r =
        name_of(server) == "pattern" ? pattern(server, bbox) : gradient(server, bbox);
    if (r.use_fallback) return fallback;
    return r.paint;
}

}  // namespace vellum::detail
