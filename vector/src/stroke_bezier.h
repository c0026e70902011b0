#pragma once

// Private Bézier helpers shared by the stroker and the dasher: evaluation, derivatives, analytic
// end tangents, sub-curves and arc length. Not part of the public interface.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "vellum/vector/path.h"
#include "vellum/vector/point.h"

namespace vellum::stroke_detail {

/// A line (degree 1), quadratic (2) or cubic (3) Bézier; p[0..degree] are used.
struct Bezier {
    int degree = 1;
    std::array<Point, 4> p{};

    /// Builds from a for_each_segment span (start point first); kClose is a line.
    static Bezier from_segment(Verb v, std::span<const Point> pts) {
        Bezier b;
        b.degree = v == Verb::kQuad ? 2 : v == Verb::kCubic ? 3 : 1;
        for (std::size_t i = 0; i <= static_cast<std::size_t>(b.degree); ++i) b.p[i] = pts[i];
        return b;
    }

    Point start() const { return p[0]; }
    Point end() const { return p[static_cast<std::size_t>(degree)]; }

    /// True when every point coincides: a zero-length segment, which draws nothing.
    bool degenerate() const {
        for (int i = 1; i <= degree; ++i) {
            if (p[static_cast<std::size_t>(i)] != p[0]) return false;
        }
        return true;
    }

    /// The point at parameter t ∈ [0, 1], by de Casteljau (stable for every t).
    Point eval(float t) const {
        std::array<Point, 4> q = p;
        for (int k = degree; k > 0; --k) {
            for (int i = 0; i < k; ++i) {
                const auto u = static_cast<std::size_t>(i);
                q[u] = lerp(q[u], q[u + 1], t);
            }
        }
        return q[0];
    }

    /// B'(t): the derivative, a Bézier of one degree less scaled by the degree.
    Point derivative(float t) const {
        std::array<Point, 3> d{};
        for (int i = 0; i < degree; ++i) {
            const auto u = static_cast<std::size_t>(i);
            d[u] = (p[u + 1] - p[u]) * static_cast<float>(degree);
        }
        for (int k = degree - 1; k > 0; --k) {
            for (int i = 0; i < k; ++i) {
                const auto u = static_cast<std::size_t>(i);
                d[u] = lerp(d[u], d[u + 1], t);
            }
        }
        return d[0];
    }

    /// The direction leaving p[0]: towards the first control point that differs from p[0]
    /// (docs/architecture.md §2: skip control points on the end point). Zero vector when
    /// degenerate.
    Point start_tangent() const {
        for (int i = 1; i <= degree; ++i) {
            const Point d = p[static_cast<std::size_t>(i)] - p[0];
            if (d.x != 0.0f || d.y != 0.0f) return d;
        }
        return {};
    }

    /// The direction arriving at the end point, from the last control point that differs.
    Point end_tangent() const {
        const Point e = end();
        for (int i = degree - 1; i >= 0; --i) {
            const Point d = e - p[static_cast<std::size_t>(i)];
            if (d.x != 0.0f || d.y != 0.0f) return d;
        }
        return {};
    }

    /// The piece of the curve between parameters t0 ≤ t1, as a Bézier of the same degree
    /// (two de Casteljau splits).
    Bezier sub(float t0, float t1) const {
        if (t0 <= 0.0f && t1 >= 1.0f) return *this;
        // Split at t1 and keep the left part [0, t1].
        Bezier left = split_left(t1);
        if (t0 <= 0.0f || t1 <= 0.0f) return left;
        // Then keep the right part of the left piece from t0 / t1.
        return left.split_right(std::clamp(t0 / t1, 0.0f, 1.0f));
    }

    /// The curve on [0, t].
    Bezier split_left(float t) const {
        Bezier out;
        out.degree = degree;
        std::array<Point, 4> q = p;
        out.p[0] = q[0];
        for (int k = degree; k > 0; --k) {
            for (int i = 0; i < k; ++i) {
                const auto u = static_cast<std::size_t>(i);
                q[u] = lerp(q[u], q[u + 1], t);
            }
            out.p[static_cast<std::size_t>(degree - k + 1)] = q[0];
        }
        return out;
    }

