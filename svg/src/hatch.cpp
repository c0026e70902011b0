// The SVG 2 draft <hatch> (hatch.h). Inkscape's rendering decides what the draft leaves open
// (ideas only, no code): objectBoundingBox hatchUnits scale x and pitch by the box width and
// y by its height; objectBoundingBox hatchContentUnits scale the hatchpaths by the box size;
// the tile of a curved hatch is one pitch wide and one period of its paths tall.
//
// Which paint: when every hatchpath is straight (no `d`, or a vertical segment) and there are
// at most kMaxHatchFamilies of them, a HatchPaint (exact per-pixel lines in both renderers, no
// tile seams, any zoom); otherwise (zig-zags, curves, more paths) a ScenePattern whose tile
// holds the hatchpaths stroked.

#include "hatch.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>

#include "vellum/svg/path_data.h"
#include "vellum/vector/path_builder.h"
#include "xml.h"

namespace vellum::detail {
namespace {

double d(float v) { return static_cast<double>(v); }
float f(double v) { return static_cast<float>(v); }

bool usable_box(const Rect& b) { return !b.is_empty() && b.width() > 0.0f && b.height() > 0.0f; }

// One <hatchpath>, in hatch content units.
struct HatchPathSpec {
    double offset = 0.0;
    std::optional<Path> path;  // nullopt: the infinite line x = offset
    bool straight = true;      // no d, or a vertical segment (then `x` is its abscissa)
    double x = 0.0;
    double width = 1.0;
    Color color;
    SourcePos source;  // the hatchpath element's, for the pattern tile's nodes
};

// True when `p` is one subpath of line segments at one abscissa (returned in `x`).
bool vertical_segment(const Path& p, double& x) {
    if (p.points().empty()) return false;
    const std::span<const Verb> verbs = p.verbs();
    int moves = 0;
    for (Verb v : verbs) {
        if (v == Verb::kMove) ++moves;
        if (v != Verb::kMove && v != Verb::kLine) return false;
    }
    if (moves != 1) return false;
    const double x0 = d(p.points().front().x);
    const double tol = 1e-6 * std::max(1.0, std::abs(x0));
    for (Point q : p.points()) {
        if (std::abs(d(q.x) - x0) > tol) return false;
    }
    x = x0;
    return true;
}

class HatchBuilder {
  public:
    HatchBuilder(PaintServerHost& host, HrefChains& chains, const xmlNode* server, const Rect& bbox)
        : host_(host),
          chains_(chains),
          server_(server),
          bbox_(bbox),
          context_(host.length_context()) {}

    HatchBuild build() {
        const PaintUnits units = chain_units("hatchUnits", PaintUnits::kObjectBoundingBox);
        const PaintUnits content_units = chain_units("hatchContentUnits", PaintUnits::kUserSpace);
        bbox_units_ = units == PaintUnits::kObjectBoundingBox;
        bbox_content_ = content_units == PaintUnits::kObjectBoundingBox;
        if ((bbox_units_ || bbox_content_) && !usable_box(bbox_)) return {std::nullopt, true};
        const double bw = d(bbox_.width());
        const double bh = d(bbox_.height());

        x_ = coord("x", LengthAxis::kX, bw);
        y_ = coord("y", LengthAxis::kY, bh);
        pitch_ = coord("pitch", LengthAxis::kX, bw);
        // The draft: a pitch of zero disables rendering; negative is an error. Either way the
        // hatch cannot paint, so the fallback (as a pattern without width).
        if (!(pitch_ > 0.0) || !std::isfinite(pitch_)) return {std::nullopt, true};
        rotate_deg_ = 0.0;
        if (const std::optional<std::string> r = chain_attr("rotate")) {
            const auto [numbers, whole] = parse_number_list(*r);
            if (numbers.size() == 1 && whole && std::isfinite(numbers[0])) {
                rotate_deg_ = numbers[0];
            } else {
                host_.warn(server_, "rotate", "invalid rotate '" + *r + "'; using 0");
            }
        }
        transform_ = hatch_transform();
        // Content units → hatch space: the box size for objectBoundingBox content.
        content_scale_x_ = bbox_content_ ? bw : 1.0;
        content_scale_y_ = bbox_content_ ? bh : 1.0;

        const std::vector<HatchPathSpec> paths = hatch_paths();
        if (paths.empty()) return {std::nullopt, false};  // no hatchpaths: transparent
        const bool straight = std::all_of(paths.begin(), paths.end(),
                                          [](const HatchPathSpec& p) { return p.straight; });
        // objectBoundingBox hatchUnits put the hatch origin at the box corner; hatch → user is
        // then transform · translate(box corner) · rotate · translate(x, y).
        const Transform base =
            bbox_units_ ? transform_ * Transform::translate(bbox_.left, bbox_.top) : transform_;
        Paint paint = straight && paths.size() <= kMaxHatchFamilies ? families(paths, base)
                                                                    : pattern(paths, base);
        return {resolve_paint_units(paint, bbox_), false};
    }

