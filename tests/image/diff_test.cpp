// DiffStats and the diff image on crafted images.

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "vellum/image/diff.h"

namespace vellum {
namespace {

Rgba8 rgba(int r, int g, int b, int a) {
    return Rgba8{static_cast<std::uint8_t>(r), static_cast<std::uint8_t>(g),
                 static_cast<std::uint8_t>(b), static_cast<std::uint8_t>(a)};
}

Pixmap uniform(int w, int h, Rgba8 c) {
    Pixmap p(w, h);
    p.fill(c);
    return p;
}

TEST(Diff, IdenticalImagesHaveInfinitePsnr) {
    const Pixmap a = uniform(7, 5, rgba(10, 20, 30, 255));
    const DiffStats s = compare_images(a, a);
    EXPECT_EQ(s.max_channel_diff, 0);
    EXPECT_EQ(s.mean_abs_diff, 0.0);
    EXPECT_EQ(s.pixels_over_threshold, 0);
    EXPECT_EQ(s.pixel_count, 35);
    EXPECT_TRUE(std::isinf(s.psnr_db) && s.psnr_db > 0);
    EXPECT_EQ(s.percent_over(), 0.0);
}

TEST(Diff, OnePixelOffByHundred) {
    const Pixmap ref = uniform(10, 10, rgba(50, 50, 50, 255));
    Pixmap test = ref;
    test.at(3, 4) = rgba(150, 50, 50, 255);
    const DiffStats s = compare_images(ref, test, 25);
    EXPECT_EQ(s.max_channel_diff, 100);
    EXPECT_DOUBLE_EQ(s.mean_abs_diff, 100.0 / 400.0);  // 100 over 100 pixels × 4 channels.
    EXPECT_EQ(s.pixels_over_threshold, 1);
    EXPECT_EQ(s.interior_pixels_over, 1);  // The reference is flat: no edge anywhere.
    EXPECT_EQ(s.edge_pixels_over, 0);
    EXPECT_DOUBLE_EQ(s.percent_over(), 1.0);
    // MSE = 100² / 400 = 25; PSNR = 10·log10(255² / 25) = 34.15 dB.
    EXPECT_NEAR(s.psnr_db, 10.0 * std::log10(65025.0 / 25.0), 1e-9);
}

TEST(Diff, ThresholdIsStrict) {
    const Pixmap ref = uniform(2, 1, rgba(100, 100, 100, 255));
    Pixmap test = ref;
    test.at(0, 0) = rgba(125, 100, 100, 255);  // Exactly 25: not over.
    test.at(1, 0) = rgba(100, 100, 100, 229);  // 26 in alpha: over.
    const DiffStats s = compare_images(ref, test, 25);
    EXPECT_EQ(s.pixels_over_threshold, 1);
    EXPECT_EQ(s.max_channel_diff, 26);
    EXPECT_EQ(compare_images(ref, test, 26).pixels_over_threshold, 0);
    EXPECT_EQ(compare_images(ref, test, 0).pixels_over_threshold, 2);
}

TEST(Diff, EdgeAndInteriorAreTold) {
    // Reference: black on the left five columns, white on the right five.
    Pixmap ref(10, 10);
    for (int y = 0; y < 10; ++y) {
        for (int x = 0; x < 10; ++x) {
            ref.at(x, y) = x < 5 ? rgba(0, 0, 0, 255) : rgba(255, 255, 255, 255);
        }
    }
    Pixmap test = ref;
    test.at(4, 5) = rgba(128, 128, 128, 255);  // Next to the boundary: antialiasing territory.
    test.at(0, 5) = rgba(128, 128, 128, 255);  // Deep inside the black half.
    test.at(8, 2) = rgba(128, 128, 128, 255);  // Deep inside the white half.
    const DiffStats s = compare_images(ref, test);
    EXPECT_EQ(s.pixels_over_threshold, 3);
    EXPECT_EQ(s.edge_pixels_over, 1);
    EXPECT_EQ(s.interior_pixels_over, 2);
}

TEST(Diff, SizeMismatchComparesTheUnion) {
    const Pixmap ref = uniform(2, 2, rgba(0, 0, 0, 255));
    const Pixmap test = uniform(3, 1, rgba(0, 0, 0, 255));
    const DiffStats s = compare_images(ref, test);
    // Union 3×2 = 6 pixels; (2,0), (2,1) missing from ref, (0,1), (1,1) missing from test.
    EXPECT_EQ(s.pixel_count, 6);
    EXPECT_EQ(s.pixels_over_threshold, 4);
    EXPECT_EQ(s.max_channel_diff, 255);
    EXPECT_DOUBLE_EQ(s.mean_abs_diff, 255.0 * 4.0 / 6.0);
    EXPECT_TRUE(std::isfinite(s.psnr_db));
}

TEST(Diff, EmptyImagesAreIdentical) {
    const DiffStats s = compare_images(Pixmap(), Pixmap());
    EXPECT_EQ(s.pixel_count, 0);
    EXPECT_EQ(s.percent_over(), 0.0);
    EXPECT_TRUE(std::isinf(s.psnr_db));
}

TEST(Diff, DiffImageHasThreePanels) {
    const Pixmap ref = uniform(4, 3, rgba(0, 0, 255, 255));
    Pixmap test = ref;
    test.at(1, 1) = rgba(0, 0, 200, 255);
    const Pixmap d = diff_image(ref, test);
    ASSERT_EQ(d.width(), 12);
    ASSERT_EQ(d.height(), 3);
    EXPECT_EQ(d.at(1, 1), ref.at(1, 1));       // Left: the reference.
    EXPECT_EQ(d.at(8 + 1, 1), test.at(1, 1));  // Right: the test.
    const Rgba8 same = d.at(4 + 0, 0);         // Middle, equal pixel: grey.
    EXPECT_EQ(same.r, same.g);
    EXPECT_EQ(same.g, same.b);
    EXPECT_EQ(same.a, 255);
    const Rgba8 differs = d.at(4 + 1, 1);  // Middle, differing pixel: red.
    EXPECT_GT(differs.r, differs.g + 100);
    EXPECT_EQ(differs.g, differs.b);
}

}  // namespace
}  // namespace vellum
