#include "vellum/vector/stroke.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "dash_directions.h"
#include "stroke_bezier.h"
#include "vellum/vector/dash.h"
#include "vellum/vector/flatten.h"
#include "vellum/vector/path_builder.h"

// The stroker emits each subpath as one outline, as Cairo and Skia do (ideas only, nothing
// copied): the right offset forward, the end cap, the left offset backward, the start cap; a
// closed subpath gives the right offset loop and the reversed left offset loop. At a smooth
// vertex of a flattened curve the outer side takes the miter point of the two chords' offsets
// (a round arc where that would overshoot) and the inner side the point at h along the curve's
// normal, so the nonzero winding is exactly 1 inside the stroke wherever the curve is gentler
// than h. Where it is not (tight curves, cusps, sharp inner corners on short chords) the inner
// side runs through the vertex (the pivot), which keeps the nonzero fill exact however the path
// folds. See "Emission" below for why the winding is never negative. Analytic-coverage
// rendering sums the winding over each pixel, so a single outline keeps boundary pixels right
// where a union of overlapping pieces would count the overlap twice.

namespace vellum {
namespace {

using stroke_detail::Bezier;

/// Tolerances below this are raised to it, as flatten() does (ApproximationOptions).
constexpr float kMinTolerance = 1e-4f;
/// Share of the tolerance spent on flattening curves; the rest goes to the arcs of round joins
/// and caps, so the outline stays within the whole tolerance of the exact stroke (the two
/// errors add where a round join sits on a flattened curve).
constexpr float kCurveShare = 0.75f;
constexpr float kArcShare = 0.25f;

/// The left normal of d in a y-up frame (d rotated by +90°).
Point perp(Point d) { return {-d.y, d.x}; }

Point unit(Point d) { return d / length(d); }

/// Rotates v by angle_rad (counter-clockwise in a y-up frame).
Point rotated(Point v, float angle_rad) {
    const float c = std::cos(angle_rad);
    const float s = std::sin(angle_rad);
    return {v.x * c - v.y * s, v.x * s + v.y * c};
}

/// One direction change recorded at a vertex: the path turns into `dir` there, with the style's
/// join when `styled` (a corner between segments), else smoothly (chord ↔ analytic tangent).
struct Turn {
    Point dir;
    bool styled = false;
};

/// Which ends of the stroke meet at a vertex, for merging the inner side (see side_chain).
enum class VertexEnd : std::uint8_t {
    kJoin,      ///< A chord arrives and one leaves.
    kStartCap,  ///< The start cap's face arrives (along the first tangent), a chord leaves.
    kEndCap,    ///< A chord arrives, the end cap's face leaves.
    kAlone,     ///< No chord at all (a curve that flattened to a point): never merged.
};

class Stroker {
  public:
    Stroker(const StrokeStyle& style, float tolerance)
        : style_(style),
          half_(style.width * 0.5f),
          curve_tolerance_(tolerance * kCurveShare),
          arc_tolerance_(tolerance * kArcShare),
          // SVG: the miter limit must be at least 1; smaller values act as 1.
          miter_limit_(std::max(style.miter_limit, 1.0f)) {
        // Largest angle one chord of a round join may span so that the chord stays within
        // arc_tolerance_ of the circle: sagitta h (1 - cos(a / 2)) ≤ tol. Capped at a quarter
        // turn so every arc stays well sampled.
        const float ratio = std::min(arc_tolerance_ / half_, 1.0f);
        max_arc_step_ = std::min(2.0f * std::acos(1.0f - ratio), std::numbers::pi_v<float> / 2);
        if (!(max_arc_step_ > 1e-4f)) max_arc_step_ = 1e-4f;
        // Turns whose offset moves by less than a thousandth of the arc tolerance are float
        // noise (a line tangent to an arc): treated as straight so they never split a side.
        straight_cross_ = 1e-3f * arc_tolerance_ / half_;
    }

    /// Strokes `path`; `dot_directions`, when not empty, holds per subpath the direction a
    /// zero-length subpath's square cap follows (from the dasher), else the x axis is used.
    void stroke(const Path& path, std::span<const Point> dot_directions = {}) {
        dot_directions_ = dot_directions;
        subpath_index_ = 0;
        stroke_detail::walk_subpaths(path, *this);
    }

    // walk_subpaths' sink.
    void move_to(Point p) {
        begin_subpath(p);
        ++subpath_index_;
    }
    void draw(const Bezier& segment, Point start) {
        if (!open_) begin_subpath(start);
        drawn_ = true;
        add_segment(segment);
    }

