// Image comparison: DiffStats and the side-by-side diff image (diff.h).

#include "vellum/image/diff.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace vellum {
namespace {

// The largest absolute channel difference between two pixels.
int max_diff(Rgba8 p, Rgba8 q) {
    return std::max(
        {std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b), std::abs(p.a - q.a)});
}

bool inside(const Pixmap& img, int x, int y) {
    return x >= 0 && y >= 0 && x < img.width() && y < img.height();
}

// True when some 3×3 neighbour of (x, y) in `ref` differs from it by more than `threshold`:
// the pixel sits on an edge, where antialiasing differences are expected. Neighbours outside
// the image are not compared.
bool on_edge(const Pixmap& ref, int x, int y, int threshold) {
    const Rgba8 centre = ref.at(x, y);
    for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
            if ((dx != 0 || dy != 0) && inside(ref, x + dx, y + dy) &&
                max_diff(centre, ref.at(x + dx, y + dy)) > threshold) {
                return true;
            }
        }
    }
    return false;
}

}  // namespace

DiffStats compare_images(const Pixmap& reference, const Pixmap& test, int threshold) {
    DiffStats stats;
    const int width = std::max(reference.width(), test.width());
    const int height = std::max(reference.height(), test.height());
    stats.pixel_count = std::int64_t{width} * height;
    std::int64_t abs_sum = 0;
    double square_sum = 0.0;
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const bool in_ref = inside(reference, x, y);
            const bool in_test = inside(test, x, y);
            int channel_max = 255;  // A pixel missing from either image differs fully.
            std::int64_t pixel_abs = 4 * 255;
            double pixel_square = 4.0 * 255.0 * 255.0;
            if (in_ref && in_test) {
                const Rgba8 p = reference.at(x, y);
                const Rgba8 q = test.at(x, y);
                const int d[4] = {std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b),
                                  std::abs(p.a - q.a)};
                channel_max = std::max({d[0], d[1], d[2], d[3]});
                pixel_abs = d[0] + d[1] + d[2] + d[3];
                pixel_square = 0.0;
                for (int c : d) pixel_square += static_cast<double>(c * c);
            }
            stats.max_channel_diff = std::max(stats.max_channel_diff, channel_max);
            abs_sum += pixel_abs;
            square_sum += pixel_square;
            if (channel_max > threshold) {
                ++stats.pixels_over_threshold;
                // Outside the reference there is no edge to blame: an interior error.
                if (in_ref && on_edge(reference, x, y, threshold)) {
                    ++stats.edge_pixels_over;
                } else {
                    ++stats.interior_pixels_over;
                }
            }
        }
    }
    if (stats.pixel_count == 0) {
        stats.psnr_db = std::numeric_limits<double>::infinity();
        return stats;
    }
    const double samples = 4.0 * static_cast<double>(stats.pixel_count);
    stats.mean_abs_diff = static_cast<double>(abs_sum) / samples;
    const double mse = square_sum / samples;
    stats.psnr_db = mse == 0.0 ? std::numeric_limits<double>::infinity()
                               : 10.0 * std::log10(255.0 * 255.0 / mse);
    return stats;
}

Pixmap diff_image(const Pixmap& reference, const Pixmap& test) {
    const int width = std::max(reference.width(), test.width());
    const int height = std::max(reference.height(), test.height());
    Pixmap out(3 * width, height);
    // Areas missing from an image stay transparent in its panel.
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const bool in_ref = inside(reference, x, y);
            const bool in_test = inside(test, x, y);
            if (in_ref) out.at(x, y) = reference.at(x, y);
            if (in_test) out.at(2 * width + x, y) = test.at(x, y);

            // Middle panel: the reference as light grey (composited over white, luma, then
            // pulled towards white so red stands out), red by the amplified difference.
            int grey = 255;
            if (in_ref) {
                const Rgba8 p = reference.at(x, y);
                // Premultiplied over white: c + (255 − a); Rec. 601 luma weights ×1000.
                const int r = p.r + 255 - p.a;
                const int g = p.g + 255 - p.a;
                const int b = p.b + 255 - p.a;
                const int luma = (299 * r + 587 * g + 114 * b) / 1000;
                grey = 160 + luma * 95 / 255;
            }
            const int diff = in_ref && in_test ? max_diff(reference.at(x, y), test.at(x, y)) : 255;
            // ×4 so that a 16-level difference is already clearly red; any difference shows.
            const int amount = diff == 0 ? 0 : std::clamp(diff * 4, 64, 255);
            const auto mix = [&](int base, int target) {
                return static_cast<std::uint8_t>(base + (target - base) * amount / 255);
            };
            out.at(width + x, y) = Rgba8{mix(grey, 255), mix(grey, 0), mix(grey, 0), 255};
        }
    }
    return out;
}

}  // namespace vellum
