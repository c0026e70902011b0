// Hatches and stipples as explicit Cairo geometry (cairo_hatch.h). The rasterizing is Cairo's;
// only the choice of when lines are too dense to draw one by one follows fill/hatch.h.

#include "cairo_hatch.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>
#include <optional>

#include "cairo_paint.h"
#include "vellum/fill/hatch.h"

namespace vellum::cairo_detail {
namespace {

using SurfaceHandle = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
using ContextHandle = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>;
using PatternHandle = std::unique_ptr<cairo_pattern_t, decltype(&cairo_pattern_destroy)>;

// A raster side past this is cut (the region is clipped to the output, so only a huge output
// reaches it); Cairo's own image limit is 32767.
constexpr int kMaxSide = 8192;

double d(float v) { return static_cast<double>(v); }

struct Vec {
    double x = 0.0;
    double y = 0.0;
};

Vec map(const Transform& m, Vec p) {
    return {m.a() * p.x + m.c() * p.y + m.e(), m.b() * p.x + m.d() * p.y + m.f()};
}

void set_color(cairo_t* cr, const Color& c) {
    const auto q = [](float v) { return std::isnan(v) ? 0.0 : std::clamp(d(v), 0.0, 1.0); };
    cairo_set_source_rgba(cr, q(c.r), q(c.g), q(c.b), q(c.a));
}

// The device-aligned offscreen surface a hatch or stipple is drawn into, and the map from
// paint space to its pixels.
struct Raster {
    SurfaceHandle surface{nullptr, cairo_surface_destroy};
    ContextHandle cr{nullptr, cairo_destroy};
    PixelBox box;
    Transform device_to_raster;
    Transform paint_to_raster;
    std::optional<Transform> raster_to_paint;
    int width = 0;
    int height = 0;
};

std::optional<Raster> begin_raster(cairo_t* cr, const Transform& paint_to_user, float opacity) {
    Raster r;
    r.box = paint_region(cr);
    if (r.box.empty()) return std::nullopt;
    r.box.x1 = std::min(r.box.x1, r.box.x0 + kMaxSide);
    r.box.y1 = std::min(r.box.y1, r.box.y0 + kMaxSide);
    r.width = r.box.x1 - r.box.x0;
    r.height = r.box.y1 - r.box.y0;
    cairo_matrix_t ctm;
    cairo_get_matrix(cr, &ctm);
    const Transform user_to_device{ctm.xx, ctm.yx, ctm.xy, ctm.yy, ctm.x0, ctm.y0};
    r.device_to_raster = Transform::translate(-r.box.x0, -r.box.y0);
    r.paint_to_raster = r.device_to_raster * user_to_device * paint_to_user;
    r.raster_to_paint = r.paint_to_raster.inverted();
    if (!r.paint_to_raster.is_finite() || !r.raster_to_paint || !r.raster_to_paint->is_finite()) {
        return std::nullopt;
    }
    r.surface.reset(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, r.width, r.height));
    if (cairo_surface_status(r.surface.get()) != CAIRO_STATUS_SUCCESS) return std::nullopt;
    r.cr.reset(cairo_create(r.surface.get()));
    if (cairo_status(r.cr.get()) != CAIRO_STATUS_SUCCESS) return std::nullopt;
    // Every state the drawing depends on, set explicitly (docs/architecture.md §4): the shape's
    // antialiasing (so --aa none draws aliased lines too), nonzero fill, source over.
    cairo_set_antialias(r.cr.get(), cairo_get_antialias(cr));
    cairo_set_fill_rule(r.cr.get(), CAIRO_FILL_RULE_WINDING);
    cairo_set_operator(r.cr.get(), CAIRO_OPERATOR_OVER);
    cairo_set_tolerance(r.cr.get(), 0.1);
    if (opacity < 1.0f) cairo_push_group(r.cr.get());
    return r;
}

// The raster (the group drawn so far, times `opacity`) as `cr`'s source, pixel-aligned with
// the device, so NEAREST reproduces it exactly; PAD so antialiased edge pixels just past the
// box still find a colour.
bool finish_raster(cairo_t* cr, Raster& r, float opacity) {
    if (opacity < 1.0f) {
        cairo_pop_group_to_source(r.cr.get());
        cairo_paint_with_alpha(r.cr.get(), d(opacity));
    }
    if (cairo_status(r.cr.get()) != CAIRO_STATUS_SUCCESS) return false;
    cairo_surface_flush(r.surface.get());
    PatternHandle pattern(cairo_pattern_create_for_surface(r.surface.get()), cairo_pattern_destroy);
    if (cairo_pattern_status(pattern.get()) != CAIRO_STATUS_SUCCESS) return false;
    cairo_pattern_set_filter(pattern.get(), CAIRO_FILTER_NEAREST);
    cairo_pattern_set_extend(pattern.get(), CAIRO_EXTEND_PAD);
    // Cairo's pattern matrix maps user space to pattern (raster) space.
    cairo_matrix_t ctm;
    cairo_get_matrix(cr, &ctm);
    const Transform user_to_device{ctm.xx, ctm.yx, ctm.xy, ctm.yy, ctm.x0, ctm.y0};
    const Transform user_to_raster = r.device_to_raster * user_to_device;
    cairo_matrix_t m;
    cairo_matrix_init(&m, user_to_raster.a(), user_to_raster.b(), user_to_raster.c(),
                      user_to_raster.d(), user_to_raster.e(), user_to_raster.f());
    cairo_pattern_set_matrix(pattern.get(), &m);
    cairo_set_source(cr, pattern.get());
    return true;
}

// Appends the paint-space quadrilateral a → b → c → d, mapped to raster pixels.
void add_quad(cairo_t* cr, const Transform& m, Vec a, Vec b, Vec c, Vec e) {
    const Vec pa = map(m, a), pb = map(m, b), pc = map(m, c), pe = map(m, e);
    cairo_move_to(cr, pa.x, pa.y);
    cairo_line_to(cr, pb.x, pb.y);
    cairo_line_to(cr, pc.x, pc.y);
    cairo_line_to(cr, pe.x, pe.y);
    cairo_close_path(cr);
}

// The extent of the raster's four corners in paint space along `axis`.
void project_raster(const Raster& r, Vec axis, double& lo, double& hi) {
    lo = INFINITY;
    hi = -INFINITY;
    const double w = r.width;
    const double h = r.height;
    for (Vec c : {Vec{0, 0}, Vec{w, 0}, Vec{0, h}, Vec{w, h}}) {
        const Vec p = map(*r.raster_to_paint, c);
        const double s = axis.x * p.x + axis.y * p.y;
        lo = std::min(lo, s);
        hi = std::max(hi, s);
    }
}

// One family: a rectangle of the line width around each line centre n·p = offset + k·spacing,
// running along the lines across the whole raster, all filled at once (they are disjoint, so
// Cairo's coverage of their union is the sum hatch.h defines).
void draw_family(const Raster& r, const HatchLines& lines) {
    cairo_t* cr = r.cr.get();
    const double spacing = d(lines.spacing);
    const double width = d(lines.width);
    const double offset = d(lines.offset);
    if (!(spacing > 0.0) || !std::isfinite(spacing) || !(width > 0.0) || !std::isfinite(offset) ||
        !std::isfinite(d(lines.angle_deg))) {
        return;
    }
    set_color(cr, lines.color);
    if (width >= spacing) {
        cairo_paint(cr);  // overlapping lines: solid
        return;
    }
    const double rad = d(lines.angle_deg) * std::numbers::pi / 180.0;
    const Vec dir{std::cos(rad), std::sin(rad)};
    const Vec n{-dir.y, dir.x};  // the direction turned by +90°
    double s_lo = 0.0, s_hi = 0.0, t_lo = 0.0, t_hi = 0.0;
    project_raster(r, n, s_lo, s_hi);
    project_raster(r, dir, t_lo, t_hi);
    const double half_w = 0.5 * width;
    const double k_lo = std::ceil((s_lo - offset - half_w) / spacing);
    const double k_hi = std::floor((s_hi - offset + half_w) / spacing);
    if (!(k_hi >= k_lo)) return;  // no line crosses the region (NaN too)
    // The stripes a pixel's footprint meets, as hatch.h counts them: the footprint spans
    // |g_x| + |g_y| in paint units along n (g = M⁻ᵀ n), plus a line width. Past
    // kHatchMaxStripes (midway between the counts the CPU reference switches at) or the line
    // cap, the mean colour.
    const Transform& inv = *r.raster_to_paint;
    const double gx = n.x * inv.a() + n.y * inv.b();
    const double gy = n.x * inv.c() + n.y * inv.d();
    const double stripes = (std::abs(gx) + std::abs(gy) + width) / spacing;
    if (!(stripes <= kHatchMaxStripes + 0.5) || k_hi - k_lo + 1.0 > kMaxCairoHatchLines) {
        cairo_paint_with_alpha(cr, width / spacing);
        return;
    }
    // Counted by an integer: past 2^53, k + 1 == k and a loop over k would never end.
    const auto count = static_cast<int>(k_hi - k_lo + 1.0);
    for (int i = 0; i < count; ++i) {
        const double c = offset + (k_lo + i) * spacing;
        const Vec lo{n.x * (c - half_w), n.y * (c - half_w)};
        const Vec hi{n.x * (c + half_w), n.y * (c + half_w)};
        add_quad(cr, r.paint_to_raster, {lo.x + dir.x * t_lo, lo.y + dir.y * t_lo},
                 {hi.x + dir.x * t_lo, hi.y + dir.y * t_lo},
                 {hi.x + dir.x * t_hi, hi.y + dir.y * t_hi},
                 {lo.x + dir.x * t_hi, lo.y + dir.y * t_hi});
    }
    cairo_fill(cr);
}

}  // namespace