    std::optional<Path> finish() {
        if (!any_) return std::nullopt;
        return builder_.finish();
    }

  private:
    template <typename Sink>
    friend void stroke_detail::walk_subpaths(const Path&, Sink&);
    void begin_subpath(Point p) {
        open_ = true;
        drawn_ = false;
        has_segment_ = false;
        start_ = p;
        verts_.assign(1, p);
        turn_begin_.assign(1, 0);
        turns_.clear();
        first_curve_.reset();
        last_curve_.reset();
    }

    void end_subpath(bool closed) {
        if (!open_) return;
        open_ = false;
        if (!has_segment_) {
            // A lone move draws nothing; a zero-length subpath ("M p Z", "M p L p", a zero-length
            // dash) draws its caps (SVG 1.1 §11.4 and SVG 2 "zero length subpath"): a disc, a
            // square (along the path for a dash, else axis-aligned), or nothing for butt caps.
            if (drawn_) zero_length_dot(start_, dot_direction());
            return;
        }
        if (closed) {
            emit_closed();
        } else {
            emit_open();
        }
    }

    void add_segment(const Bezier& b) {
        if (b.degenerate()) return;  // zero-length segments draw nothing and have no tangent
        const Point t0 = unit(b.start_tangent());
        const Point t1 = unit(b.end_tangent());
        if (!t0.is_finite() || !t1.is_finite()) return;  // a segment too small for floats

        poly_.clear();
        poly_.push_back(b.start());
        if (b.degree == 1) {
            poly_.push_back(b.end());
        } else {
            flatten_curve(b);
        }

        const bool first = !has_segment_;
        if (first) {
            has_segment_ = true;
            first_tangent_ = t0;
        } else {
            // At the vertex where the segments meet: the last chord turns smoothly into the
            // previous segment's end tangent, then the style's join turns that into t0.
            turns_.push_back({last_tangent_, false});
            turns_.push_back({t0, true});
        }
        bool any_chord = false;
        for (std::size_t i = 1; i < poly_.size(); ++i) {
            // A chord too short for a direction is dropped: nothing to draw, no direction.
            if (!unit(poly_[i] - verts_.back()).is_finite()) continue;
            verts_.push_back(poly_[i]);
            turn_begin_.push_back(static_cast<std::uint32_t>(turns_.size()));
            any_chord = true;
        }
        // The whole curve flattened to a point: it still turns from t0 to t1 there.
        if (!any_chord) turns_.push_back({t1, false});
        // The curves whose end chords may need fitting to caps (fit_cap_chords).
        const bool fit = b.degree > 1 && any_chord;
        if (first) first_curve_ = fit ? std::optional<Bezier>(b) : std::nullopt;
        last_curve_ = fit ? std::optional<Bezier>(b) : std::nullopt;
        last_tangent_ = t1;
    }

    /// Flattens a curve into poly_ (which holds its start point) and ends it exactly at the
    /// curve's end point.
    void flatten_curve(const Bezier& b) {
        if (b.degree == 2) {
            const Point pts[3] = {b.p[0], b.p[1], b.p[2]};
            flatten_quad(pts, curve_tolerance_, poly_);
        } else {
            const Point pts[4] = {b.p[0], b.p[1], b.p[2], b.p[3]};
            flatten_cubic(pts, curve_tolerance_, poly_);
        }
        if (poly_.size() < 2) poly_.push_back(b.end());
        if (poly_.back() != b.end()) poly_.push_back(b.end());
    }

    /// Makes the chords at an open subpath's ends meet the caps (see near_end_point): inserts
    /// a point of the first / last curve next to the end vertex where needed. Only caps need
    /// it; at joins the chord polyline is offset as it is, and a short chord there would leave
    /// the next vertex no room to merge its inner side.
    void fit_cap_chords() {
        if (verts_.size() < 2) return;
        if (first_curve_) {
            if (const auto q =
                    near_end_point(*first_curve_, verts_[0], verts_[1], first_tangent_, false)) {
                verts_.insert(verts_.begin() + 1, *q);
                turn_begin_.insert(turn_begin_.begin() + 1, turn_begin_[1]);
            }
        }
        if (last_curve_) {
            const std::size_t n = verts_.size();
            if (const auto q = near_end_point(*last_curve_, verts_[n - 1], verts_[n - 2],
                                              -last_tangent_, true)) {
                verts_.insert(verts_.end() - 1, *q);
                turn_begin_.insert(turn_begin_.end() - 1, turn_begin_[n - 1]);
            }
        }
    }

