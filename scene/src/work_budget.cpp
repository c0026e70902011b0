// The document-wide work estimate (work_budget.h). The walk follows the renderers' own walks
// (gl_plan.cpp and cairo_renderer.cpp: device = view · … · group transform; a group with
// opacity < 1, a clip or a mask is a full-target layer; patterns are tiles at device
// resolution, gl_paint.cpp's request_tile sizes) and prices each item with the same formulas
// the pipeline uses, but computes no geometry: curves through flatten.h's one-pass estimate,
// dashes through dash.h's count bound, caps and joins through the arc segment count.

#include "vellum/scene/work_budget.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <numbers>
#include <span>
#include <vector>

#include "vellum/vector/dash.h"
#include "vellum/vector/flatten.h"

namespace vellum {
namespace {

// Work units per item, one unit being about one flattened segment through the pipeline
// (flatten, guard-clip, stroke, tessellate): measured with `vellum render` (Release, a 2-core
// machine under load 7–11, GL on llvmpipe), 1–2.6 µs each there, so ~0.3–1 µs on a quiet
// machine. A dash costs about two besides its outline segments (counted as stroke segments):
// it is a subpath of its own to cut, outline and cap (GL: ~2.6 µs a dash of a finely dashed
// circle). A glyph costs its atlas raster or its outline, which the outline estimate already
// counts; 8 units cover the lookup and the quad. An edge cell costs 1/64 (GL: 3.9 s of CPU for
// a 2e5-edge star whose edges cross 2.5e8 cells, ~15 ns a cell, against ~1 µs a segment); a
// layer, tile or image pixel (allocate, clear, composite) 1/32.
constexpr std::array<double, kWorkKindCount> kWeights = {
    1.0, 2.0, 1.0, 8.0, 1.0 / 32.0, 1.0 / 32.0, 1.0 / 32.0, 1.0 / 64.0};
constexpr std::array<const char*, kWorkKindCount> kNames = {"flattened segments",
                                                            "dash segments",
                                                            "stroke outline segments",
                                                            "glyphs",
                                                            "pattern tile pixels",
                                                            "layer pixels",
                                                            "image pixels",
                                                            "edge cells"};

// The walk stops once the total passes this multiple of the limit: the scene is refused
// anyway, and a hostile one must be refused fast.
constexpr double kStopFactor = 64.0;
// Deeper than either renderer draws (cairo_renderer.cpp's kMaxGroupDepth is 1024; the SVG
// parser nests at most 512): past it nothing more is counted, so no stack overflows here.
constexpr int kMaxDepth = 1024;
// gl_renderer.cpp's kMaxPatternDepth: patterns inside pattern tiles nest at most this deep.
constexpr int kMaxPatternDepth = 4;
// gl_paint.h's kMaxTileSize: the largest pattern tile side.
constexpr double kMaxTileSide = 4096.0;
// ApproximationOptions' floor on the tolerance (flatten.h).
constexpr double kMinTolerance = 1e-4;
// Text runs up to this device em size are estimated from their verb count (walk_text): the
// GL atlas threshold (gl_text.h's kAtlasTextMaxSizePx), past which text is drawn as outlines.
constexpr double kSmallTextEmPx = 32.0;
// Flattened segments per outline verb of small text, and a glyph outline's length in ems.
constexpr double kSmallTextSegmentsPerVerb = 4.0;
constexpr double kGlyphPerimeterEms = 4.0;

// The render target of one walk: the output, or a pattern tile.
struct Target {
    double width = 0.0;
    double height = 0.0;
};

// A pattern tile as the renderers draw it: its content, its tile rectangle in pattern space,
// the shape's box (objectBoundingBox contents only) and its size in pixels (the GL backend
// caches tiles by much the same key), as bits, so that NaN keys still order strictly.
using TileKey = std::array<std::uint64_t, 6>;

std::uint64_t pack(float a, float b) {
    return std::uint64_t{std::bit_cast<std::uint32_t>(a)} << 32 | std::bit_cast<std::uint32_t>(b);
}

TileKey tile_key(const Group* content, const Rect& tile, const Rect& bounds, int tw, int th) {
    return {reinterpret_cast<std::uintptr_t>(content),
            pack(tile.left, tile.top),
            pack(tile.right, tile.bottom),
            pack(bounds.left, bounds.top),
            pack(bounds.right, bounds.bottom),
            std::uint64_t{static_cast<std::uint32_t>(tw)} << 32 | static_cast<std::uint32_t>(th)};
}

double to_d(float v) { return static_cast<double>(v); }

// Segments of a circular arc of `angle_rad` at device radius `radius_px` within the tolerance:
// a chord of angle θ leaves a sagitta r(1 − cos(θ/2)), so θ = 2·acos(1 − tol/r). Capped as a
// flattened curve is.
double arc_segments(double angle_rad, double radius_px, double tol) {
    if (!(radius_px > 0.5 * tol)) return 1.0;
    const double step = 2.0 * std::acos(std::max(-1.0, 1.0 - tol / radius_px));
    const double n = std::ceil(angle_rad / step);
    return std::isfinite(n) ? std::clamp(n, 1.0, double{kMaxCurveSegments}) : 1.0;
}

class Walker {
  public:
    Walker(const RenderOptions& options, double limit) : options_(options), limit_(limit) {
        const double tol = to_d(options.approximation.tolerance_px);
        tol_ = tol >= kMinTolerance ? tol : kMinTolerance;  // NaN too, as flatten() does
        tol_f_ = static_cast<float>(tol_);
    }