  private:
    // x, y, pitch: in objectBoundingBox units a number or a percentage is a fraction of
    // `box_side`; in user space a length.
    double coord(const char* name, LengthAxis axis, double box_side) {
        const std::optional<std::string> v = chain_attr(name);
        if (!v) return 0.0;
        const std::optional<Length> len = parse_length(*v);
        if (!len) {
            host_.warn(server_, name, std::string("invalid ") + name + " '" + *v + "'");
            return 0.0;
        }
        if (bbox_units_) {
            const double frac = len->unit == LengthUnit::kPercent
                                    ? len->value / 100.0
                                    : resolve_length(*len, axis, context_);
            return frac * box_side;
        }
        return resolve_length(*len, axis, context_);
    }

    // The value of `name` on the first element of the chain that has it.
    std::optional<std::string> chain_attr(const char* name) {
        const xmlNode* n = chains_.with_attribute(server_, name);
        return n != nullptr ? xml::attribute(n, name) : std::nullopt;
    }

    // Invalid units are looked past, up the chain, as gradients do.
    PaintUnits chain_units(const char* name, PaintUnits fallback) {
        const xmlNode* n =
            chains_.with_value(server_, name, {"userSpaceOnUse", "objectBoundingBox"});
        if (n == nullptr) return fallback;
        return trim(*xml::attribute(n, name)) == "userSpaceOnUse" ? PaintUnits::kUserSpace
                                                                  : PaintUnits::kObjectBoundingBox;
    }

    Transform hatch_transform() {
        // SVG 2 calls it transform; Inkscape (and earlier drafts) hatchTransform. The first
        // element with either decides, transform first.
        const xmlNode* n = chains_.first(server_, "hatch-transform", [](const xmlNode* e) {
            return xml::attribute(e, "transform") || xml::attribute(e, "hatchTransform");
        });
        if (n == nullptr) return Transform();
        for (const char* name : {"transform", "hatchTransform"}) {
            if (std::optional<Transform> t = host_.transform_attr(n, name)) {
                if (t->inverted()) return *t;
                host_.warn(n, name, std::string(name) + " is not invertible; ignored");
                return Transform();
            }
        }
        return Transform();
    }

    // The property `name` on `n` or, where not set or "inherit", its nearest ancestor's:
    // properties inherit into a paint server from its ancestors (SVG 2 §14.1).
    std::optional<std::string> inherited(const xmlNode* n, const char* name) {
        for (; n != nullptr && n->type == XML_ELEMENT_NODE; n = n->parent) {
            std::optional<std::string> v = host_.property(n, name);
            if (v && trim(*v) != "inherit") return v;
        }
        return std::nullopt;
    }

    std::vector<HatchPathSpec> hatch_paths() {
        const xmlNode* source = chains_.with_child(server_, "hatchpath");
        std::vector<HatchPathSpec> out;
        if (source == nullptr) return out;
        for (const xmlNode* c = source->children; c != nullptr; c = c->next) {
            if (c->type != XML_ELEMENT_NODE || xml::name(c) != "hatchpath") continue;
            if (std::optional<HatchPathSpec> spec = hatch_path(c)) out.push_back(std::move(*spec));
        }
        return out;
    }

    std::optional<HatchPathSpec> hatch_path(const xmlNode* n) {
        HatchPathSpec spec;
        spec.source = host_.source_of(n);
        // Stroke: none by default, as for any element; a paint server reference is not
        // supported inside a hatch.
        const std::optional<std::string> stroke = inherited(n, "stroke");
        if (!stroke) return std::nullopt;
        const std::string_view s = trim(*stroke);
        if (s == "none") return std::nullopt;
        if (s == "currentColor") {
            spec.color = host_.current_color(n);
        } else if (const std::optional<Color> c = parse_color(s)) {
            spec.color = *c;
        } else {
            host_.warn(n, "stroke", "unsupported hatchpath stroke '" + *stroke + "'; not drawn");
            return std::nullopt;
        }
        if (const std::optional<std::string> o = inherited(n, "stroke-opacity")) {
            const auto [numbers, whole] = parse_number_list(*o);
            if (numbers.size() == 1 && whole) {
                spec.color = spec.color.with_opacity(f(std::clamp(numbers[0], 0.0, 1.0)));
            }
        }
        if (const std::optional<std::string> w = inherited(n, "stroke-width")) {
            if (const std::optional<Length> len = parse_length(*w)) {
                spec.width = resolve_length(*len, LengthAxis::kOther, context_);
            }
        }
        if (!(spec.width > 0.0) || !std::isfinite(spec.width)) return std::nullopt;
        if (const std::optional<std::string> o = xml::attribute(n, "offset")) {
            if (const std::optional<Length> len = parse_length(*o)) {
                spec.offset = resolve_length(*len, LengthAxis::kX, context_);
            }
        }
        if (const std::optional<std::string> data = xml::attribute(n, "d")) {
            const std::string_view t = trim(*data);
            if (!t.empty()) {
                // SVG 2 draft: hatchpath data may start without a moveto (Inkscape writes
                // "L 0,0 0,10"): it starts at the hatchpath's own origin, which `offset` then
                // moves along x.
                const bool moves = t.front() == 'M' || t.front() == 'm';
                PathDataResult parsed = parse_path_data(moves ? *data : "M 0,0 " + *data);
                if (!parsed.error.empty()) host_.warn(n, "d", parsed.error);
                if (!parsed.path || parsed.path->empty()) return std::nullopt;
                spec.straight = vertical_segment(*parsed.path, spec.x);
                spec.path = std::move(parsed.path);
            }
        }
        return spec;
    }