    /// A chord leaving an end of a curve at angle α to the analytic tangent is fine when the
    /// inner side can meet the cap face or join on the chord's offset line (the tangent's
    /// offset point and the chord's offset line cross within half the chord, at most the curve
    /// tolerance outside the exact stroke), or when α is so small (h sin α ≤ arc tolerance)
    /// that routing through the end point overshoots by less than the tolerance. Otherwise a
    /// point of b near `end` that makes such a chord is returned, so the polyline stays on the
    /// curve; nullopt when the chord to `next` already is fine.
    std::optional<Point> near_end_point(const Bezier& b, Point end, Point next, Point tangent,
                                        bool from_end) const {
        const auto good = [&](Point q) {
            const Point d = q - end;
            const float len = length(d);
            if (!(len > 0.0f)) return false;
            const float cos_a = dot(d, tangent) / len;
            if (!(cos_a > 0.0f)) return false;
            const float sin_a = std::abs(cross(d, tangent)) / len;
            if (half_ * sin_a <= arc_tolerance_) return true;
            return half_ * sin_a / cos_a <= 0.5f * len && half_ / cos_a - half_ <= curve_tolerance_;
        };
        if (good(next)) return std::nullopt;
        const float reach = length(next - end);
        float t = 0.25f;
        for (int i = 0; i < 40; ++i, t *= 0.5f) {
            const Point q = b.eval(from_end ? 1.0f - t : t);
            if (length(q - end) < reach && good(q)) return q;
        }
        return std::nullopt;
    }

    // ---- Emission ------------------------------------------------------------------------
    //
    // Each subpath becomes one outline: the right offset forward, the end cap, the left offset
    // backward, the start cap (a closed subpath: the right offset loop and the left offset loop
    // reversed), wound positively (counter-clockwise in a y-up frame) as Cairo and Skia do; the
    // ideas are theirs, nothing is copied. As a chain of edges the outline equals the sum of
    // simple positively wound pieces — per chord the hexagon between its two ends' offset
    // points, per outer join a wedge about the vertex — because the radial edges the pieces
    // share cancel. So its winding is ≥ 1 exactly on their union (the stroke) and, where the
    // pieces do not overlap, exactly 1: the analytic coverage mask sums the winding, so an
    // overlap on the boundary would darken it.
    //
    // At each vertex and side the offset is either one merged point — on the inner side of a
    // smooth vertex the point at h along the estimated normal, of a corner the crossing of the
    // two chords' offset lines, at a cap the chord's offset line meeting the cap face; on the
    // outer side a miter tip or the join's points — or, where a merged point does not fit
    // (its chord pieces would fold: a curve tighter than h, a cusp, a sharp inner corner on a
    // short chord), the route through the pivot (docs/architecture.md §2), which is the old union
    // of pieces and stays exact under nonzero however the path folds. Each merged inner point
    // leaves its pieces' union what the pivot route's rectangles covered, within the curve
    // tolerance, so coverage never loses a point within h of the path.

    /// The offset of unit direction d on side s (+1 left, -1 right) from v.
    Point offset(Point v, Point d, float s) const { return v + perp(d) * (s * half_); }

    /// True when the turn a → b moves the offsets by float noise only.
    bool straight(Point a, Point b) const {
        return dot(a, b) > 0.0f && std::abs(cross(a, b)) <= straight_cross_;
    }

    /// The inner side of the turn a → b (not straight): +1 for a left turn or a reversal (an
    /// exact reversal turns by +π), -1 for a right turn.
    static float inner_side(Point a, Point b) { return cross(a, b) >= 0.0f ? 1.0f : -1.0f; }

    /// Appends p to `out`, dropping duplicates, spikes (A B A → A) and the middle of three
    /// points running straight on; none of these changes the winding anywhere.
    static void push(std::vector<Point>& out, Point p) {
        if (!out.empty() && out.back() == p) return;
        const std::size_t n = out.size();
        if (n >= 2 && out[n - 2] == p) {
            out.pop_back();
            return;
        }
        if (n >= 2) {
            const Point u = out[n - 1] - out[n - 2];
            const Point w = p - out[n - 1];
            // Relative 1e-6: the middle point is within float noise of the line.
            if (dot(u, w) > 0.0f && std::abs(cross(u, w)) <= 1e-6f * length(u) * length(w)) {
                out.back() = p;
                return;
            }
        }
        out.push_back(p);
    }

