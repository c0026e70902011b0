#include "vellum/fill/gradient.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vellum {

namespace {

double d(float v) { return static_cast<double>(v); }

float clamp01(float v) { return std::isnan(v) ? 0.0f : std::clamp(v, 0.0f, 1.0f); }

PremulColor lerp(const PremulColor& a, const PremulColor& b, float f) {
    return {a.r + (b.r - a.r) * f, a.g + (b.g - a.g) * f, a.b + (b.b - a.b) * f,
            a.a + (b.a - a.a) * f};
}

}  // namespace

std::vector<ColorStop> normalize_stops(std::span<const ColorStop> stops) {
    std::vector<ColorStop> out;
    out.reserve(stops.size());
    float floor_offset = 0.0f;
    for (const ColorStop& s : stops) {
        // SVG 1.1 §13.2.4: "If a stop's offset is less than all previous stops' offsets, it is
        // set equal to the largest of them"; out-of-range offsets are clamped first.
        float offset = std::max(clamp01(s.offset), floor_offset);
        floor_offset = offset;
        Color c{clamp01(s.color.r), clamp01(s.color.g), clamp01(s.color.b), clamp01(s.color.a)};
        out.push_back({offset, c});
    }
    return out;
}

float apply_spread(float t, Spread spread) {
    if (std::isnan(t)) return t;
    // Pad is sample_ramp's own rule (before the first stop → the first, past the last → the
    // last). An infinite t (a point at infinity of the ramp) has no repeat phase: it takes the
    // end colour it runs towards, as pad does.
    if (spread == Spread::kPad || std::isinf(t)) return t;
    // Computed in double: t − ⌊t⌋ in float loses the phase for large |t| faster.
    double td = static_cast<double>(t);
    if (spread == Spread::kRepeat) {
        double r = td - std::floor(td);
        // r can round to exactly 1 for tiny negative t; 1 and 0 are the same phase.
        return r >= 1.0 ? 0.0f : static_cast<float>(r);
    }
    double m = td - 2.0 * std::floor(td * 0.5);  // t mod 2 in [0, 2)
    return static_cast<float>(1.0 - std::abs(m - 1.0));
}

PremulColor sample_ramp(std::span<const ColorStop> stops, float t,
                        ColorInterpolation interpolation) {
    if (stops.empty()) return {};
    // Before the first offset (NaN too: every comparison fails): the first stop, however many
    // share its offset; the GL shader's count of offsets ≤ t is 0 there as well.
    if (!(t >= stops.front().offset)) return stops.front().color.premultiplied();
    // The first stop strictly past t; the one before it is the last stop at or before t, which
    // is the right-hand side of a hard transition at t.
    auto it = std::upper_bound(stops.begin(), stops.end(), t,
                               [](float v, const ColorStop& s) { return v < s.offset; });
    if (it == stops.end()) return stops.back().color.premultiplied();
    const ColorStop& lo = *(it - 1);  // it > begin: t ≥ the first offset
    const ColorStop& hi = *it;
    // hi.offset > t ≥ lo.offset, so the span is positive.
    float f = (t - lo.offset) / (hi.offset - lo.offset);
    if (interpolation == ColorInterpolation::kStraight) {
        const Color& a = lo.color;
        const Color& b = hi.color;
        return Color{a.r + (b.r - a.r) * f, a.g + (b.g - a.g) * f, a.b + (b.b - a.b) * f,
                     a.a + (b.a - a.a) * f}
            .premultiplied();
    }
    return lerp(lo.color.premultiplied(), hi.color.premultiplied(), f);
}

std::optional<float> gradient_t(const LinearGradient& g, Point p) {
    double dx = d(g.end.x) - d(g.start.x);
    double dy = d(g.end.y) - d(g.start.y);
    double len2 = dx * dx + dy * dy;
    // SVG: a zero-length vector paints the last stop; t = 1 is the last stop under pad (and
    // resolve_paint_units turns this case into a SolidPaint for every spread).
    if (!(len2 > 0.0)) return 1.0f;
    double px = d(p.x) - d(g.start.x);
    double py = d(p.y) - d(g.start.y);
    return static_cast<float>((px * dx + py * dy) / len2);
}

