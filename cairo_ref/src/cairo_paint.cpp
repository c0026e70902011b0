// Paints for the Cairo reference (cairo_paint.h). Each paint maps to the Cairo pattern that
// means the same thing, with every pattern parameter (extend, filter, matrix) set explicitly.

#include "cairo_paint.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "cairo_hatch.h"
#include "vellum/fill/gradient.h"

namespace vellum::cairo_detail {
namespace {

struct PatternDeleter {
    void operator()(cairo_pattern_t* p) const { cairo_pattern_destroy(p); }
};
struct SurfaceDeleter {
    void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
    void operator()(cairo_t* cr) const { cairo_destroy(cr); }
};
using PatternPtr = std::unique_ptr<cairo_pattern_t, PatternDeleter>;
using SurfacePtr = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
using ContextPtr = std::unique_ptr<cairo_t, ContextDeleter>;

// A tile or sweep raster larger than this a side is clamped (and stretched to fit): Cairo's
// image limit is 32767, and a pattern tile that big is a document asking for gigabytes.
constexpr int kMaxRasterSide = 8192;
// A pattern tile raster above this many pixels (64 MiB) is drawn smaller and stretched: a
// huge tile is mostly outside the output anyway.
constexpr double kMaxRasterPixels = 16.0 * 1024 * 1024;

double d(float v) { return static_cast<double>(v); }

cairo_matrix_t to_cairo(const Transform& t) {
    cairo_matrix_t m;
    cairo_matrix_init(&m, t.a(), t.b(), t.c(), t.d(), t.e(), t.f());
    return m;
}

Transform from_cairo(const cairo_matrix_t& m) { return {m.xx, m.yx, m.xy, m.yy, m.x0, m.y0}; }

cairo_extend_t to_cairo(Spread spread) {
    switch (spread) {
        case Spread::kPad:
            return CAIRO_EXTEND_PAD;
        case Spread::kRepeat:
            return CAIRO_EXTEND_REPEAT;
        case Spread::kReflect:
            return CAIRO_EXTEND_REFLECT;
    }
    return CAIRO_EXTEND_PAD;
}

cairo_extend_t to_cairo(Extend extend) {
    switch (extend) {
        case Extend::kNone:
            return CAIRO_EXTEND_NONE;
        case Extend::kPad:
            return CAIRO_EXTEND_PAD;
        case Extend::kRepeat:
            return CAIRO_EXTEND_REPEAT;
        case Extend::kReflect:
            return CAIRO_EXTEND_REFLECT;
    }
    return CAIRO_EXTEND_NONE;
}

// GOOD: bilinear when magnified, a box filter over the covered pixels when minified (Cairo
// ≥ 1.14), the "smoothed so no pixel is skipped" of ImageFilter::kSmooth.
cairo_filter_t to_cairo(ImageFilter filter) {
    switch (filter) {
        case ImageFilter::kNearest:
            return CAIRO_FILTER_NEAREST;
        case ImageFilter::kBilinear:
            return CAIRO_FILTER_BILINEAR;
        case ImageFilter::kSmooth:
            return CAIRO_FILTER_GOOD;
    }
    return CAIRO_FILTER_BILINEAR;
}

// Sets `pattern` as the source; Cairo's pattern matrix maps user space to pattern space, the
// inverse of `pattern_to_user`.
bool set_source(cairo_t* cr, PatternPtr pattern, const Transform& pattern_to_user) {
    std::optional<Transform> inverse = pattern_to_user.inverted();
    if (!inverse || !inverse->is_finite()) return false;
    if (cairo_pattern_status(pattern.get()) != CAIRO_STATUS_SUCCESS) return false;
    cairo_matrix_t m = to_cairo(*inverse);
    cairo_pattern_set_matrix(pattern.get(), &m);
    cairo_set_source(cr, pattern.get());
    return true;
}

void add_stops(cairo_pattern_t* pattern, const GradientCommon& common, float opacity) {
    std::vector<ColorStop> stops = normalize_stops(common.stops);
    if (common.interpolation == ColorInterpolation::kStraight) {
        // pixman interpolates straight colour itself: the stops go in as they are.
        const float k = std::clamp(opacity, 0.0f, 1.0f);
        for (ColorStop& s : stops) s.color.a *= k;
    } else {
        stops = cairo_emulated_stops(stops, opacity);
    }
    for (const ColorStop& s : stops) {
        cairo_pattern_add_color_stop_rgba(pattern, d(s.offset), d(s.color.r), d(s.color.g),
                                          d(s.color.b), d(s.color.a));
    }
}

// Cairo's ARGB32: premultiplied, one native-endian word per pixel, A in the top byte.
std::uint32_t argb_word(float r, float g, float b, float a) {
    const auto q = [](float v) {
        return static_cast<std::uint32_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
    };
    return q(a) << 24 | q(r) << 16 | q(g) << 8 | q(b);
}

PixelBox device_box(cairo_t* cr, double ux0, double uy0, double ux1, double uy1) {
    double xs[4] = {ux0, ux1, ux0, ux1};
    double ys[4] = {uy0, uy0, uy1, uy1};
    double lo_x = INFINITY, lo_y = INFINITY, hi_x = -INFINITY, hi_y = -INFINITY;
    for (int i = 0; i < 4; ++i) {
        cairo_user_to_device(cr, &xs[i], &ys[i]);
        lo_x = std::min(lo_x, xs[i]);
        lo_y = std::min(lo_y, ys[i]);
        hi_x = std::max(hi_x, xs[i]);
        hi_y = std::max(hi_y, ys[i]);
    }
    const auto clampi = [](double v) { return static_cast<int>(std::clamp(v, -1e9, 1e9)); };
    return {clampi(std::floor(lo_x)), clampi(std::floor(lo_y)), clampi(std::ceil(hi_x)),
            clampi(std::ceil(hi_y))};
}

}  // namespace

PixelBox paint_region(cairo_t* cr) {
    double cx0, cy0, cx1, cy1;
    cairo_clip_extents(cr, &cx0, &cy0, &cx1, &cy1);
    PixelBox clip = device_box(cr, cx0, cy0, cx1, cy1);
    double fx0, fy0, fx1, fy1, sx0, sy0, sx1, sy1;
    cairo_fill_extents(cr, &fx0, &fy0, &fx1, &fy1);
    cairo_stroke_extents(cr, &sx0, &sy0, &sx1, &sy1);
    const bool has_fill = fx1 > fx0 && fy1 > fy0;
    const bool has_stroke = sx1 > sx0 && sy1 > sy0;
    if (!has_fill && !has_stroke) return clip;  // glyphs drawn without a path: the clip
    double ux0 = has_fill ? fx0 : sx0, uy0 = has_fill ? fy0 : sy0;
    double ux1 = has_fill ? fx1 : sx1, uy1 = has_fill ? fy1 : sy1;
    if (has_fill && has_stroke) {
        ux0 = std::min(fx0, sx0);
        uy0 = std::min(fy0, sy0);
        ux1 = std::max(fx1, sx1);
        uy1 = std::max(fy1, sy1);
    }
    PixelBox shape = device_box(cr, ux0, uy0, ux1, uy1);
    // One pixel of margin: antialiased edges reach into the pixels the extents round to.
    return {std::max(clip.x0, shape.x0 - 1), std::max(clip.y0, shape.y0 - 1),
            std::min(clip.x1, shape.x1 + 1), std::min(clip.y1, shape.y1 + 1)};
}

namespace {

// The independent rendering the issue asks for where Cairo has no equivalent: the sweep
// gradient is evaluated per device pixel centre by the CPU reference (gradient_t, apply_spread,
// sample_ramp) into an image surface aligned with the device pixels, used as the source.
bool set_sweep_source(cairo_t* cr, const SweepGradient& g, float opacity) {
    PixelBox box = paint_region(cr);
    if (box.empty()) return false;
    box.x1 = std::min(box.x1, box.x0 + kMaxRasterSide);
    box.y1 = std::min(box.y1, box.y0 + kMaxRasterSide);
    cairo_matrix_t ctm;
    cairo_get_matrix(cr, &ctm);
    // device → user → gradient space.
    std::optional<Transform> device_to_gradient = (from_cairo(ctm) * g.common.transform).inverted();
    if (!device_to_gradient) return false;
    const int w = box.x1 - box.x0;
    const int h = box.y1 - box.y0;
    SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h));
    if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) return false;
    cairo_surface_flush(surface.get());
    unsigned char* data = cairo_image_surface_get_data(surface.get());
    const auto stride = static_cast<std::size_t>(cairo_image_surface_get_stride(surface.get()));
    const std::vector<ColorStop> stops = normalize_stops(g.common.stops);
    for (int y = 0; y < h; ++y) {
        unsigned char* row = data + static_cast<std::size_t>(y) * stride;
        for (int x = 0; x < w; ++x) {
            const Point p = device_to_gradient->map(
                {static_cast<float>(box.x0 + x) + 0.5f, static_cast<float>(box.y0 + y) + 0.5f});
            std::uint32_t word = 0;
            if (std::optional<float> t = gradient_t(g, p)) {
                const PremulColor c =
                    sample_ramp(stops, apply_spread(*t, g.common.spread), g.common.interpolation);
                word = argb_word(c.r * opacity, c.g * opacity, c.b * opacity, c.a * opacity);
            }
            std::memcpy(row + static_cast<std::size_t>(x) * 4, &word, 4);
        }
    }
    cairo_surface_mark_dirty(surface.get());
    PatternPtr pattern(cairo_pattern_create_for_surface(surface.get()));
    // Pixel-aligned with the device grid, so NEAREST reproduces the samples exactly; PAD so
    // antialiased edge pixels past the box still find a colour.
    cairo_pattern_set_filter(pattern.get(), CAIRO_FILTER_NEAREST);
    cairo_pattern_set_extend(pattern.get(), CAIRO_EXTEND_PAD);
    // pattern (surface pixels) → device → user.
    std::optional<Transform> device_to_user = from_cairo(ctm).inverted();
    if (!device_to_user) return false;
    return set_source(cr, std::move(pattern),
                      *device_to_user * Transform::translate(box.x0, box.y0));
}