    WorkReport run(const Scene& scene) {
        const Target target{static_cast<double>(std::max(options_.width_px, 0)),
                            static_cast<double>(std::max(options_.height_px, 0))};
        root_ = &report_.estimate;
        walk_group(scene.root, options_.view, target, report_.estimate, 0, 0);
        report_.complete = !stopped_;
        return std::move(report_);
    }

  private:
    // Adds `delta` to `out`; on the root estimate, records the first item past the limit
    // (described by `describe`, placed at where_) and stops the walk far past it.
    void commit(WorkEstimate& out, const WorkEstimate& delta,
                const std::function<std::string()>& describe) {
        out.add(delta);
        if (&out != root_ || !(limit_ > 0.0)) return;
        const double total = out.total();
        if (report_.first_over.empty() && total > limit_) {
            report_.first_over = describe();
            report_.first_over_kind = delta.dominant();
            report_.first_over_source = where_;
        }
        if (total > kStopFactor * limit_) stopped_ = true;
    }

    void walk_group(const Group& group, const Transform& parent, const Target& target,
                    WorkEstimate& out, int depth, int pattern_depth) {
        if (stopped_ || depth > kMaxDepth) return;
        // Both renderers draw nothing for opacity 0 (or NaN) and for a singular or non-finite
        // transform (cairo_renderer.cpp's draw_group).
        if (!(group.opacity > 0.0f)) return;
        const Transform xf = parent * group.transform;
        if (!xf.is_finite() || !(xf.determinant() != 0.0)) return;
        if (group.needs_layer()) {
            // One full-target layer for the group, one more for each of its clip and mask.
            const double layers =
                1.0 + (group.clip != nullptr ? 1.0 : 0.0) + (group.mask != nullptr ? 1.0 : 0.0);
            WorkEstimate delta;
            delta.add(WorkKind::kLayerPixels, layers * target.width * target.height);
            commit(out, delta, [&] {
                return format("%.0f layer(s) of %.0fx%.0f px", layers, target.width, target.height);
            });
        }
        for (const Node& node : group.children) {
            if (stopped_) return;
            // A node without a position (API-built, or a group the reader made) keeps its
            // ancestor's; clip and mask contents, walked below, keep this group's.
            const SourcePos outer = where_;
            if (node.source.line > 0) where_ = node.source;
            if (const auto* shape = std::get_if<Shape>(&node.item)) {
                walk_shape(*shape, xf, target, out, pattern_depth, nullptr);
            } else if (const auto* child = std::get_if<Group>(&node.item)) {
                walk_group(*child, xf, target, out, depth + 1, pattern_depth);
            } else if (const auto* run = std::get_if<TextRun>(&node.item)) {
                walk_text(*run, xf, target, out, pattern_depth);
            }
            where_ = outer;
        }
        for (const Mask* mask : {group.clip.get(), group.mask.get()}) {
            if (mask != nullptr && mask->content != nullptr) {
                walk_group(*mask->content, xf, target, out, depth + 1, pattern_depth);
            }
        }
    }