    /// Appends the points of the join a → b on its outer side s. The chain is on a's offset
    /// line, and has emitted offset(v, a, s) unless `on_line`. Returns true when the chain
    /// ends on b's offset line at a miter tip without emitting offset(v, b, s), false when it
    /// ends at offset(v, b, s).
    bool outer_points(Point v, Point a, Point b, bool styled, float s, bool on_line,
                      std::vector<Point>& out) {
        const float c = cross(a, b);
        const float d = dot(a, b);
        // The signed turn in (-π, π]; an exact reversal turns by +π.
        const float turn = c == 0.0f && d < 0.0f ? std::numbers::pi_v<float> : std::atan2(c, d);
        const Point o1 = perp(a) * (s * half_);
        const Point o2 = perp(b) * (s * half_);
        // The tip is h / cos(turn / 2) from the pivot along the bisector.
        const float cos_half = std::sqrt(std::max(0.5f * (1.0f + d), 0.0f));
        const float reach = half_ / cos_half;
        const Point bisector = unit(o1 + o2);
        const bool tip_ok = bisector.is_finite() && std::isfinite(reach);
        LineJoin kind = styled ? style_.join : LineJoin::kRound;
        if (!styled && tip_ok && reach - half_ <= arc_tolerance_) {
            // A smooth vertex: the miter point is within the arc tolerance of the round join.
            // It lies on both offset lines, so the offset points around it are not needed.
            push(out, v + bisector * reach);
            return true;
        }
        if (kind == LineJoin::kMiter) {
            // Miter length / width = 1 / sin(θ/2), θ the angle between the segments
            // (π - |turn|), and sin²(θ/2) = (1 + a·b) / 2, so the miter is kept while
            // limit² (1 + a·b) ≥ 2 (SVG 1.1 §11.4 stroke-miterlimit).
            if (miter_limit_ * miter_limit_ * (1.0f + d) >= 2.0f && tip_ok) {
                push(out, v + bisector * reach);
                return true;
            }
            kind = LineJoin::kBevel;
        }
        if (on_line) push(out, v + o1);
        if (kind == LineJoin::kRound) {
            const float steps = std::ceil(std::abs(turn) / max_arc_step_);
            const int n = std::max(1, static_cast<int>(std::min(steps, 4096.0f)));
            for (int k = 1; k < n; ++k) {
                push(out, v + rotated(o1, turn * static_cast<float>(k) / static_cast<float>(n)));
            }
        }
        push(out, v + o2);
        return false;
    }