// An ImagePaint as a surface pattern; the opacity is baked into the pixels.
bool set_image_source(cairo_t* cr, const ImagePaint& p, float opacity) {
    const Pixmap& img = *p.image;
    SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, img.width(), img.height()));
    if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) return false;
    cairo_surface_flush(surface.get());
    unsigned char* data = cairo_image_surface_get_data(surface.get());
    const auto stride = static_cast<std::size_t>(cairo_image_surface_get_stride(surface.get()));
    const float k = std::clamp(opacity * p.opacity, 0.0f, 1.0f) / 255.0f;
    for (int y = 0; y < img.height(); ++y) {
        std::span<const Rgba8> src = img.row(y);
        unsigned char* row = data + static_cast<std::size_t>(y) * stride;
        for (std::size_t x = 0; x < src.size(); ++x) {
            const Rgba8 c = src[x];
            const std::uint32_t word = argb_word(c.r * k, c.g * k, c.b * k, c.a * k);
            std::memcpy(row + x * 4, &word, 4);
        }
    }
    cairo_surface_mark_dirty(surface.get());
    PatternPtr pattern(cairo_pattern_create_for_surface(surface.get()));
    cairo_pattern_set_extend(pattern.get(), to_cairo(p.extend));
    cairo_pattern_set_filter(pattern.get(), to_cairo(p.filter));
    return set_source(cr, std::move(pattern), p.transform);
}