    /// The curve on [t, 1].
    Bezier split_right(float t) const {
        Bezier out;
        out.degree = degree;
        std::array<Point, 4> q = p;
        const auto last = static_cast<std::size_t>(degree);
        out.p[last] = q[last];
        for (int k = degree; k > 0; --k) {
            for (int i = 0; i < k; ++i) {
                const auto u = static_cast<std::size_t>(i);
                q[u] = lerp(q[u], q[u + 1], t);
            }
            out.p[static_cast<std::size_t>(k - 1)] = q[static_cast<std::size_t>(k - 1)];
        }
        return out;
    }
};

/// Arc length of a curve as a function of the parameter: uniform parameter intervals few
/// enough to be cheap and small enough that each is nearly straight, each integrated with
/// 5-point Gauss-Legendre quadrature of |B'(t)|, so the length is accurate far below the
/// flattening tolerance. Inverted by safeguarded Newton steps.
class ArcLength {
  public:
    ArcLength(const Bezier& b, float tolerance) : b_(b) {
        // The uniform subdivision count that keeps each chord within `tolerance` of the curve:
        // max |B''| / (8 n²) ≤ tol (the standard flatness bound used by Wang's formula).
        float second = 0.0f;
        for (int i = 0; i + 2 <= b.degree; ++i) {
            const auto u = static_cast<std::size_t>(i);
            second = std::max(second, length(b.p[u] - 2.0f * b.p[u + 1] + b.p[u + 2]));
        }
        second *= static_cast<float>(b.degree * (b.degree - 1));
        const float n = std::ceil(std::sqrt(second / (8.0f * tolerance)));
        // 1024 intervals of GL5 integrate any finite cubic far below any sensible tolerance.
        intervals_ = b.degree == 1 ? 1 : static_cast<int>(std::clamp(n, 1.0f, 1024.0f));
        cumulative_.reserve(static_cast<std::size_t>(intervals_) + 1);
        cumulative_.push_back(0.0);
        double s = 0.0;
        for (int i = 0; i < intervals_; ++i) {
            s += integrate(param(i), param(i + 1));
            cumulative_.push_back(s);
        }
    }

    /// The total length.
    float total() const { return static_cast<float>(cumulative_.back()); }

    /// The parameter at arc length s (clamped to [0, total]).
    float param_at(float s) const {
        if (s <= 0.0f) return 0.0f;
        const double target = static_cast<double>(s);
        if (target >= cumulative_.back()) return 1.0f;
        const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), target);
        const auto k = static_cast<int>(it - cumulative_.begin()) - 1;
        float lo = param(k);
        float hi = param(k + 1);
        const double base = cumulative_[static_cast<std::size_t>(k)];
        // Start from linear interpolation within the interval, then Newton on
        // f(t) = base + ∫ |B'| - target, falling back to bisection when a step leaves the
        // bracket (near cusps |B'| vanishes).
        const double span = cumulative_[static_cast<std::size_t>(k) + 1] - base;
        float t = span > 0.0 ? lo + (hi - lo) * static_cast<float>((target - base) / span) : lo;
        const float lo0 = lo;
        for (int iter = 0; iter < 30; ++iter) {
            const double f = base + integrate(lo0, t) - target;
            if (std::abs(f) < 1e-7 * (1.0 + std::abs(target))) break;
            if (f > 0.0) {
                hi = t;
            } else {
                lo = t;
            }
            const auto speed = static_cast<double>(length(b_.derivative(t)));
            float next = speed > 0.0 ? t - static_cast<float>(f / speed) : lo;
            if (!(next > lo && next < hi)) next = 0.5f * (lo + hi);
            if (next == t) break;
            t = next;
        }
        return t;
    }

  private:
    float param(int i) const { return static_cast<float>(i) / static_cast<float>(intervals_); }

    double integrate(float a, float b) const {
        // 5-point Gauss-Legendre nodes and weights on [-1, 1].
        static constexpr double kNodes[5] = {0.0, -0.5384693101056831, 0.5384693101056831,
                                             -0.9061798459386640, 0.9061798459386640};
        static constexpr double kWeights[5] = {0.5688888888888889, 0.4786286704993665,
                                               0.4786286704993665, 0.2369268850561891,
                                               0.2369268850561891};
        const double half = 0.5 * (static_cast<double>(b) - static_cast<double>(a));
        const double mid = 0.5 * (static_cast<double>(b) + static_cast<double>(a));
        double sum = 0.0;
        for (int i = 0; i < 5; ++i) {
            const auto t = static_cast<float>(mid + half * kNodes[i]);
            sum += kWeights[i] * static_cast<double>(length(b_.derivative(t)));
        }
        return sum * half;
    }

    Bezier b_;
    int intervals_ = 1;
    std::vector<double> cumulative_;
};

/// Walks `path` as subpaths of Bézier segments, the way the stroker and the dasher both read
/// it: every kMove ends the open subpath (sink.end_subpath(false)) and calls
/// sink.move_to(point); every drawing verb calls sink.draw(segment, start point) — the sink
/// starts a subpath there when none is open (a drawing verb after a close); kClose draws the
/// closing line, then sink.end_subpath(true); the last subpath ends open.
template <typename Sink>
void walk_subpaths(const Path& path, Sink& sink) {
    path.for_each_segment([&sink](Verb v, std::span<const Point> pts) {
        switch (v) {
            case Verb::kMove:
                sink.end_subpath(false);
                sink.move_to(pts[0]);
                break;
            case Verb::kLine:
            case Verb::kQuad:
            case Verb::kCubic:
                sink.draw(Bezier::from_segment(v, pts), pts[0]);
                break;
            case Verb::kClose:
                sink.draw(Bezier::from_segment(Verb::kLine, pts), pts[0]);
                sink.end_subpath(true);
                break;
        }
    });
    sink.end_subpath(false);
}

}  // namespace vellum::stroke_detail