    void walk_text(const TextRun& run, const Transform& xf, const Target& target, WorkEstimate& out,
                   int pattern_depth) {
        WorkEstimate glyphs;
        glyphs.add(WorkKind::kGlyphs, static_cast<double>(run.glyphs.size()));
        commit(out, glyphs, [&] {
            return format("a text run of %.0f glyphs", glyphs.count(WorkKind::kGlyphs));
        });
        const double em_px = to_d(run.size_px) * xf.max_scale();
        if (!run.stroke && run.fill && em_px <= kSmallTextEmPx && run.outline != nullptr) {
            // Small filled text: estimated in O(1) from the outline's verb count rather than
            // walked per frame — the walk cost 34 ms for text_bench's 20,000 glyphs, more
            // than cairo_show_glyphs' whole frame, and the atlas never flattens them. A glyph
            // curve within an em of kSmallTextEmPx flattens to a few segments (≤ 9 at 0.1 px,
            // typically 2–3), and a glyph's outline is a few ems long.
            WorkEstimate small;
            small.add(WorkKind::kSegments,
                      kSmallTextSegmentsPerVerb * static_cast<double>(run.outline->verbs().size()));
            small.add(WorkKind::kEdgeCells,
                      kGlyphPerimeterEms * em_px * static_cast<double>(run.glyphs.size()));
            add_paint(run.fill->paint, *run.as_shape(), xf, target, small, pattern_depth);
            commit(out, small, [&] {
                return format("a text run of %.0f glyphs", glyphs.count(WorkKind::kGlyphs));
            });
            return;
        }
        // The outline, as the outline renderers draw it.
        if (const std::optional<Shape> shape = run.as_shape()) {
            walk_shape(*shape, xf, target, out, pattern_depth, &run);
        }
    }

    // Counts of one path's verbs mapped to device space.
    struct PathCost {
        double segments = 0.0;       // flattened, each curve capped (cut into dashes when dashed)
        double verbs = 0.0;          // drawing verbs, for joins
        double subpaths = 0.0;       // moves, for caps
        double cells = 0.0;          // pixel cells the edges cross within the target
        double pieces_inside = 0.0;  // dash pieces on the target (dashed only)
    };

    // Dash cutting for path_cost: the pieces one user unit of control polygon makes, and the
    // share of the pattern that is on.
    struct DashCut {
        double pieces_per_unit = 0.0;
        double on_share = 1.0;
    };

    PathCost path_cost(const Path& path, const Transform& xf, const DashCut* dash,
                       const Target& target) const {
        PathCost cost;
        const double cap = kMaxCurveSegments;
        // Pixel cells a device leg crosses within the target: both ends clamped into it, then
        // |dx| + |dy| (what the coverage accumulation and Cairo's scan converter walk; a leg
        // beside the target is over-counted along its edge, which is rare and cheap).
        const auto cells = [&](Point a, Point b) {
            // A leg whose box misses the target crosses nothing in it.
            if (std::max(to_d(a.x), to_d(b.x)) < 0.0 ||
                std::min(to_d(a.x), to_d(b.x)) > target.width ||
                std::max(to_d(a.y), to_d(b.y)) < 0.0 ||
                std::min(to_d(a.y), to_d(b.y)) > target.height) {
                return 0.0;
            }
            const auto cx = [&](float v) { return std::clamp(to_d(v), 0.0, target.width); };
            const auto cy = [&](float v) { return std::clamp(to_d(v), 0.0, target.height); };
            const double n = std::abs(cx(a.x) - cx(b.x)) + std::abs(cy(a.y) - cy(b.y));
            return std::isfinite(n) ? n : 0.0;  // NaN ends: flatten() drops such curves
        };
        // A curve's (or line's) device segments, `estimate` uncapped, and the cells of its
        // control polygon `dev` (device space; it holds the curve): undashed, flatten() caps
        // the curve; dashed, each dash piece is flattened (and capped) on its own, and makes
        // at least one segment, covering the pattern's on share of the cells.
        const auto add = [&](double estimate, std::span<const Point> pts,
                             std::span<const Point> dev) {
            double crossed = 0.0;
            double dev_len = 0.0;
            for (std::size_t i = 1; i < dev.size(); ++i) {
                crossed += cells(dev[i - 1], dev[i]);
                dev_len += to_d(distance(dev[i - 1], dev[i]));
            }
            if (dash == nullptr) {
                cost.segments += std::min(estimate, cap);
                cost.cells += crossed;
                return;
            }
            double len = 0.0;
            for (std::size_t i = 1; i < pts.size(); ++i) len += to_d(distance(pts[i - 1], pts[i]));
            const double pieces = len * dash->pieces_per_unit;
            const double n =
                std::min(std::max(estimate * dash->on_share, pieces), std::max(pieces, 1.0) * cap);
            cost.segments += std::isfinite(n) ? n : cap;
            cost.cells += crossed * dash->on_share;
            // The dashes' caps on the target: the pieces times the share of the curve there.
            const double inside = dev_len > 0.0 ? std::min(1.0, crossed / dev_len) : 0.0;
            cost.pieces_inside += std::isfinite(inside) ? pieces * inside : 0.0;
        };
        path.for_each_segment([&](Verb verb, std::span<const Point> pts) {
            switch (verb) {
                case Verb::kMove:
                    cost.subpaths += 1.0;
                    return;
                case Verb::kLine:
                case Verb::kClose: {
                    const Point l[2] = {xf.map(pts[0]), xf.map(pts[1])};
                    add(1.0, pts, l);
                    break;
                }
                case Verb::kQuad: {
                    const Point q[3] = {xf.map(pts[0]), xf.map(pts[1]), xf.map(pts[2])};
                    add(quad_segment_estimate(q, tol_f_), pts, q);
                    break;
                }
                case Verb::kCubic: {
                    const Point c[4] = {xf.map(pts[0]), xf.map(pts[1]), xf.map(pts[2]),
                                        xf.map(pts[3])};
                    add(cubic_segment_estimate(c, tol_f_), pts, c);
                    break;
                }
            }
            cost.verbs += 1.0;
        });
        return cost;
    }

