#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "vellum/vector/point.h"
#include "vellum/vector/rect.h"
#include "vellum/vector/transform.h"

namespace vellum {

/// Path verbs. Each verb consumes a fixed number of points from the point array:
/// kMove 1, kLine 1, kQuad 2 (control, end), kCubic 3 (control 1, control 2, end), kClose 0.
enum class Verb : std::uint8_t { kMove, kLine, kQuad, kCubic, kClose };

/// Points consumed by a verb.
constexpr int point_count(Verb v) {
    switch (v) {
        case Verb::kMove:
        case Verb::kLine:
            return 1;
        case Verb::kQuad:
            return 2;
        case Verb::kCubic:
            return 3;
        case Verb::kClose:
            return 0;
    }
    return 0;
}

/// How the inside of a path is decided from the winding number at a point.
enum class FillRule : std::uint8_t {
    kNonZero,  ///< Inside where the winding number is not zero (SVG's default).
    kEvenOdd,  ///< Inside where the winding number is odd.
};

/// True when a point with winding number `winding` is inside under `rule`.
constexpr bool is_inside(int winding, FillRule rule) {
    return rule == FillRule::kNonZero ? winding != 0 : (winding & 1) != 0;
}

/// An immutable path: verbs plus points, in user units. Every subpath starts with kMove
/// (PathBuilder guarantees it); all points are finite. Made only by PathBuilder or by path
/// operations, so no half-valid path exists.
class Path {
  public:
    /// The empty path.
    Path() = default;

    std::span<const Verb> verbs() const { return verbs_; }
    std::span<const Point> points() const { return points_; }
    bool empty() const { return verbs_.empty(); }

    /// The bounds of every point, control points included. Empty rect for an empty path.
    Rect control_bounds() const;
    /// The tight bounds of the curve itself, from the extrema of each segment. A path made of a
    /// lone move has the zero-size bounds of that point.
    Rect tight_bounds() const;
    /// The path with every point mapped by t (curves stay curves: affine maps preserve them).
    Path transformed(const Transform& t) const;
    /// True when p is inside the path's fill area under `rule`, every subpath treated as
    /// closed: the exact winding number of winding.h (curves not flattened). Points exactly on
    /// the boundary may count either way. Default rule: kNonZero.
    bool contains(Point p, FillRule rule = FillRule::kNonZero) const;

    /// Calls f(verb, pts) for each verb, where pts holds the verb's start point first
    /// (the current point; for kMove the point itself) followed by its points: kMove {p},
    /// kLine {p0, p1}, kQuad {p0, c, p1}, kCubic {p0, c1, c2, p1}, kClose {last, first}.
    template <typename F>
    void for_each_segment(F&& f) const;

    friend bool operator==(const Path&, const Path&) = default;

  private:
    friend class PathBuilder;
    std::vector<Verb> verbs_;
    std::vector<Point> points_;
};

template <typename F>
void Path::for_each_segment(F&& f) const {
    std::size_t pi = 0;
    Point start{};
    Point current{};
    for (Verb v : verbs_) {
        switch (v) {
            case Verb::kMove: {
                current = start = points_[pi++];
                const Point pts[1] = {current};
                f(v, std::span<const Point>(pts, 1));
                break;
            }
            case Verb::kLine: {
                const Point pts[2] = {current, points_[pi]};
                current = points_[pi++];
                f(v, std::span<const Point>(pts, 2));
                break;
            }
            case Verb::kQuad: {
                const Point pts[3] = {current, points_[pi], points_[pi + 1]};
                current = points_[pi + 1];
                pi += 2;
                f(v, std::span<const Point>(pts, 3));
                break;
            }
            case Verb::kCubic: {
                const Point pts[4] = {current, points_[pi], points_[pi + 1], points_[pi + 2]};
                current = points_[pi + 2];
                pi += 3;
                f(v, std::span<const Point>(pts, 4));
                break;
            }
            case Verb::kClose: {
                const Point pts[2] = {current, start};
                current = start;
                f(v, std::span<const Point>(pts, 2));
                break;
            }
        }
    }
}

}  // namespace vellum