    /// Appends side s of the vertex v whose directions (dirs_[0] arriving, dirs_.back()
    /// leaving, styled_[k] for the turn into dirs_[k]) are gathered. `room_in` / `room_out`
    /// are the lengths of the arriving / leaving chords the merged point may take. Returns the
    /// length taken from the arriving chord (back) and the leaving one (fwd); with no output
    /// vector, only that (what a merge would take, zero when none is possible).
    std::pair<float, float> side_chain(Point v, float s, VertexEnd end, float room_in,
                                       float room_out, std::vector<Point>* out_or_null) {
        const std::size_t m = dirs_.size() - 1;
        bool all_inner = true;
        for (std::size_t k = 1; k <= m && all_inner; ++k) {
            const Point a = dirs_[k - 1];
            const Point b = dirs_[k];
            if (!straight(a, b) && inner_side(a, b) != s) all_inner = false;
        }
        const Point a = dirs_.front();
        const Point b = dirs_.back();
        const float c = cross(a, b);
        const float d = dot(a, b);
        // Which merged point to try depends on the geometry only, never on the room, so the
        // first pass (no output) and the second choose alike and a vertex never takes more
        // than it announced.
        const float turn = std::atan2(c, d);
        const float share = len_in_ + len_out_ > 0.0f ? len_in_ / (len_in_ + len_out_) : 0.5f;
        const Point t = rotated(a, turn * share);
        // The normal point's inner edges run h·cos α from the chords (α between t and a chord)
        // instead of h: allowed while h (1 - cos α) stays within the curve tolerance. That
        // fails where the curve is tighter than about h (the inner offset folds there) or the
        // flattener's points hug a sharp bend.
        const float min_cos = 1.0f - curve_tolerance_ / half_;
        const bool normal_ok = dot(t, a) >= min_cos && dot(t, b) >= min_cos;
        if (all_inner && end == VertexEnd::kJoin && m == 1 && styled_[1] == 0 && normal_ok) {
            // A smooth vertex (inside a curve, or where segments meet tangentially): the inner
            // offset goes along the curve's normal, the tangent estimated by splitting the
            // turn in proportion to the chords (exact for points on a circle: a chord makes
            // half its arc's angle with the tangent). Each chord then loses h·sin of its own
            // half angle, about h / 2R of its length, so neighbouring pieces fit however
            // unevenly the flattener spaced the points; the miter point would take
            // h·tan(turn/2) from both chords, too much for a short chord beside a long one.
            const float back = s * half_ * cross(a, t);
            const float fwd = s * half_ * cross(t, b);
            if (back >= 0.0f && fwd >= 0.0f && back <= room_in && fwd <= room_out) {
                if (out_or_null) push(*out_or_null, offset(v, t, s));
                return {back, fwd};
            }
        } else if (all_inner && end == VertexEnd::kJoin && 1.0f + d > 1e-6f) {
            // A corner: the miter point of the two chords' offset lines, h·tan(turn/2) back
            // along a and forward along b (the offsets meet there, so the pieces only touch).
            const float take = s * half_ * c / (1.0f + d);
            if (take >= 0.0f && take <= room_in && take <= room_out) {
                if (out_or_null) {
                    push(*out_or_null, v + (perp(a) + perp(b)) * (s * half_ / (1.0f + d)));
                }
                return {take, take};
            }
        } else if (all_inner && (end == VertexEnd::kStartCap || end == VertexEnd::kEndCap) &&
                   d > 0.0f) {
            // The chord's offset line meets the cap face (normal to the analytic tangent at v)
            // h·tan α along the chord, h / cos α from v: the cap stays normal to the tangent.
            const float take = s * half_ * c / d;
            const bool start = end == VertexEnd::kStartCap;
            if (take >= 0.0f && take <= (start ? room_out : room_in) &&
                half_ / d - half_ <= curve_tolerance_) {
                if (!out_or_null) return {start ? 0.0f : take, start ? take : 0.0f};
                if (start) {
                    push(*out_or_null, offset(v, b, s) + b * take);
                    return {0.0f, take};
                }
                push(*out_or_null, offset(v, a, s) - a * take);
                return {take, 0.0f};
            }
        }
        if (!out_or_null) return {0.0f, 0.0f};
        std::vector<Point>& out = *out_or_null;
        // The general route: per turn, the join points on its outer side, the pivot on its
        // inner side. The chain arrives on the arriving chord's offset line; `on_line` says it
        // is on the current direction's offset line but has not yet emitted that offset point,
        // which a pivot or an arc must start from (points further along the line need not).
        bool on_line = true;
        for (std::size_t k = 1; k <= m; ++k) {
            const Point ka = dirs_[k - 1];
            const Point kb = dirs_[k];
            if (straight(ka, kb)) continue;  // the offset moves by float noise: stay on line
            if (inner_side(ka, kb) == s) {
                if (on_line) push(out, offset(v, ka, s));
                push(out, v);
                push(out, offset(v, kb, s));
                on_line = false;
            } else {
                on_line = outer_points(v, ka, kb, styled_[k] != 0, s, on_line, out);
            }
        }
        // The next chain (or the end cap) starts on the leaving direction's offset line.
        return {0.0f, 0.0f};
    }

    /// Gathers into dirs_ / styled_ the arriving direction, the turns recorded at vertex i and
    /// the leaving direction (reached smoothly).
    void gather(Point in, std::size_t i, Point out_dir, bool clear = true) {
        if (clear) {
            dirs_.clear();
            styled_.clear();
            dirs_.push_back(in);
            styled_.push_back(0);
        }
        for (std::uint32_t k = turn_begin_[i]; k < turn_end(i); ++k) {
            dirs_.push_back(turns_[k].dir);
            styled_.push_back(turns_[k].styled ? 1 : 0);
        }
        if (out_dir.is_finite()) {
            dirs_.push_back(out_dir);
            styled_.push_back(0);
        }
    }

    /// A join whose styled turns are all negligible (segments meeting tangentially, an S-bend
    /// between curves) is a smooth vertex of the chord polyline: one smooth turn from the
    /// arriving chord to the leaving one. Offsetting the polyline there keeps the curve error;
    /// splitting it into turns of opposite sides would route both sides through the pivot.
    void collapse_smooth() {
        for (std::size_t k = 1; k < dirs_.size(); ++k) {
            if (styled_[k] == 0) continue;
            // A corner so slight that every join style is within a tenth of the arc tolerance
            // of the others (a bevel cuts h (1 - cos(turn/2)) off the miter): the tangents of
            // curves meant to meet smoothly differ by float error in their control points.
            const float d = dot(dirs_[k - 1], dirs_[k]);
            const float cos_half = std::sqrt(std::max(0.5f * (1.0f + d), 0.0f));
            if (!(d > 0.0f && half_ * (1.0f - cos_half) <= 0.1f * arc_tolerance_)) return;
        }
        const Point out_dir = dirs_.back();
        dirs_.resize(1);
        styled_.resize(1);
        dirs_.push_back(out_dir);
        styled_.push_back(0);
    }

