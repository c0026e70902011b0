// Path bounds and transformation.

#include "vellum/vector/path.h"

#include "bezier.h"

namespace vellum {

Rect Path::control_bounds() const {
    Rect r = Rect::empty();
    for (const Point& p : points_) r = r.joined(p);
    return r;
}

Rect Path::tight_bounds() const {
    // On-curve points plus the axis extrema of each curve, where the derivative of x or y
    // vanishes (solved in double, bezier.h).
    Rect r = Rect::empty();
    for_each_segment([&](Verb verb, std::span<const Point> pts) {
        switch (verb) {
            case Verb::kMove:
                r = r.joined(pts[0]);
                break;
            case Verb::kLine:
                r = r.joined(pts[1]);
                break;
            case Verb::kQuad: {
                const bezier::Quad q{
                    {bezier::to_vec(pts[0]), bezier::to_vec(pts[1]), bezier::to_vec(pts[2])}};
                r = r.joined(pts[2]);
                for (int axis = 0; axis < 2; ++axis) {
                    double t[1] = {};
                    if (bezier::quad_extrema(q, axis, t) == 1) {
                        r = r.joined(bezier::to_point(q.eval(t[0])));
                    }
                }
                break;
            }
            case Verb::kCubic: {
                const bezier::Cubic c{{bezier::to_vec(pts[0]), bezier::to_vec(pts[1]),
                                       bezier::to_vec(pts[2]), bezier::to_vec(pts[3])}};
                r = r.joined(pts[3]);
                for (int axis = 0; axis < 2; ++axis) {
                    double t[2] = {};
                    const int n = bezier::cubic_extrema(c, axis, t);
                    for (int i = 0; i < n; ++i) r = r.joined(bezier::to_point(c.eval(t[i])));
                }
                break;
            }
            case Verb::kClose:
                break;
        }
    });
    return r;
}

Path Path::transformed(const Transform& t) const {
    Path out;
    out.verbs_ = verbs_;
    out.points_.reserve(points_.size());
    for (const Point& p : points_) out.points_.push_back(t.map(p));
    return out;
}

}  // namespace vellum
