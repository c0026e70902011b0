#pragma once

#include <cmath>

namespace vellum {

/// A point or vector in 2D, in user or device units depending on context. Default: (0, 0).
struct Point {
    float x = 0.0f;
    float y = 0.0f;

    friend constexpr Point operator+(Point a, Point b) { return {a.x + b.x, a.y + b.y}; }
    friend constexpr Point operator-(Point a, Point b) { return {a.x - b.x, a.y - b.y}; }
    friend constexpr Point operator-(Point a) { return {-a.x, -a.y}; }
    friend constexpr Point operator*(Point a, float s) { return {a.x * s, a.y * s}; }
    friend constexpr Point operator*(float s, Point a) { return {a.x * s, a.y * s}; }
    friend constexpr Point operator/(Point a, float s) { return {a.x / s, a.y / s}; }
    friend constexpr bool operator==(Point a, Point b) = default;
    constexpr Point& operator+=(Point b) { return *this = *this + b; }
    constexpr Point& operator-=(Point b) { return *this = *this - b; }

    /// True when both coordinates are finite.
    bool is_finite() const { return std::isfinite(x) && std::isfinite(y); }
};

/// Dot product.
constexpr float dot(Point a, Point b) { return a.x * b.x + a.y * b.y; }
/// The z component of the 3D cross product (positive when b is counter-clockwise of a in a
/// y-up frame, clockwise on screen where y points down).
constexpr float cross(Point a, Point b) { return a.x * b.y - a.y * b.x; }
/// Euclidean length.
inline float length(Point a) { return std::hypot(a.x, a.y); }
/// Euclidean distance.
inline float distance(Point a, Point b) { return length(a - b); }
/// Linear interpolation: a at t = 0, b at t = 1.
constexpr Point lerp(Point a, Point b, float t) { return a + (b - a) * t; }

}  // namespace vellum