    std::uint32_t turn_end(std::size_t i) const {
        return i + 1 < turn_begin_.size() ? turn_begin_[i + 1]
                                          : static_cast<std::uint32_t>(turns_.size());
    }

    /// Fills chord_dir_ / chord_len_ for verts_[0, count), closing the loop when `closed`.
    void measure_chords(std::size_t count, bool closed) {
        chord_dir_.clear();
        chord_len_.clear();
        const std::size_t chords = closed ? count : count - 1;
        for (std::size_t i = 0; i < chords; ++i) {
            const Point d = verts_[(i + 1) % count] - verts_[i];
            chord_len_.push_back(length(d));
            chord_dir_.push_back(unit(d));
        }
    }

    /// Gathers vertex i's directions into dirs_ / styled_ and says which ends meet there.
    VertexEnd prepare(std::size_t i, std::size_t count, bool closed) {
        const std::size_t chords = chord_len_.size();
        VertexEnd end = VertexEnd::kJoin;
        if (closed) {
            const std::size_t in = (i + chords - 1) % chords;
            if (i == 0) {
                // The closing vertex: the last chord, the closing point's own turns, the last
                // segment's end tangent, the style's join to the first tangent, the first
                // vertex's turns, the first chord.
                gather(chord_dir_[in], count, kNoPoint);
                dirs_.push_back(last_tangent_);
                styled_.push_back(0);
                dirs_.push_back(first_tangent_);
                styled_.push_back(1);
                gather(Point{}, 0, chord_dir_[0], false);
            } else {
                gather(chord_dir_[in], i, chord_dir_[i]);
            }
        } else if (count == 1) {
            end = VertexEnd::kAlone;
            gather(first_tangent_, 0, last_tangent_);
        } else if (i == 0) {
            end = VertexEnd::kStartCap;
            gather(first_tangent_, 0, chord_dir_[0]);
        } else if (i + 1 == count) {
            end = VertexEnd::kEndCap;
            gather(chord_dir_[i - 1], i, last_tangent_);
        } else {
            gather(chord_dir_[i - 1], i, chord_dir_[i]);
        }
        if (end == VertexEnd::kJoin) collapse_smooth();
        const std::size_t in = (i + chords - 1) % chords;
        len_in_ = closed || i > 0 ? chord_len_[in] : 0.0f;
        len_out_ = closed || i + 1 < count ? chord_len_[i] : 0.0f;
        return end;
    }

    /// The room a vertex may take on a chord of length `len` when it wants `mine` and the
    /// chord's other end wants `other`: all but the other's share when both fit; else the
    /// larger want gives way (both when equal), so a short chord between a gentle and a sharp
    /// vertex still lets the gentle one merge.
    static float room(float mine, float other, float len) {
        if (mine + other <= len || !(other > mine)) return len - other;
        return len;
    }

    /// Emits one side chain per vertex into right_ and left_ (both in path order). A first
    /// pass records what each vertex wants to take from its chords, so that the two ends of a
    /// chord never take more than its length between them (their pieces would overlap).
    void emit_sides(std::size_t count, bool closed) {
        right_.clear();
        left_.clear();
        const std::size_t chords = chord_len_.size();
        want_.assign(count, {});
        constexpr float kAll = std::numeric_limits<float>::infinity();
        for (std::size_t i = 0; i < count; ++i) {
            const VertexEnd end = prepare(i, count, closed);
            for (int side = 0; side < 2; ++side) {
                const float s = side == 0 ? -1.0f : 1.0f;
                const auto [back, fwd] = side_chain(verts_[i], s, end, kAll, kAll, nullptr);
                want_[i].back[side] = back;
                want_[i].fwd[side] = fwd;
            }
        }
        for (std::size_t i = 0; i < count; ++i) {
            const VertexEnd end = prepare(i, count, closed);
            const bool has_in = closed || i > 0;
            const bool has_out = closed || i + 1 < count;
            const std::size_t prev = (i + count - 1) % count;
            const std::size_t next = (i + 1) % count;
            for (int side = 0; side < 2; ++side) {
                float room_in = 0.0f;
                float room_out = 0.0f;
                if (end != VertexEnd::kAlone && has_in) {
                    room_in = room(want_[i].back[side], want_[prev].fwd[side],
                                   chord_len_[(i + chords - 1) % chords]);
                }
                if (end != VertexEnd::kAlone && has_out) {
                    room_out = room(want_[i].fwd[side], want_[next].back[side], chord_len_[i]);
                }
                const float s = side == 0 ? -1.0f : 1.0f;
                side_chain(verts_[i], s, end, room_in, room_out, side == 0 ? &right_ : &left_);
            }
        }
    }