bool set_hatch_source(cairo_t* cr, const HatchPaint& paint, float opacity) {
    std::optional<Raster> r = begin_raster(cr, paint.transform, opacity);
    if (!r) return false;
    set_color(r->cr.get(), paint.background);
    cairo_paint(r->cr.get());
    const std::size_t count = std::min(paint.families.size(), kMaxHatchFamilies);
    for (std::size_t i = 0; i < count; ++i) draw_family(*r, paint.families[i]);
    return finish_raster(cr, *r, opacity);
}

bool set_stipple_source(cairo_t* cr, const StipplePaint& paint, float opacity) {
    std::optional<Raster> r = begin_raster(cr, paint.transform, opacity);
    if (!r) return false;
    cairo_t* tc = r->cr.get();
    set_color(tc, paint.background);
    cairo_paint(tc);
    set_color(tc, paint.color);
    double x_lo = 0.0, x_hi = 0.0, y_lo = 0.0, y_hi = 0.0;
    project_raster(*r, {1, 0}, x_lo, x_hi);
    project_raster(*r, {0, 1}, y_lo, y_hi);
    const double c0 = std::floor(x_lo), c1 = std::ceil(x_hi);
    const double r0 = std::floor(y_lo), r1 = std::ceil(y_hi);
    // Finite and below 1e15: exact integers, well inside long long (a map with entries near
    // the double range can overflow the corners to infinity).
    const bool in_range = std::isfinite(c0) && std::isfinite(c1) && std::isfinite(r0) &&
                          std::isfinite(r1) &&
                          std::max({std::abs(c0), std::abs(c1), std::abs(r0), std::abs(r1)}) < 1e15;
    if (!in_range || (c1 - c0) * (r1 - r0) > kMaxCairoStippleCells) {
        // Cells far below a pixel: the mask's mean.
        int bits = 0;
        for (std::uint32_t row : paint.rows) bits += std::popcount(row);
        cairo_paint_with_alpha(tc, bits / 1024.0);
        return finish_raster(cr, *r, opacity);
    }
    const auto col_first = static_cast<long long>(c0);
    const auto col_end = static_cast<long long>(c1);
    for (auto row = static_cast<long long>(r0); row < static_cast<long long>(r1); ++row) {
        // Runs of set cells along the row become one rectangle each.
        long long run = 0;
        bool in_run = false;
        for (long long col = col_first; col <= col_end; ++col) {
            const bool set = col < col_end && stipple_cell_set(paint, col, row);
            if (set && !in_run) {
                run = col;
                in_run = true;
            } else if (!set && in_run) {
                const auto x0 = static_cast<double>(run), x1 = static_cast<double>(col);
                const auto y0 = static_cast<double>(row), y1 = y0 + 1.0;
                add_quad(tc, r->paint_to_raster, {x0, y0}, {x1, y0}, {x1, y1}, {x0, y1});
                in_run = false;
            }
        }
    }
    cairo_fill(tc);
    return finish_raster(cr, *r, opacity);
}

}  // namespace vellum::cairo_detail