// A ScenePattern: the content drawn once into a tile raster at device resolution, then
// repeated. When the tile maps onto a whole number of device pixels without rotation (the
// common case), the raster is laid on the device pixel grid with the tile's corner snapped to
// the nearest pixel corner (ties down, where resvg's nearest-neighbour tile sampling puts it),
// so cells stay crisp when repeated; the content moves by less than half a pixel. Otherwise
// the raster is the tile's device size rounded up, stretched back onto the tile, and sampled
// bilinearly.
Result<bool> set_pattern_source(cairo_t* cr, const ScenePattern& p, float opacity,
                                const DrawContentFn& draw) {
    if (!draw) return false;
    cairo_matrix_t ctm;
    cairo_get_matrix(cr, &ctm);
    const Transform user_to_device = from_cairo(ctm);
    const Transform to_device = user_to_device * p.transform;
    const double tw = d(p.tile.width());
    const double th = d(p.tile.height());
    double dev_w = std::hypot(to_device.a() * tw, to_device.b() * tw);
    double dev_h = std::hypot(to_device.c() * th, to_device.d() * th);
    // The GL backend's cap (gl_paint.cpp): a tile is rasterised at most twice the output's
    // longer side, so its cost follows the output, not the zoom (a pattern under scale(2e9)
    // drew a 16 Mpx raster per use). A capped tile is stretched, never aligned.
    bool capped = false;
    if (cairo_surface_t* target = cairo_get_group_target(cr);
        cairo_surface_get_type(target) == CAIRO_SURFACE_TYPE_IMAGE) {
        const double cap = std::max(256.0, 2.0 * std::max(cairo_image_surface_get_width(target),
                                                          cairo_image_surface_get_height(target)));
        if (dev_w > cap || dev_h > cap) {
            const double k = cap / std::max(dev_w, dev_h);
            dev_w *= k;
            dev_h *= k;
            capped = true;
        }
    }
    const bool fits = !capped && dev_w * dev_h <= kMaxRasterPixels && dev_w <= kMaxRasterSide &&
                      dev_h <= kMaxRasterSide;
    if (!fits && dev_w * dev_h > kMaxRasterPixels) {
        const double k = std::sqrt(kMaxRasterPixels / (dev_w * dev_h));
        dev_w *= k;
        dev_h *= k;
    }
    // 1e-3 px: far below anything visible, above the rounding of a float tile times a scale.
    const auto whole = [](double v) { return std::abs(v - std::round(v)) < 1e-3; };
    // No rotation anywhere in the chain (rotations that cancel still go the general way, as
    // in resvg, whose float composition leaves them slightly off axis).
    const bool aligned = fits && user_to_device.is_scale_translate() &&
                         p.transform.is_scale_translate() && to_device.a() > 0.0 &&
                         to_device.d() > 0.0 && whole(dev_w) && whole(dev_h) &&
                         std::round(dev_w) >= 1.0 && std::round(dev_h) >= 1.0;
    // A tile thinner than a pixel on the output is drawn one pixel wide (NaN too).
    const auto side = [](double v) {
        if (!(v >= 1.0)) return 1;
        return static_cast<int>(std::min(v, static_cast<double>(kMaxRasterSide)));
    };
    const int w = side(aligned ? std::round(dev_w) : std::ceil(dev_w - 1e-3));
    const int h = side(aligned ? std::round(dev_h) : std::ceil(dev_h - 1e-3));
    if (!(dev_w > 0.0) || !(dev_h > 0.0)) {
        return make_error(ErrorCode::kInvalid, "pattern tile covers no area on the output");
    }
    // raster → pattern space (drawing the tile) and → user space (sampling it).
    const Transform raster_to_pattern =
        Transform::translate(p.tile.left, p.tile.top) * Transform::scale(tw / w, th / h);
    // A side under a pixel on the output is rasterised one pixel wide (side() above), so the
    // raster is constant along it (the tile's average there). Sampled through the true
    // mapping it would put 1/side into the pattern matrix, past pixman's 16.16 fixed point
    // (Cairo then fails the whole context "out of memory": a 1e-6 tile did); stretched to one
    // device pixel the repeated pattern is the same. GL's tiles are 1 px at least too.
    const double stretch_x = w == 1 && dev_w < 1.0 ? 1.0 / dev_w : 1.0;
    const double stretch_y = h == 1 && dev_h < 1.0 ? 1.0 / dev_h : 1.0;
    Transform raster_to_user = p.transform * Transform::translate(p.tile.left, p.tile.top) *
                               Transform::scale(tw / w * stretch_x, th / h * stretch_y);
    if (aligned) {
        const double ox = to_device.a() * d(p.tile.left) + to_device.e();
        const double oy = to_device.d() * d(p.tile.top) + to_device.f();
        std::optional<Transform> device_to_user = user_to_device.inverted();
        if (!device_to_user) return false;
        raster_to_user =
            *device_to_user * Transform::translate(std::ceil(ox - 0.5), std::ceil(oy - 0.5));
    }
    SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h));
    if (const cairo_status_t s = cairo_surface_status(surface.get()); s != CAIRO_STATUS_SUCCESS) {
        return make_error(ErrorCode::kLimit,
                          std::string("pattern tile surface: cairo: ") + cairo_status_to_string(s));
    }
    {
        ContextPtr tile(cairo_create(surface.get()));
        std::optional<Transform> pattern_to_raster = raster_to_pattern.inverted();
        if (!pattern_to_raster) return false;
        const bool fade = opacity < 1.0f;
        if (fade) cairo_push_group(tile.get());
        cairo_matrix_t m = to_cairo(*pattern_to_raster);
        cairo_set_matrix(tile.get(), &m);
        const Status s = draw(tile.get(), *p.content);
        if (fade) {
            cairo_pop_group_to_source(tile.get());
            cairo_set_operator(tile.get(), CAIRO_OPERATOR_OVER);
            cairo_paint_with_alpha(tile.get(), d(opacity));
        }
        if (!s) return s.error();
        if (const cairo_status_t t = cairo_status(tile.get()); t != CAIRO_STATUS_SUCCESS) {
            return make_error(ErrorCode::kInvalid,
                              std::string("pattern tile: cairo: ") + cairo_status_to_string(t));
        }
    }
    cairo_surface_flush(surface.get());
    PatternPtr pattern(cairo_pattern_create_for_surface(surface.get()));
    cairo_pattern_set_extend(pattern.get(), CAIRO_EXTEND_REPEAT);
    // Aligned: pixel centres land on raster pixel centres, so bilinear is exact; otherwise it
    // smooths the sub-pixel phase.
    cairo_pattern_set_filter(pattern.get(), CAIRO_FILTER_BILINEAR);
    return set_source(cr, std::move(pattern), raster_to_user);
}

}  // namespace