    void emit_open() {
        fit_cap_chords();
        const std::size_t count = verts_.size();
        measure_chords(count, false);
        emit_sides(count, false);
        outline_.clear();
        cap_points(verts_.front(), -first_tangent_, outline_);
        for (const Point p : right_) push(outline_, p);
        cap_points(verts_.back(), last_tangent_, outline_);
        for (auto it = left_.rbegin(); it != left_.rend(); ++it) push(outline_, *it);
        emit_contour(outline_);
    }

    void emit_closed() {
        // The closing line (or the last segment) ends on the start point: that vertex is the
        // start vertex; its turns are gathered with vertex 0's.
        const std::size_t count = verts_.size() - 1;
        if (count < 2) {
            // Everything flattened to (nearly) one point: its joins as wedges about it.
            emit_point_joins();
            return;
        }
        measure_chords(count, true);
        emit_sides(count, true);
        emit_contour(right_);
        outline_.clear();
        for (auto it = left_.rbegin(); it != left_.rend(); ++it) push(outline_, *it);
        emit_contour(outline_);
    }

    /// A closed subpath that flattened to a point: each turn's outer join as a wedge about it
    /// (the turns from the first tangent round to the closing join back to it).
    void emit_point_joins() {
        const Point v = verts_.front();
        dirs_.assign(1, first_tangent_);
        styled_.assign(1, 0);
        for (std::size_t i = 0; i < verts_.size(); ++i) gather(Point{}, i, kNoPoint, false);
        dirs_.push_back(last_tangent_);
        styled_.push_back(0);
        dirs_.push_back(first_tangent_);
        styled_.push_back(1);
        for (std::size_t k = 1; k < dirs_.size(); ++k) {
            const Point a = dirs_[k - 1];
            const Point b = dirs_[k];
            if (straight(a, b)) continue;
            const float s = -inner_side(a, b);
            outline_.assign(1, v);
            push(outline_, offset(v, a, s));
            if (outer_points(v, a, b, styled_[k] != 0, s, false, outline_)) {
                push(outline_, offset(v, b, s));
            }
            // Wedges on the right run clockwise: reversed, every piece winds positively.
            if (s < 0.0f) std::reverse(outline_.begin(), outline_.end());
            emit_contour(outline_);
        }
    }

    /// Emits pts as one closed contour (nothing when it has no area).
    void emit_contour(std::vector<Point>& pts) {
        while (pts.size() >= 2 && pts.back() == pts.front()) pts.pop_back();
        if (pts.size() < 3) return;
        builder_.move_to(pts[0]);
        for (std::size_t i = 1; i < pts.size(); ++i) builder_.line_to(pts[i]);
        builder_.close();
        any_ = true;
    }

    /// Appends the cap at `at` for an end leaving in unit direction d (away from the stroke),
    /// from the offset right of d to the offset left of it (counter-clockwise about `at`).
    void cap_points(Point at, Point d, std::vector<Point>& out) const {
        const Point n = perp(d) * half_;
        switch (style_.cap) {
            case LineCap::kButt:
                push(out, at - n);
                push(out, at + n);
                return;
            case LineCap::kRound: {
                // Half disc from the right side through d to the left side.
                const float steps = std::ceil(std::numbers::pi_v<float> / max_arc_step_);
                const int count = std::max(1, static_cast<int>(std::min(steps, 4096.0f)));
                for (int k = 0; k <= count; ++k) {
                    const float a = std::numbers::pi_v<float> * static_cast<float>(k) /
                                    static_cast<float>(count);
                    push(out, at + rotated(-n, a));
                }
                return;
            }
            case LineCap::kSquare: {
                const Point f = d * half_;
                push(out, at - n);
                push(out, at - n + f);
                push(out, at + n + f);
                push(out, at + n);
                return;
            }
        }
    }