    // Whether the path's control bounds grown by `margin` user units reach the target (with
    // a pixel of antialiasing fringe): both renderers skip what lies wholly outside, GL
    // before flattening (gl_plan.cpp's may_touch_target), Cairo from the path's extents.
    static bool may_touch(const Path& path, const Transform& xf, float margin,
                          const Target& target) {
        const Rect b = path.control_bounds().outset(margin);
        const Rect d = xf.map_rect(b);
        return !(to_d(d.right) < -1.0 || to_d(d.bottom) < -1.0 ||
                 to_d(d.left) > target.width + 1.0 || to_d(d.top) > target.height + 1.0);
    }

    void walk_shape(const Shape& shape, const Transform& xf, const Target& target,
                    WorkEstimate& out, int pattern_depth, const TextRun* text) {
        WorkEstimate delta;
        // Every item costs a unit at least, so the walk never does more than the estimate.
        delta.add(WorkKind::kSegments, 1.0);
        if (shape.path == nullptr || shape.path->empty()) {
            out.add(delta);
            return;
        }
        const Path& path = *shape.path;
        const StrokeFill* stroke = shape.stroke && shape.stroke->style.width > 0.0f &&
                                           std::isfinite(shape.stroke->style.width)
                                       ? &*shape.stroke
                                       : nullptr;
        double dashes = 0.0;
        if (shape.fill && may_touch(path, xf, 0.0f, target)) {
            const PathCost cost = path_cost(path, xf, nullptr, target);
            delta.add(WorkKind::kSegments, cost.segments);
            delta.add(WorkKind::kEdgeCells, cost.cells);
        }
        if (stroke != nullptr) {
            const StrokeStyle& style = stroke->style;
            const float reach = 0.5f * style.width * std::max(style.miter_limit, 1.5f);
            if (may_touch(path, xf, reach, target)) {
                dashes = add_stroke(path, style, xf, target, delta);
            }
        }
        // Paints cost wherever the shape is: the renderers draw pattern tiles before culling.
        if (shape.fill) add_paint(shape.fill->paint, shape, xf, target, delta, pattern_depth);
        if (stroke != nullptr) add_paint(stroke->paint, shape, xf, target, delta, pattern_depth);
        commit(out, delta, [&] { return describe_shape(shape, xf, delta, dashes, text); });
    }

