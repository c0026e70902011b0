#pragma once

#include <cstdint>

#include "vellum/image/pixmap.h"

namespace vellum {

/// How two premultiplied RGBA8 images differ. Images of different sizes compare over the
/// union; pixels outside either count as fully different (255 in every channel).
struct DiffStats {
    /// Largest absolute difference of any channel of any pixel, 0..255.
    int max_channel_diff = 0;
    /// Mean absolute channel difference over all channels of all pixels, 0..255.
    double mean_abs_diff = 0.0;
    /// Pixels whose largest channel difference exceeds the threshold.
    std::int64_t pixels_over_threshold = 0;
    /// Peak signal-to-noise ratio in dB; +infinity for identical images.
    double psnr_db = 0.0;
    /// Pixels over the threshold that lie on an edge of the reference (a pixel whose 3×3
    /// neighbourhood in the reference differs by more than the threshold), and those that do
    /// not. Antialiasing noise lives on edges; interior differences are real errors.
    std::int64_t edge_pixels_over = 0;
    std::int64_t interior_pixels_over = 0;
    /// Total pixels compared.
    std::int64_t pixel_count = 0;

    /// pixels_over_threshold as a percentage of pixel_count.
    double percent_over() const {
        return pixel_count == 0 ? 0.0
                                : 100.0 * static_cast<double>(pixels_over_threshold) /
                                      static_cast<double>(pixel_count);
    }
};

/// Compares `test` against `reference`. `threshold` is a channel difference, 0..255; a pixel
/// counts as over when some channel differs by more than it. Default threshold: 25 (10 %, the
/// conformance rule's).
DiffStats compare_images(const Pixmap& reference, const Pixmap& test, int threshold = 25);

/// A side-by-side image: reference | difference | test. The difference panel shows each pixel's
/// largest channel difference, amplified, in red over a grey copy of the reference.
Pixmap diff_image(const Pixmap& reference, const Pixmap& test);

}  // namespace vellum