    /// The direction recorded for the current subpath (a zero-length dash), or the x axis.
    Point dot_direction() const {
        if (subpath_index_ == 0 || subpath_index_ > dot_directions_.size()) return {1.0f, 0.0f};
        const Point d = dot_directions_[subpath_index_ - 1];
        return d.is_finite() ? d : Point{1.0f, 0.0f};
    }

    /// A zero-length subpath at p: a disc for round caps, a square of side w along `dir` for
    /// square caps (SVG: aligned with the user x axis when there is no direction, along the
    /// path for a zero-length dash), nothing for butt caps.
    void zero_length_dot(Point p, Point dir) {
        switch (style_.cap) {
            case LineCap::kButt:
                return;
            case LineCap::kRound: {
                const float steps = std::ceil(2.0f * std::numbers::pi_v<float> / max_arc_step_);
                const int n = std::max(4, static_cast<int>(std::min(steps, 4096.0f)));
                builder_.move_to(p + Point{half_, 0.0f});
                for (int k = 1; k < n; ++k) {
                    const float a = 2.0f * std::numbers::pi_v<float> * static_cast<float>(k) /
                                    static_cast<float>(n);
                    builder_.line_to(p + Point{half_ * std::cos(a), half_ * std::sin(a)});
                }
                builder_.close();
                any_ = true;
                return;
            }
            case LineCap::kSquare: {
                // Wound positively: -d-n, d-n, d+n, -d+n for the axis d and its left normal n.
                const Point d = dir * half_;
                const Point n = perp(dir) * half_;
                builder_.move_to(p - d - n).line_to(p + d - n).line_to(p + d + n).line_to(p - d +
                                                                                          n);
                builder_.close();
                any_ = true;
                return;
            }
        }
    }

    /// "No leaving direction" for gather().
    static constexpr Point kNoPoint{std::numeric_limits<float>::infinity(), 0.0f};

    const StrokeStyle& style_;
    float half_;
    float curve_tolerance_;
    float arc_tolerance_;
    float miter_limit_;
    float max_arc_step_ = 0.0f;
    float straight_cross_ = 0.0f;

    PathBuilder builder_;
    bool any_ = false;
    std::vector<Point> poly_;  // the current segment flattened, reused

    std::span<const Point> dot_directions_;
    std::size_t subpath_index_ = 0;  // 1-based index of the current subpath

    // The current subpath: its polyline, and per vertex the turns recorded there
    // (turns_[turn_begin_[i], turn_begin_[i + 1])).
    bool open_ = false;
    bool drawn_ = false;  // a drawing verb was seen (so a zero-length subpath draws caps)
    bool has_segment_ = false;
    Point start_{};
    Point first_tangent_{};
    Point last_tangent_{};
    std::vector<Point> verts_;
    std::vector<std::uint32_t> turn_begin_;
    std::vector<Turn> turns_;
    std::optional<Bezier> first_curve_;
    std::optional<Bezier> last_curve_;

    // Emission scratch, reused.
    std::vector<Point> dirs_;
    std::vector<std::uint8_t> styled_;
    std::vector<Point> chord_dir_;
    std::vector<float> chord_len_;
    std::vector<Point> right_;
    std::vector<Point> left_;
    std::vector<Point> outline_;
    /// What each vertex wants to take from its arriving / leaving chord, per side (0 right).
    struct Want {
        float back[2] = {0.0f, 0.0f};
        float fwd[2] = {0.0f, 0.0f};
    };
    std::vector<Want> want_;
    float len_in_ = 0.0f;   // the current vertex's arriving chord length (0 at a start cap)
    float len_out_ = 0.0f;  // its leaving chord length (0 at an end cap)
};

}  // namespace

std::optional<Path> stroke_to_path(const Path& path, const StrokeStyle& style, float tolerance) {
    if (!(style.width > 0.0f) || !std::isfinite(style.width) || path.empty()) return std::nullopt;
    // NaN and non-positive tolerances become the minimum, as flatten() does.
    if (!(tolerance >= kMinTolerance)) tolerance = kMinTolerance;

    const std::vector<float> dashes = normalize_dashes(style.dashes);
    if (!dashes.empty()) {
        std::vector<Point> directions;
        const std::optional<Path> dashed = stroke_detail::dash_path_with_directions(
            path, dashes, style.dash_offset, tolerance, &directions);
        if (!dashed) return std::nullopt;
        Stroker stroker(style, tolerance);
        stroker.stroke(*dashed, directions);
        return stroker.finish();
    }
    Stroker stroker(style, tolerance);
    stroker.stroke(path);
    return stroker.finish();
}

}  // namespace vellum
