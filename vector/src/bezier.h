#pragma once

// Private curve helpers for vector/: evaluation, splitting, derivative roots and extrema of
// quadratic and cubic Béziers, all in double (STYLE.md: double where the maths is delicate).
// Header-only so the stroker, dasher, flattener and winding code can share them.

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "vellum/vector/point.h"

namespace vellum::bezier {

using Vec2 = glm::dvec2;

inline Vec2 to_vec(Point p) { return {static_cast<double>(p.x), static_cast<double>(p.y)}; }
inline Point to_point(Vec2 v) { return {static_cast<float>(v.x), static_cast<float>(v.y)}; }

/// z of the 3D cross product (positive when b is clockwise of a on screen, y down).
inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }

/// A quadratic Bézier in double: p[0] start, p[1] control, p[2] end.
struct Quad {
    Vec2 p[3];

    static Quad from(const Point (&pts)[3]) {
        return {{to_vec(pts[0]), to_vec(pts[1]), to_vec(pts[2])}};
    }
    Vec2 eval(double t) const {
        const double mt = 1.0 - t;
        return p[0] * (mt * mt) + p[1] * (2.0 * mt * t) + p[2] * (t * t);
    }
    /// The derivative B'(t).
    Vec2 deriv(double t) const { return ((p[1] - p[0]) * (1.0 - t) + (p[2] - p[1]) * t) * 2.0; }
};

/// A cubic Bézier in double: p[0] start, p[1] and p[2] controls, p[3] end.
struct Cubic {
    Vec2 p[4];

    static Cubic from(const Point (&pts)[4]) {
        return {{to_vec(pts[0]), to_vec(pts[1]), to_vec(pts[2]), to_vec(pts[3])}};
    }
    Vec2 eval(double t) const {
        const double mt = 1.0 - t;
        return p[0] * (mt * mt * mt) + p[1] * (3.0 * mt * mt * t) + p[2] * (3.0 * mt * t * t) +
               p[3] * (t * t * t);
    }
    /// The derivative B'(t).
    Vec2 deriv(double t) const {
        const double mt = 1.0 - t;
        return ((p[1] - p[0]) * (mt * mt) + (p[2] - p[1]) * (2.0 * mt * t) +
                (p[3] - p[2]) * (t * t)) *
               3.0;
    }
    /// The piece of the curve over [t0, t1], reparametrised to [0, 1] (Hermite form: the end
    /// points plus the end derivatives scaled by the interval length / 3).
    Cubic segment(double t0, double t1) const {
        const double h = (t1 - t0) / 3.0;
        const Vec2 a = t0 == 0.0 ? p[0] : eval(t0);
        const Vec2 b = t1 == 1.0 ? p[3] : eval(t1);
        return {{a, a + deriv(t0) * h, b - deriv(t1) * h, b}};
    }
    /// Splits at t by de Casteljau's construction.
    void split(double t, Cubic& left, Cubic& right) const {
        const Vec2 ab = glm::mix(p[0], p[1], t);
        const Vec2 bc = glm::mix(p[1], p[2], t);
        const Vec2 cd = glm::mix(p[2], p[3], t);
        const Vec2 abc = glm::mix(ab, bc, t);
        const Vec2 bcd = glm::mix(bc, cd, t);
        const Vec2 mid = glm::mix(abc, bcd, t);
        left = {{p[0], ab, abc, mid}};
        right = {{mid, bcd, cd, p[3]}};
    }
};

/// Real roots of a·t² + b·t + c = 0 written to roots (up to 2, unsorted); degenerates to the
/// linear case when a is negligible. Returns the root count; 0 for the all-zero equation.
/// Uses the cancellation-free form q = -(b + sign(b)·sqrt(disc))/2 (Numerical Recipes §5.6).
inline int solve_quadratic(double a, double b, double c, double (&roots)[2]) {
    const double scale = std::max({std::abs(a), std::abs(b), std::abs(c)});
    if (scale == 0.0 || !std::isfinite(scale)) return 0;
    // Relative to the largest coefficient, a tiny `a` makes the quadratic root huge and
    // inaccurate; the linear root is the one that matters inside [0, 1].
    if (std::abs(a) <= 1e-12 * scale) {
        if (b == 0.0) return 0;
        roots[0] = -c / b;
        return 1;
    }
    const double disc = b * b - 4.0 * a * c;
    if (disc < 0.0) return 0;
    const double sq = std::sqrt(disc);
    const double q = -0.5 * (b + std::copysign(sq, b));
    roots[0] = q / a;
    if (q == 0.0) return 1;  // b = 0 and c = 0: double root at 0
    roots[1] = c / q;
    return disc == 0.0 ? 1 : 2;
}

/// The roots of a·t² + b·t + c strictly inside (0, 1), sorted ascending. Returns the count.
inline int unit_quadratic_roots(double a, double b, double c, double (&out)[2]) {
    double r[2];
    const int n = solve_quadratic(a, b, c, r);
    int k = 0;
    for (int i = 0; i < n; ++i) {
        if (r[i] > 0.0 && r[i] < 1.0) out[k++] = r[i];
    }
    if (k == 2 && out[0] > out[1]) std::swap(out[0], out[1]);
    if (k == 2 && out[0] == out[1]) k = 1;
    return k;
}

/// The parameters in (0, 1) where the quadratic's coordinate `axis` (0 = x, 1 = y) has an
/// extremum. Returns 0 or 1.
inline int quad_extrema(const Quad& q, int axis, double (&out)[1]) {
    // B'(t)/2 = (p1 - p0) + t·(p0 - 2p1 + p2)
    const double d0 = q.p[1][axis] - q.p[0][axis];
    const double dd = q.p[0][axis] - 2.0 * q.p[1][axis] + q.p[2][axis];
    if (dd == 0.0) return 0;
    const double t = -d0 / dd;
    if (!(t > 0.0 && t < 1.0)) return 0;
    out[0] = t;
    return 1;
}

/// The parameters in (0, 1) where the cubic's coordinate `axis` has an extremum, sorted.
inline int cubic_extrema(const Cubic& c, int axis, double (&out)[2]) {
    // B'(t)/3 = A·t² + B·t + C with A = p3 - 3p2 + 3p1 - p0, B = 2(p2 - 2p1 + p0), C = p1 - p0.
    const double p0 = c.p[0][axis], p1 = c.p[1][axis], p2 = c.p[2][axis], p3 = c.p[3][axis];
    const double a = p3 - 3.0 * p2 + 3.0 * p1 - p0;
    const double b = 2.0 * (p2 - 2.0 * p1 + p0);
    const double cc = p1 - p0;
    return unit_quadratic_roots(a, b, cc, out);
}

}  // namespace vellum::bezier
