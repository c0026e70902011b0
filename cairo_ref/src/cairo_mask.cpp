// Clip and mask layers for the Cairo reference (cairo_mask.h). A clip is an alpha mask of
// opaque shapes (scene.h), so both go through cairo_mask; luminance masks are converted to an
// A8 surface first, as Cairo masks by alpha only.

#include "cairo_mask.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>

namespace vellum::cairo_detail {
namespace {

struct PatternDeleter {
    void operator()(cairo_pattern_t* p) const { cairo_pattern_destroy(p); }
};
using PatternPtr = std::unique_ptr<cairo_pattern_t, PatternDeleter>;
struct SurfaceDeleter {
    void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
using SurfacePtr = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;

// scene.h's luminance coefficients (sRGB, no linearRGB conversion, as resvg does). On
// premultiplied channels the weighted sum is already luminance × alpha, so no division.
constexpr double kLumR = 0.2125;
constexpr double kLumG = 0.7154;
constexpr double kLumB = 0.0721;

// An A8 pattern holding luminance × alpha of the ARGB32 group pattern `rgba`, with the same
// device offset and matrix so it lines up with the layer. nullptr when `rgba` is not an image
// surface (Cairo's image backend always makes one) or on allocation failure.
PatternPtr luminance_pattern(cairo_pattern_t* rgba) {
    cairo_surface_t* src = nullptr;
    if (cairo_pattern_get_surface(rgba, &src) != CAIRO_STATUS_SUCCESS || src == nullptr ||
        cairo_surface_get_type(src) != CAIRO_SURFACE_TYPE_IMAGE ||
        cairo_image_surface_get_format(src) != CAIRO_FORMAT_ARGB32) {
        return nullptr;
    }
    cairo_surface_flush(src);
    const int w = cairo_image_surface_get_width(src);
    const int h = cairo_image_surface_get_height(src);
    SurfacePtr dst(cairo_image_surface_create(CAIRO_FORMAT_A8, w, h));
    if (cairo_surface_status(dst.get()) != CAIRO_STATUS_SUCCESS) return nullptr;
    cairo_surface_flush(dst.get());
    const unsigned char* in = cairo_image_surface_get_data(src);
    unsigned char* out = cairo_image_surface_get_data(dst.get());
    const auto in_stride = static_cast<std::size_t>(cairo_image_surface_get_stride(src));
    const auto out_stride = static_cast<std::size_t>(cairo_image_surface_get_stride(dst.get()));
    for (int y = 0; y < h; ++y) {
        const unsigned char* s = in + static_cast<std::size_t>(y) * in_stride;
        unsigned char* d = out + static_cast<std::size_t>(y) * out_stride;
        for (int x = 0; x < w; ++x) {
            std::uint32_t word;
            std::memcpy(&word, s + 4 * static_cast<std::size_t>(x), 4);
            const double l = kLumR * static_cast<double>((word >> 16) & 0xFF) +
                             kLumG * static_cast<double>((word >> 8) & 0xFF) +
                             kLumB * static_cast<double>(word & 0xFF);
            d[x] = static_cast<unsigned char>(std::clamp(l + 0.5, 0.0, 255.0));
        }
    }
    cairo_surface_mark_dirty(dst.get());
    double dx = 0.0, dy = 0.0;
    cairo_surface_get_device_offset(src, &dx, &dy);
    cairo_surface_set_device_offset(dst.get(), dx, dy);
    PatternPtr pattern(cairo_pattern_create_for_surface(dst.get()));
    cairo_matrix_t m;
    cairo_pattern_get_matrix(rgba, &m);
    cairo_pattern_set_matrix(pattern.get(), &m);
    return pattern;
}

// Renders `mask`'s content into a group of its own and returns it as a pattern to mask by
// (nullptr: the mask covers nothing).
Result<PatternPtr> mask_pattern(cairo_t* cr, const Mask& mask, const DrawGroupFn& draw) {
    if (mask.content == nullptr) return PatternPtr{};
    cairo_push_group_with_content(cr, CAIRO_CONTENT_COLOR_ALPHA);
    const Status status = draw(*mask.content);
    PatternPtr pattern(cairo_pop_group(cr));
    if (!status) return status.error();
    if (mask.kind == Mask::Kind::kLuminance) {
        PatternPtr lum = luminance_pattern(pattern.get());
        // Without an image surface the alpha is the best remaining approximation.
        if (lum != nullptr) return lum;
    }
    return pattern;
}

}  // namespace

Status composite_masked_layer(cairo_t* cr, const Group& group, const DrawGroupFn& draw) {
    PatternPtr layer(cairo_pop_group(cr));
    for (const Mask* mask : {group.clip.get(), group.mask.get()}) {
        if (mask == nullptr) continue;
        auto pattern = mask_pattern(cr, *mask, draw);
        if (!pattern) return pattern.error();
        // An empty mask removes everything: nothing to composite.
        if (*pattern == nullptr) return Ok{};
        // layer ← layer × mask, in a group of its own so the next mask multiplies again.
        cairo_push_group_with_content(cr, CAIRO_CONTENT_COLOR_ALPHA);
        cairo_set_operator(cr, CAIRO_OPERATOR_OVER);
        cairo_set_source(cr, layer.get());
        cairo_mask(cr, pattern->get());
        layer.reset(cairo_pop_group(cr));
    }
    cairo_set_source(cr, layer.get());
    cairo_set_operator(cr, CAIRO_OPERATOR_OVER);
    cairo_paint_with_alpha(cr, static_cast<double>(std::min(group.opacity, 1.0f)));
    return Ok{};
}

}  // namespace vellum::cairo_detail
