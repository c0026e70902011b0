#pragma once

#include <optional>

#include "vellum/vector/point.h"
#include "vellum/vector/rect.h"

namespace vellum {

/// An affine transform, as SVG's matrix(a b c d e f):
///   x' = a·x + c·y + e
///   y' = b·x + d·y + f
/// Stored in double so long chains of composition stay accurate. Default: identity.
class Transform {
  public:
    constexpr Transform() = default;
    constexpr Transform(double a, double b, double c, double d, double e, double f)
        : a_(a), b_(b), c_(c), d_(d), e_(e), f_(f) {}

    static constexpr Transform identity() { return {}; }
    static constexpr Transform translate(double tx, double ty) { return {1, 0, 0, 1, tx, ty}; }
    static constexpr Transform scale(double sx, double sy) { return {sx, 0, 0, sy, 0, 0}; }
    /// Rotation by angle_rad, clockwise on screen (y down), as SVG's rotate().
    static Transform rotate(double angle_rad);
    /// Rotation about a centre (cx, cy), as SVG's rotate(a cx cy).
    static Transform rotate(double angle_rad, double cx, double cy);
    /// SVG's skewX(angle): x' = x + tan(angle)·y.
    static Transform skew_x(double angle_rad);
    /// SVG's skewY(angle): y' = y + tan(angle)·x.
    static Transform skew_y(double angle_rad);

    /// Composition: `lhs * rhs` maps p to lhs(rhs(p)), so an SVG transform list
    /// "A B C" is A * B * C, and a child's device transform is parent * child.
    friend Transform operator*(const Transform& lhs, const Transform& rhs);
    Transform& operator*=(const Transform& rhs) { return *this = *this * rhs; }

    /// The inverse, or nullopt when the determinant is zero or not finite.
    std::optional<Transform> inverted() const;

    Point map(Point p) const;
    /// Maps a vector (ignores translation).
    Point map_vector(Point v) const;
    /// The bounds of the mapped rect's four corners.
    Rect map_rect(const Rect& r) const;

    double determinant() const { return a_ * d_ - b_ * c_; }
    /// The largest factor by which the transform stretches any vector (largest singular
    /// value); used to scale device tolerances into user units.
    double max_scale() const;
    /// The geometric mean scale, sqrt(|det|).
    double mean_scale() const;
    bool is_identity() const;
    /// True when the transform only scales and translates (no rotation or skew).
    bool is_scale_translate() const { return b_ == 0.0 && c_ == 0.0; }
    bool is_finite() const;

    double a() const { return a_; }
    double b() const { return b_; }
    double c() const { return c_; }
    double d() const { return d_; }
    double e() const { return e_; }
    double f() const { return f_; }

    friend bool operator==(const Transform&, const Transform&) = default;

  private:
    double a_ = 1, b_ = 0, c_ = 0, d_ = 1, e_ = 0, f_ = 0;
};

}  // namespace vellum
