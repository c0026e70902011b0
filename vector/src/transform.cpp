// Affine transforms in double; plain arithmetic on the six coefficients is clearer here than
// a 3×3 matrix type, and it is what glm::dmat3 would compute.

#include "vellum/vector/transform.h"

#include <cmath>

namespace vellum {

Transform Transform::rotate(double angle_rad) {
    const double c = std::cos(angle_rad);
    const double s = std::sin(angle_rad);
    // SVG's rotate(a) = matrix(cos a, sin a, -sin a, cos a, 0, 0): with y down, positive angles
    // turn the x axis towards the y axis, clockwise on screen.
    return {c, s, -s, c, 0, 0};
}

Transform Transform::rotate(double angle_rad, double cx, double cy) {
    return translate(cx, cy) * rotate(angle_rad) * translate(-cx, -cy);
}

Transform Transform::skew_x(double angle_rad) { return {1, 0, std::tan(angle_rad), 1, 0, 0}; }

Transform Transform::skew_y(double angle_rad) { return {1, std::tan(angle_rad), 0, 1, 0, 0}; }

Transform operator*(const Transform& l, const Transform& r) {
    // The product of the 3×3 matrices [a c e; b d f; 0 0 1], l on the left.
    return {l.a_ * r.a_ + l.c_ * r.b_,        l.b_ * r.a_ + l.d_ * r.b_,
            l.a_ * r.c_ + l.c_ * r.d_,        l.b_ * r.c_ + l.d_ * r.d_,
            l.a_ * r.e_ + l.c_ * r.f_ + l.e_, l.b_ * r.e_ + l.d_ * r.f_ + l.f_};
}

std::optional<Transform> Transform::inverted() const {
    const double det = determinant();
    if (det == 0.0 || !std::isfinite(det)) return std::nullopt;
    const double inv = 1.0 / det;
    const Transform t{d_ * inv,
                      -b_ * inv,
                      -c_ * inv,
                      a_ * inv,
                      (c_ * f_ - d_ * e_) * inv,
                      (b_ * e_ - a_ * f_) * inv};
    // A determinant near the smallest double makes 1/det overflow.
    if (!t.is_finite()) return std::nullopt;
    return t;
}

Point Transform::map(Point p) const {
    const double x = static_cast<double>(p.x);
    const double y = static_cast<double>(p.y);
    return {static_cast<float>(a_ * x + c_ * y + e_), static_cast<float>(b_ * x + d_ * y + f_)};
}

Point Transform::map_vector(Point v) const {
    const double x = static_cast<double>(v.x);
    const double y = static_cast<double>(v.y);
    return {static_cast<float>(a_ * x + c_ * y), static_cast<float>(b_ * x + d_ * y)};
}

Rect Transform::map_rect(const Rect& r) const {
    if (r.is_empty()) return Rect::empty();
    return Rect::empty()
        .joined(map({r.left, r.top}))
        .joined(map({r.right, r.top}))
        .joined(map({r.right, r.bottom}))
        .joined(map({r.left, r.bottom}));
}

double Transform::max_scale() const {
    // The largest singular value of [a c; b d], in the cancellation-free form
    // (|(a + d, c - b)| + |(a - d, c + b)|) / 2 (from the 2×2 SVD in closed form).
    return 0.5 * (std::hypot(a_ + d_, c_ - b_) + std::hypot(a_ - d_, c_ + b_));
}

double Transform::mean_scale() const { return std::sqrt(std::abs(determinant())); }

bool Transform::is_identity() const { return *this == Transform::identity(); }

bool Transform::is_finite() const {
    return std::isfinite(a_) && std::isfinite(b_) && std::isfinite(c_) && std::isfinite(d_) &&
           std::isfinite(e_) && std::isfinite(f_);
}

}  // namespace vellum
