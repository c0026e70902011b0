// Clip and mask probes on the Cairo reference (scene.h's Mask; cairo_mask.cpp): pixels that
// hold under any antialiasing, on pixel-aligned edges. Failures print the Cairo version.

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "mask_scenes.h"
#include "vellum/cairo_ref/cairo_renderer.h"

namespace vellum {
namespace {

constexpr Rgba8 kWhite{255, 255, 255, 255};
constexpr Rgba8 kBlue{0, 0, 255, 255};

std::string note() { return std::string("cairo ") + cairo_version_string(); }

Pixmap render(const Scene& scene) {
    RenderOptions o;
    o.width_px = 100;
    o.height_px = 100;
    o.background = Color::white();
    CairoRenderer renderer;
    Result<Pixmap> result = renderer.render(scene, o);
    EXPECT_TRUE(result.ok()) << (result.ok() ? "" : result.error().message);
    return result.ok() ? std::move(*result) : Pixmap(100, 100);
}

// Blue over white through coverage m (0..1): each of r and g is 255 (1 − m).
void expect_blue_share(const Pixmap& p, int x, int y, double m, int tolerance) {
    const Rgba8 c = p.at(x, y);
    const int expected = static_cast<int>(255.0 * (1.0 - m) + 0.5);
    EXPECT_NEAR(c.r, expected, tolerance) << "at (" << x << "," << y << ") " << note();
    EXPECT_NEAR(c.g, expected, tolerance) << "at (" << x << "," << y << ") " << note();
    EXPECT_EQ(c.b, 255) << note();
    EXPECT_EQ(c.a, 255) << note();
}

TEST(CairoMask, ClipEdgeIsExactOnPixelBoundaries) {
    const Pixmap p = render(mask_scenes::clip_edge());
    EXPECT_EQ(p.at(50, 50), kBlue) << note();
    EXPECT_EQ(p.at(20, 20), kBlue) << note();  // the pixel [20, 21]² is inside
    EXPECT_EQ(p.at(79, 79), kBlue) << note();
    EXPECT_EQ(p.at(19, 50), kWhite) << note();  // [19, 20] is outside
    EXPECT_EQ(p.at(80, 50), kWhite) << note();
    EXPECT_EQ(p.at(5, 5), kWhite) << note();
}

TEST(CairoMask, EvenOddClipRuleMakesARing) {
    const Pixmap p = render(mask_scenes::clip_even_odd());
    EXPECT_EQ(p.at(20, 50), kBlue) << note();   // in the ring
    EXPECT_EQ(p.at(50, 50), kWhite) << note();  // the hole (winding 2 under nonzero)
    EXPECT_EQ(p.at(5, 50), kWhite) << note();
}

TEST(CairoMask, LuminanceOfWhiteGreyAndBlack) {
    const Pixmap p = render(mask_scenes::luminance());
    EXPECT_EQ(p.at(15, 50), kBlue) << note();   // white: luminance 1
    EXPECT_EQ(p.at(85, 50), kWhite) << note();  // black: luminance 0
    // #808080: luminance 128/255 (the coefficients sum to 1); ±2 for 8-bit rounding twice.
    expect_blue_share(p, 50, 50, 128.0 / 255.0, 2);
}

TEST(CairoMask, AlphaMaskIgnoresColour) {
    const Pixmap p = render(mask_scenes::alpha_mask());
    // Alpha 0.5 of a red mask: half the blue, whatever the red; ±2 for 8-bit rounding.
    expect_blue_share(p, 25, 50, 0.5, 2);
    EXPECT_EQ(p.at(75, 50), kWhite) << note();
}

TEST(CairoMask, NestedClipsIntersect) {
    const Pixmap p = render(mask_scenes::nested_clip());
    EXPECT_EQ(p.at(50, 40), kBlue) << note();
    EXPECT_EQ(p.at(30, 40), kWhite) << note();  // outside the inner group's clip
    EXPECT_EQ(p.at(70, 40), kWhite) << note();  // outside the outer group's clip
    EXPECT_EQ(p.at(50, 20), kWhite) << note();  // outside the clip content's own clip
    EXPECT_EQ(p.at(50, 60), kWhite) << note();  // outside the clip content
}

TEST(CairoMask, ClipMaskAndOpacityMultiply) {
    const Pixmap p = render(mask_scenes::clip_mask_opacity());
    expect_blue_share(p, 25, 50, 0.5, 2);  // opacity 0.5 × white mask × inside the clip
    EXPECT_EQ(p.at(75, 50), kWhite) << note();
}

TEST(CairoMask, EmptyClipHidesTheGroup) {
    const Pixmap p = render(mask_scenes::empty_clip());
    EXPECT_EQ(p.at(50, 50), kWhite) << note();
}

}  // namespace
}  // namespace vellum