std::optional<float> gradient_t(const RadialGradient& g, Point p) {
    // SVG: r = 0 paints the last stop (see the linear case).
    if (!(g.radius > 0.0f)) return 1.0f;
    // Circles C(t) = f + t·(c − f), R(t) = fr + t·(r − fr). p lies on circle t when
    // |p − f − t·cd|² = (fr + t·dr)², i.e. a·t² − 2·b·t + k = 0 with
    //   a = cd·cd − dr², b = pd·cd + fr·dr, k = pd·pd − fr².
    // Canvas / SVG 2 take the largest root with R(t) ≥ 0 (the circle drawn last on top).
    const double fx = g.focal.x, fy = g.focal.y, fr = g.focal_radius;
    const double cdx = static_cast<double>(g.center.x) - fx;
    const double cdy = static_cast<double>(g.center.y) - fy;
    const double dr = static_cast<double>(g.radius) - fr;
    const double pdx = static_cast<double>(p.x) - fx;
    const double pdy = static_cast<double>(p.y) - fy;
    const double a = cdx * cdx + cdy * cdy - dr * dr;
    const double b = pdx * cdx + pdy * cdy + fr * dr;
    const double k = pdx * pdx + pdy * pdy - fr * fr;

    auto valid = [&](double t) { return std::isfinite(t) && fr + t * dr >= 0.0; };
    // The scale of a for "a is zero": it is a difference of squared lengths, so compare it with
    // them; below this the quadratic term is rounding noise (focal exactly on the end circle).
    const double scale = cdx * cdx + cdy * cdy + dr * dr;
    if (std::abs(a) <= 1e-12 * scale) {
        // Linear: −2·b·t + k = 0. One circle family tangent at the focal point: the cone case
        // of a focal point on the end circle; half the plane gets no t.
        if (b == 0.0) return std::nullopt;
        double t = k / (2.0 * b);
        if (!valid(t)) return std::nullopt;
        return static_cast<float>(t);
    }
    double disc = b * b - a * k;
    if (disc < 0.0) return std::nullopt;  // outside the cone: no circle passes through p
    // Roots (b ± √disc) / a, in the cancellation-free form q / a and k / q (Numerical Recipes
    // §5.6), so a near-zero a (focal close to the end circle) stays accurate.
    double sq = std::sqrt(disc);
    double q = b + std::copysign(sq, b);
    double t1 = q / a;
    double t2 = q != 0.0 ? k / q : t1;
    double hi = std::max(t1, t2);
    double lo = std::min(t1, t2);
    if (valid(hi)) return static_cast<float>(hi);
    if (valid(lo)) return static_cast<float>(lo);
    return std::nullopt;
}

std::optional<float> gradient_t(const SweepGradient& g, Point p) {
    // end ≤ start paints the last stop (see the linear case).
    if (!(g.end_angle_deg > g.start_angle_deg)) return 1.0f;
    double dx = d(p.x) - d(g.center.x);
    double dy = d(p.y) - d(g.center.y);
    // y points down, so atan2(dy, dx) grows clockwise on screen; mapped to [0, 360) as Skia
    // does, then onto [start, end].
    double deg = std::atan2(dy, dx) * (180.0 / std::numbers::pi);
    if (deg < 0.0) deg += 360.0;
    if (deg >= 360.0) deg = 0.0;
    double span = d(g.end_angle_deg) - d(g.start_angle_deg);
    return static_cast<float>((deg - d(g.start_angle_deg)) / span);
}

float ramp_dither(int x, int y) {
    // Bayer's recursive 4 × 4 index matrix (Bayer 1973): neighbouring thresholds far apart.
    static constexpr int kBayer[4][4] = {
        {0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};
    const int b = kBayer[y & 3][x & 3];  // & 3 wraps negatives too (two's complement)
    return ((static_cast<float>(b) + 0.5f) / 16.0f - 0.5f) / 255.0f;
}

}  // namespace vellum