std::vector<ColorStop> cairo_emulated_stops(std::span<const ColorStop> stops, float opacity) {
    const float k = std::clamp(opacity, 0.0f, 1.0f);
    std::vector<ColorStop> in(stops.begin(), stops.end());
    for (ColorStop& s : in) s.color.a *= k;
    if (in.size() < 2) return in;
    std::vector<ColorStop> out;
    const auto push = [&](const ColorStop& s) {
        if (out.empty() || !(out.back() == s)) out.push_back(s);
    };
    for (std::size_t i = 0; i + 1 < in.size(); ++i) {
        ColorStop lo = in[i];
        ColorStop hi = in[i + 1];
        const float da = hi.color.a - lo.color.a;
        if (lo.offset == hi.offset || da == 0.0f) {
            push(lo);
            push(hi);
            continue;
        }
        // A transparent end has no colour of its own: giving it the other end's makes
        // pixman's straight interpolation equal the premultiplied one exactly.
        if (lo.color.a == 0.0f) {
            lo.color = hi.color.with_opacity(0.0f);
        } else if (hi.color.a == 0.0f) {
            hi.color = lo.color.with_opacity(0.0f);
        } else {
            // Straight minus premultiplied interpolation is −f(1−f)·Δa·Δc over a segment, so n
            // pieces keep it ≤ |Δa|/(4n); n = 64·|Δa| holds it below 1/255.
            const int n = std::clamp(static_cast<int>(std::ceil(std::abs(da) * 64.0f)), 1, 64);
            const PremulColor a = lo.color.premultiplied();
            const PremulColor b = hi.color.premultiplied();
            push(lo);
            for (int j = 1; j < n; ++j) {
                const float f = static_cast<float>(j) / static_cast<float>(n);
                const PremulColor c{a.r + (b.r - a.r) * f, a.g + (b.g - a.g) * f,
                                    a.b + (b.b - a.b) * f, a.a + (b.a - a.a) * f};
                push({lo.offset + (hi.offset - lo.offset) * f, c.unpremultiplied()});
            }
            push(hi);
            continue;
        }
        push(lo);
        push(hi);
    }
    return out;
}