    // Adds a stroke's dash and outline segments to `delta`; returns the dash count.
    double add_stroke(const Path& path, const StrokeStyle& style, const Transform& xf,
                      const Target& target, WorkEstimate& delta) const {
        const std::vector<float> pattern = normalize_dashes(style.dashes);
        double dashes = 0.0;
        DashCut cut;
        if (!pattern.empty()) {
            const double bound = dash_count_bound(path, pattern);
            // Past kMaxDashes dash_path leaves the path solid.
            if (bound <= kMaxDashes) {
                double period = 0.0;
                double on = 0.0;
                for (std::size_t i = 0; i < pattern.size(); ++i) {
                    period += to_d(pattern[i]);
                    if (i % 2 == 0) on += to_d(pattern[i]);
                }
                dashes = 0.5 * bound;
                cut.pieces_per_unit = 0.5 * static_cast<double>(pattern.size()) / period;
                cut.on_share = on / period;
            }
        }
        const PathCost cost = path_cost(path, xf, dashes > 0.0 ? &cut : nullptr, target);
        // Caps and joins at the device half-width (the largest, for a skewed pen).
        const double radius = 0.5 * to_d(style.width) * xf.max_scale();
        const double cap = style.cap == LineCap::kRound
                               ? arc_segments(std::numbers::pi, radius, tol_)
                           : style.cap == LineCap::kSquare ? 3.0
                                                           : 1.0;
        // A join turns by about a quarter turn at most on typical paths; miters add two.
        const double join = style.join == LineJoin::kRound
                                ? arc_segments(0.5 * std::numbers::pi, radius, tol_)
                                : 2.0;
        const double pieces = dashes > 0.0 ? dashes : cost.subpaths;
        const double joins = cost.verbs * (dashes > 0.0 ? cut.on_share : 1.0);
        // Both sides of every piece, two caps each, and the joins.
        delta.add(WorkKind::kStrokeSegments,
                  2.0 * cost.segments + 2.0 * pieces * cap + joins * join);
        delta.add(WorkKind::kDashSegments, dashes);
        // Both sides cross the centre line's cells; each cap crosses the width once.
        const double across = std::min(2.0 * radius, target.width + target.height);
        delta.add(WorkKind::kEdgeCells,
                  2.0 * cost.cells + 2.0 * (dashes > 0.0 ? cost.pieces_inside : cost.subpaths) *
                                         (std::isfinite(across) ? across : 0.0));
        return dashes;
    }

    void add_paint(const Paint& paint, const Shape& shape, const Transform& xf,
                   const Target& target, WorkEstimate& delta, int pattern_depth) {
        if (const auto* image = std::get_if<ImagePaint>(&paint)) {
            if (image->image != nullptr) {
                delta.add(WorkKind::kImagePixels, static_cast<double>(image->image->width()) *
                                                      static_cast<double>(image->image->height()));
            }
            return;
        }
        const auto* p = std::get_if<ScenePattern>(&paint);
        // Solid, gradient, hatch and stipple paints cost per covered pixel, in the cover pass.
        if (p == nullptr || p->content == nullptr) return;
        const Rect bounds = shape.path->tight_bounds();
        const std::optional<Paint> resolved = resolve_paint_units(paint, bounds);
        const auto* pattern = resolved ? std::get_if<ScenePattern>(&*resolved) : nullptr;
        if (pattern == nullptr || pattern->content == nullptr) return;
        // The tile's size as gl_paint.cpp's request_tile (and cairo_paint.cpp after it) sizes
        // it: its sides mapped to the device, at most twice the target's longer side.
        const Transform m = xf * pattern->transform;
        const Rect tile = pattern->tile;
        const double side_cap =
            std::min(kMaxTileSide, std::max(256.0, 2.0 * std::max(target.width, target.height)));
        const auto side = [side_cap](Point v) {
            const double len = std::ceil(std::hypot(to_d(v.x), to_d(v.y)) - 1e-3);
            return len >= 1.0 ? static_cast<int>(std::min(len, side_cap)) : 1;
        };
        const int tw = side(m.map_vector({tile.width(), 0.0f}));
        const int th = side(m.map_vector({0.0f, tile.height()}));
        delta.add(WorkKind::kTilePixels, static_cast<double>(tw) * static_cast<double>(th));
        if (pattern_depth >= kMaxPatternDepth || !(tile.width() > 0.0f) ||
            !(tile.height() > 0.0f)) {
            return;
        }
        // Each use draws its tile (Cairo draws one per use; GL caches alike tiles), but a
        // distinct tile's content is walked only once, so the walk stays linear.
        const TileKey key =
            tile_key(p->content.get(), tile,
                     p->content_units == PaintUnits::kObjectBoundingBox ? bounds : Rect{}, tw, th);
        if (const auto it = tiles_.find(key); it != tiles_.end()) {
            delta.add(it->second);
            return;
        }
        WorkEstimate content;
        const Transform view = Transform::scale(tw / to_d(tile.width()), th / to_d(tile.height())) *
                               Transform::translate(-to_d(tile.left), -to_d(tile.top));
        walk_group(*pattern->content, view,
                   Target{static_cast<double>(tw), static_cast<double>(th)}, content, 0,
                   pattern_depth + 1);
        delta.add(content);
        tiles_.emplace(key, content);
    }