    // Straight hatchpaths: line centres at hatch-space x = offset + x + k·pitch (content
    // offsets scaled to hatch space). After rotate(θ) and translate(x, y) these are lines at
    // angle 90° + θ whose normal n (the direction turned +90°) is the hatch's −x axis turned
    // by θ, so n·p = −(hatch x) and the family offset is −(path x + hatch x).
    Paint families(const std::vector<HatchPathSpec>& paths, const Transform& base) {
        HatchPaint h;
        h.transform = base;
        for (const HatchPathSpec& p : paths) {
            HatchLines l;
            l.angle_deg = f(90.0 + rotate_deg_);
            l.spacing = f(pitch_);
            l.width = f(p.width * content_scale_x_);
            l.offset = f(-((p.offset + p.x) * content_scale_x_ + x_));
            l.color = p.color;
            h.families.push_back(l);
        }
        return h;
    }

    // Everything else: the tile [0, pitch] × one period of the paths (their vertical extent,
    // in hatch space), the hatchpaths stroked inside it with copies one pitch and one period
    // to either side, so strokes that cross the tile's edges continue into the next tile.
    Paint pattern(const std::vector<HatchPathSpec>& paths, const Transform& base) {
        double y_lo = INFINITY, y_hi = -INFINITY;
        for (const HatchPathSpec& p : paths) {
            if (!p.path) continue;
            const Rect b = p.path->tight_bounds();
            y_lo = std::min(y_lo, d(b.top));
            y_hi = std::max(y_hi, d(b.bottom));
        }
        // Content units → hatch space. A set of paths without vertical extent (or only
        // infinite lines beside horizontal ones) repeats every pitch vertically too.
        const double pitch_c = pitch_ / content_scale_x_;
        double period_c = y_hi - y_lo;
        if (!(period_c > 0.0) || !std::isfinite(period_c)) {
            y_lo = 0.0;
            period_c = pitch_ / content_scale_y_;
        }
        auto content = std::make_shared<Group>();
        content->transform = Transform::scale(content_scale_x_, content_scale_y_);
        for (const HatchPathSpec& p : paths) {
            std::shared_ptr<const Path> path;
            if (p.path) {
                path = std::make_shared<const Path>(*p.path);
            } else {
                // The infinite line, long enough to cross the tile and the copies above and
                // below it.
                PathBuilder b;
                b.move_to({0, f(y_lo - period_c)}).line_to({0, f(y_lo + 2.0 * period_c)});
                std::optional<Path> line = b.finish();
                if (!line) continue;
                path = std::make_shared<const Path>(std::move(*line));
            }
            for (int j = -1; j <= 1; ++j) {
                for (int i = -1; i <= 1; ++i) {
                    Shape s;
                    s.path = path;
                    StrokeFill stroke;
                    stroke.paint = SolidPaint{p.color};
                    stroke.style.width = f(p.width);
                    s.stroke = std::move(stroke);
                    Group copy;
                    copy.transform = Transform::translate(p.offset + i * pitch_c, j * period_c);
                    copy.children.push_back(Node{std::move(s), p.source});
                    content->children.push_back(Node{std::move(copy), p.source});
                }
            }
        }
        ScenePattern sp;
        sp.content = std::move(content);
        sp.tile = Rect::from_xywh(0, f(y_lo * content_scale_y_), f(pitch_),
                                  f(period_c * content_scale_y_));
        const double rad = rotate_deg_ * std::numbers::pi / 180.0;
        sp.transform = base * Transform::rotate(rad) * Transform::translate(x_, y_);
        return sp;
    }

    PaintServerHost& host_;
    HrefChains& chains_;
    const xmlNode* server_;
    Rect bbox_;
    LengthContext context_;
    bool bbox_units_ = true;
    bool bbox_content_ = false;
    double x_ = 0.0, y_ = 0.0, pitch_ = 0.0, rotate_deg_ = 0.0;
    double content_scale_x_ = 1.0, content_scale_y_ = 1.0;
    Transform transform_;
};

}  // namespace

HatchBuild build_hatch(PaintServerHost& host, HrefChains& chains, const xmlNode* server,
                       const Rect& bbox) {
    return HatchBuilder(host, chains, server, bbox).build();
}

}  // namespace vellum::detail
