#pragma once

#include <algorithm>

#include "vellum/vector/point.h"

namespace vellum {

/// An axis-aligned rectangle [left, right] × [top, bottom]. A rect with right < left or
/// bottom < top is empty. Default: the empty rect, which join() treats as the identity.
struct Rect {
    float left = 0.0f;
    float top = 0.0f;
    float right = -1.0f;
    float bottom = -1.0f;

    static constexpr Rect from_ltrb(float l, float t, float r, float b) { return {l, t, r, b}; }
    static constexpr Rect from_xywh(float x, float y, float w, float h) {
        return {x, y, x + w, y + h};
    }
    /// The empty rect.
    static constexpr Rect empty() { return {}; }

    constexpr bool is_empty() const { return right < left || bottom < top; }
    constexpr float width() const { return right - left; }
    constexpr float height() const { return bottom - top; }
    constexpr bool contains(Point p) const {
        return p.x >= left && p.x <= right && p.y >= top && p.y <= bottom;
    }

    /// The smallest rect holding this one and p.
    constexpr Rect joined(Point p) const {
        if (is_empty()) return {p.x, p.y, p.x, p.y};
        return {std::min(left, p.x), std::min(top, p.y), std::max(right, p.x),
                std::max(bottom, p.y)};
    }
    /// The smallest rect holding both; an empty operand is ignored.
    constexpr Rect joined(const Rect& o) const {
        if (o.is_empty()) return *this;
        if (is_empty()) return o;
        return {std::min(left, o.left), std::min(top, o.top), std::max(right, o.right),
                std::max(bottom, o.bottom)};
    }
    /// The intersection; empty when they do not overlap.
    constexpr Rect intersected(const Rect& o) const {
        Rect r{std::max(left, o.left), std::max(top, o.top), std::min(right, o.right),
               std::min(bottom, o.bottom)};
        return r.is_empty() ? empty() : r;
    }
    /// Grown by d on every side (shrunk for negative d).
    constexpr Rect outset(float d) const {
        return is_empty() ? *this : Rect{left - d, top - d, right + d, bottom + d};
    }
    friend constexpr bool operator==(const Rect&, const Rect&) = default;
};

}  // namespace vellum