    static std::string describe_shape(const Shape& shape, const Transform& xf,
                                      const WorkEstimate& delta, double dashes,
                                      const TextRun* text) {
        const Rect d = xf.map_rect(shape.path->control_bounds());
        const char* thing = text != nullptr ? "text" : "path";
        std::string what = shape.fill && shape.stroke ? format("a filled and stroked %s", thing)
                           : shape.stroke             ? format("a stroked %s", thing)
                                                      : format("a filled %s", thing);
        if (dashes > 0.0) what += format(" (dashed: %.3g dashes)", dashes);
        const WorkKind kind = delta.dominant();
        if (delta.count(WorkKind::kTilePixels) > 0.0) {
            what += " painted with a pattern (its tile's content counted per use)";
        }
        if (delta.count(WorkKind::kImagePixels) > 0.0) what += " painted with an image";
        return what + format(
                          " of %.3g work units (mostly %.3g %s), over device box (%.3g, "
                          "%.3g)-(%.3g, %.3g)",
                          delta.total(), delta.count(kind), work_kind_name(kind), to_d(d.left),
                          to_d(d.top), to_d(d.right), to_d(d.bottom));
    }

    template <typename... Args>
    static std::string format(const char* fmt, Args... args) {
        char buf[256];
        std::snprintf(buf, sizeof buf, fmt, args...);
        return buf;
    }

    const RenderOptions& options_;
    double limit_ = 0.0;
    double tol_ = 0.1;
    float tol_f_ = 0.1f;
    WorkReport report_;
    WorkEstimate* root_ = nullptr;
    bool stopped_ = false;
    // The source of the innermost node being walked that has one (unknown outside them).
    SourcePos where_;
    // Walked pattern tiles: a map, so many distinct tiles cost log n each to look up.
    std::map<TileKey, WorkEstimate> tiles_;
};

std::string format_count(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.2g", v);
    return buf;
}

}  // namespace

const char* work_kind_name(WorkKind kind) { return kNames[static_cast<std::size_t>(kind)]; }

double work_weight(WorkKind kind) { return kWeights[static_cast<std::size_t>(kind)]; }

void WorkEstimate::add(const WorkEstimate& other, double times) {
    for (std::size_t i = 0; i < kWorkKindCount; ++i) counts[i] += other.counts[i] * times;
}

double WorkEstimate::total() const {
    double sum = 0.0;
    for (std::size_t i = 0; i < kWorkKindCount; ++i) sum += counts[i] * kWeights[i];
    return sum;
}

WorkKind WorkEstimate::dominant() const {
    std::size_t best = 0;
    for (std::size_t i = 1; i < kWorkKindCount; ++i) {
        if (counts[i] * kWeights[i] > counts[best] * kWeights[best]) best = i;
    }
    return static_cast<WorkKind>(best);
}

WorkReport estimate_work(const Scene& scene, const RenderOptions& options, double limit) {
    return Walker(options, limit).run(scene);
}

Status check_work_report(const WorkReport& report, double limit) {
    if (!(limit > 0.0)) return Ok{};
    const double total = report.estimate.total();
    if (total <= limit) return Ok{};
    const WorkKind kind = report.estimate.dominant();
    std::string message = "the scene needs " + std::string(report.complete ? "about " : "over ") +
                          format_count(report.complete ? total : kStopFactor * limit) +
                          " units of work (mostly " + format_count(report.estimate.count(kind)) +
                          " " + work_kind_name(kind) + "), over the work limit of " +
                          format_count(limit);
    if (!report.first_over.empty()) message += "; first past it: " + report.first_over;
    return make_error(ErrorCode::kLimit, std::move(message));
}

Status check_work_budget(const Scene& scene, const RenderOptions& options) {
    const double limit = options.max_work;
    if (!(limit > 0.0)) return Ok{};  // no walk at all without a limit
    const WorkReport report = estimate_work(scene, options, limit);
    Status status = check_work_report(report, limit);
    const SourcePos& at = report.first_over_source;
    if (status || !(at.line > 0)) return status;
    return make_error(ErrorCode::kLimit, status.error().message + ", at line " +
                                             std::to_string(at.line) + ", column " +
                                             std::to_string(at.column));
}

}  // namespace vellum