Result<bool> set_paint_source(cairo_t* cr, const Paint& paint, float opacity, const Rect& bounds,
                              const DrawContentFn& draw) {
    std::optional<Paint> resolved = resolve_paint_units(paint, bounds);
    if (!resolved) return false;
    opacity = std::isnan(opacity) ? 0.0f : std::clamp(opacity, 0.0f, 1.0f);
    return std::visit(
        [&](const auto& p) -> Result<bool> {
            using T = std::decay_t<decltype(p)>;
            if constexpr (std::is_same_v<T, SolidPaint>) {
                const Color c = p.color.with_opacity(opacity);
                cairo_set_source_rgba(cr, d(c.r), d(c.g), d(c.b), d(c.a));
                return true;
            } else if constexpr (std::is_same_v<T, LinearGradient>) {
                PatternPtr pat(cairo_pattern_create_linear(d(p.start.x), d(p.start.y), d(p.end.x),
                                                           d(p.end.y)));
                add_stops(pat.get(), p.common, opacity);
                cairo_pattern_set_extend(pat.get(), to_cairo(p.common.spread));
                cairo_pattern_set_filter(pat.get(), CAIRO_FILTER_GOOD);
                return set_source(cr, std::move(pat), p.common.transform);
            } else if constexpr (std::is_same_v<T, RadialGradient>) {
                // Cairo's radial gradient is the same two-point conical one (circle 0 the
                // focal circle at t = 0, circle 1 the end circle), with pixman taking the
                // largest t whose radius is ≥ 0, as Canvas and SVG 2 do.
                PatternPtr pat(cairo_pattern_create_radial(
                    d(p.focal.x), d(p.focal.y), d(std::max(p.focal_radius, 0.0f)), d(p.center.x),
                    d(p.center.y), d(p.radius)));
                add_stops(pat.get(), p.common, opacity);
                cairo_pattern_set_extend(pat.get(), to_cairo(p.common.spread));
                cairo_pattern_set_filter(pat.get(), CAIRO_FILTER_GOOD);
                return set_source(cr, std::move(pat), p.common.transform);
            } else if constexpr (std::is_same_v<T, SweepGradient>) {
                return set_sweep_source(cr, p, opacity);
            } else if constexpr (std::is_same_v<T, ImagePaint>) {
                return set_image_source(cr, p, opacity);
            } else if constexpr (std::is_same_v<T, ScenePattern>) {
                return set_pattern_source(cr, p, opacity, draw);
            } else if constexpr (std::is_same_v<T, HatchPaint>) {
                return set_hatch_source(cr, p, opacity);  // cairo_hatch.cpp
            } else {
                static_assert(std::is_same_v<T, StipplePaint>);
                return set_stipple_source(cr, p, opacity);
            }
        },
        *resolved);
}

}  // namespace vellum::cairo_detail
