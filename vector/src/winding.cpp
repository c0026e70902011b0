// Exact winding numbers: a ray from p towards +x, crossed by each segment split into pieces
// monotonic in y. Each piece counts with the half-open rule y0 <= py < y1 (so a vertex on the
// ray is counted once), and the crossing's x is found on the true curve by bisection, which
// is exact to double precision on a monotonic piece.

#include "vellum/vector/winding.h"

#include <algorithm>

#include "bezier.h"

namespace vellum {
namespace {

using bezier::Cubic;
using bezier::Quad;
using bezier::Vec2;

struct Ray {
    double px = 0.0;
    double py = 0.0;
    int winding = 0;

    // Crossing direction of a piece from y0 to y1: +1 downwards (y increasing), -1 upwards,
    // 0 when it does not cross the ray's line under the half-open rule.
    int direction(double y0, double y1) const {
        if (y0 <= py && py < y1) return 1;
        if (y1 <= py && py < y0) return -1;
        return 0;
    }

    void line(Vec2 a, Vec2 b) {
        const int dir = direction(a.y, b.y);
        if (dir == 0) return;
        if (a.x <= px && b.x <= px) return;
        const double x = a.x + (py - a.y) * (b.x - a.x) / (b.y - a.y);
        if (x > px) winding += dir;
    }

    // A y-monotonic piece [t0, t1] of `curve` whose end points are e0 and e1 (evaluated once
    // and shared with the neighbouring pieces, so junctions count consistently). xmin and
    // xmax bound the curve's x (its control points).
    template <typename Curve>
    void piece(const Curve& c, double t0, double t1, Vec2 e0, Vec2 e1, double xmin, double xmax) {
        const int dir = direction(e0.y, e1.y);
        if (dir == 0 || xmax <= px) return;
        if (xmin > px) {
            winding += dir;
            return;
        }
        // Bisect for y(t) = py; y is monotonic on the piece, increasing when dir > 0.
        double lo = t0, hi = t1;
        for (int i = 0; i < 64 && lo < hi; ++i) {
            const double mid = 0.5 * (lo + hi);
            if (mid <= lo || mid >= hi) break;
            const double y = c.eval(mid).y;
            if ((y < py) == (dir > 0)) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        if (c.eval(0.5 * (lo + hi)).x > px) winding += dir;
    }

    template <typename Curve, std::size_t N>
    void curve(const Curve& c, const double (&ts)[N], int nt) {
        double xmin = c.p[0].x, xmax = c.p[0].x, ymin = c.p[0].y, ymax = c.p[0].y;
        for (const Vec2& q : c.p) {
            xmin = std::min(xmin, q.x);
            xmax = std::max(xmax, q.x);
            ymin = std::min(ymin, q.y);
            ymax = std::max(ymax, q.y);
        }
        // The curve lies in its control hull: skip it when the ray's line misses the hull or
        // the hull lies left of p.
        if (py < ymin || py > ymax || xmax <= px) return;
        const Vec2 last = c.p[std::size(c.p) - 1];
        double t0 = 0.0;
        Vec2 e0 = c.p[0];
        for (int i = 0; i <= nt; ++i) {
            const double t1 = i < nt ? ts[i] : 1.0;
            const Vec2 e1 = i < nt ? c.eval(t1) : last;
            piece(c, t0, t1, e0, e1, xmin, xmax);
            t0 = t1;
            e0 = e1;
        }
    }
};

}  // namespace

int winding_number(const Path& path, Point p) {
    Ray ray;
    ray.px = static_cast<double>(p.x);
    ray.py = static_cast<double>(p.y);
    Vec2 start{}, current{};
    path.for_each_segment([&](Verb verb, std::span<const Point> pts) {
        switch (verb) {
            case Verb::kMove:
                // Every subpath is treated as closed.
                if (current != start) ray.line(current, start);
                start = current = bezier::to_vec(pts[0]);
                break;
            case Verb::kLine:
            case Verb::kClose:
                ray.line(bezier::to_vec(pts[0]), bezier::to_vec(pts[1]));
                current = verb == Verb::kClose ? start : bezier::to_vec(pts[1]);
                break;
            case Verb::kQuad: {
                const Quad q{
                    {bezier::to_vec(pts[0]), bezier::to_vec(pts[1]), bezier::to_vec(pts[2])}};
                double t[1] = {};
                const int n = bezier::quad_extrema(q, 1, t);
                ray.curve(q, t, n);
                current = q.p[2];
                break;
            }
            case Verb::kCubic: {
                const Cubic c{{bezier::to_vec(pts[0]), bezier::to_vec(pts[1]),
                               bezier::to_vec(pts[2]), bezier::to_vec(pts[3])}};
                double t[2] = {};
                const int n = bezier::cubic_extrema(c, 1, t);
                ray.curve(c, t, n);
                current = c.p[3];
                break;
            }
        }
    });
    if (current != start) ray.line(current, start);
    return ray.winding;
}

}  // namespace vellum
