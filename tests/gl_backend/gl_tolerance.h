#pragma once

// The GL-vs-Cairo tolerance table per AA class (docs/architecture.md §5), shared by the GL
// comparison tests. Interior pixels (away from the reference's edges) must always match within the
// threshold; edges get the budget.

#include "vellum/image/diff.h"
#include "vellum/scene/renderer.h"

namespace vellum::test {

struct Tolerance {
    int threshold;            // channel difference that counts a pixel as "over"
    double max_mean;          // mean absolute channel difference, 0..255
    double max_edge_percent;  // edge pixels over the threshold, % of all pixels
};

inline Tolerance tolerance_for(Antialias aa) {
    switch (aa) {
        case Antialias::kAnalytic:
            // Exact area vs Cairo's own exact-area scan converter: only 8-bit rounding in
            // blending (and of mask layers: one multiply per mask) and flattening differences
            // (both at 0.1 px) remain.
            return {16, 0.5, 0.5};
        case Antialias::kMsaa:
            // 4 samples quantise edge coverage to quarters (±32 levels), vs Cairo's grey AA.
            return {72, 1.5, 3.0};
        case Antialias::kNone:
            // Both aliased, but sample-on-the-edge ties may break differently: a whole edge
            // pixel can flip, so only the count of such pixels is bounded.
            return {25, 3.0, 4.0};
    }
    return {};
}

/// Edge pixels over the threshold, % of all pixels (what max_edge_percent bounds).
inline double edge_percent(const DiffStats& d) {
    return d.pixel_count == 0 ? 0.0
                              : 100.0 * static_cast<double>(d.edge_pixels_over) /
                                    static_cast<double>(d.pixel_count);
}

/// True when `d` (compare_images at tol.threshold) is within the class: no interior pixel
/// over, the mean and the edge share within their bounds.
inline bool within(const DiffStats& d, const Tolerance& tol) {
    return d.interior_pixels_over == 0 && d.mean_abs_diff <= tol.max_mean &&
           edge_percent(d) <= tol.max_edge_percent;
}

/// "Analytic", "Msaa", "None": for test names and output files.
inline const char* aa_name(Antialias a) {
    return a == Antialias::kAnalytic ? "Analytic" : (a == Antialias::kMsaa ? "Msaa" : "None");
}

}  // namespace vellum::test
