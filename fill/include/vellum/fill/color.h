#pragma once

#include <algorithm>
#include <cstdint>

namespace vellum {

struct PremulColor;

/// A straight (not premultiplied) RGBA colour, components in [0, 1]. Default: opaque black.
struct Color {
    float r = 0.0f;
    float g = 0.0f;
    float b = 0.0f;
    float a = 1.0f;

    /// From 8-bit straight components.
    static constexpr Color from_rgba8(std::uint8_t r8, std::uint8_t g8, std::uint8_t b8,
                                      std::uint8_t a8 = 255) {
        return {r8 / 255.0f, g8 / 255.0f, b8 / 255.0f, a8 / 255.0f};
    }
    static constexpr Color transparent() { return {0, 0, 0, 0}; }
    static constexpr Color black() { return {0, 0, 0, 1}; }
    static constexpr Color white() { return {1, 1, 1, 1}; }

    /// The same colour with alpha multiplied by `opacity` (clamped to [0, 1]).
    constexpr Color with_opacity(float opacity) const {
        return {r, g, b, a * std::clamp(opacity, 0.0f, 1.0f)};
    }
    constexpr PremulColor premultiplied() const;
    friend constexpr bool operator==(const Color&, const Color&) = default;
};

/// A premultiplied RGBA colour: each of r, g, b ≤ a, all in [0, 1]. A different type from
/// Color so the two cannot be mixed up. Default: transparent.
struct PremulColor {
    float r = 0.0f;
    float g = 0.0f;
    float b = 0.0f;
    float a = 0.0f;

    /// Back to straight colour; transparent black for a = 0.
    constexpr Color unpremultiplied() const {
        if (a <= 0.0f) return Color::transparent();
        return {r / a, g / a, b / a, a};
    }
    friend constexpr bool operator==(const PremulColor&, const PremulColor&) = default;
};

constexpr PremulColor Color::premultiplied() const { return {r * a, g * a, b * a, a}; }

}  // namespace vellum
