// Paint records, pattern tiles and paint textures of the GL backend (gl_paint.h). The shader
// half is gl_paint_shader.h; the CPU reference both are tested against is fill/gradient.h.
#include "gl_paint.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <type_traits>
#include <utility>
#include <variant>

#include "vellum/fill/gradient.h"
#include "vellum/fill/hatch.h"
#include "vellum/scene/scene.h"

namespace vellum::gl {

void PaintTable::clear() {
    texels.clear();
    images = {};
    mip_slots = 0;
    open_slots = 0;
    kinds = 0;
    fitted.clear();
}

void PaintTable::end_chunk() {
    for (int s = 0; s < kImageSlots; ++s) {
        if ((open_slots & (1u << s)) == 0) images[static_cast<std::size_t>(s)].reset();
    }
    mip_slots &= open_slots;
}

namespace {

// The linear part of `m`, for tile keys.
struct Linear {
    double a, b, c, d;
    bool operator==(const Linear&) const = default;
};

Linear linear_of(const Transform& m) { return {m.a(), m.b(), m.c(), m.d()}; }

bool uses_bounds(const ScenePattern& p) {
    return p.units == PaintUnits::kObjectBoundingBox ||
           p.content_units == PaintUnits::kObjectBoundingBox;
}

// The shape's objectBoundingBox: its geometry without stroke (SVG 1.1 §7.11).
Rect shape_bounds(const Shape& shape) { return shape.path ? shape.path->tight_bounds() : Rect{}; }

bool same_key(const PatternTile& t, const ScenePattern& p, const Rect& bounds, const Linear& l) {
    return t.content == p.content.get() && t.tile == p.tile && t.transform == p.transform &&
           t.units == p.units && t.content_units == p.content_units &&
           (!uses_bounds(p) || t.bounds == bounds) && Linear{t.a, t.b, t.c, t.d} == l;
}

const PatternTile* find_tile(const PatternTiles& tiles, const ScenePattern& p, const Rect& bounds,
                             const Transform& xf) {
    const Linear l = linear_of(xf);
    for (const PatternTile& t : tiles.tiles) {
        if (same_key(t, p, bounds, l)) return &t;
    }
    return nullptr;
}

// Renders the tile of pattern `p` painting a shape with `bounds` under `xf` into `tiles`,
// unless it is there already.
void request_tile(const ScenePattern& p, const Rect& bounds, const Transform& xf,
                  const RenderOptions& options, const TileRenderFn& render, PatternTiles& tiles) {
    if (find_tile(tiles, p, bounds, xf) != nullptr) return;
    PatternTile entry;
    entry.content = p.content.get();
    entry.tile = p.tile;
    entry.transform = p.transform;
    entry.units = p.units;
    entry.content_units = p.content_units;
    if (uses_bounds(p)) entry.bounds = bounds;
    const Linear l = linear_of(xf);
    entry.a = l.a;
    entry.b = l.b;
    entry.c = l.c;
    entry.d = l.d;
    const std::optional<Paint> resolved = resolve_paint_units(Paint{p}, bounds);
    const auto* pattern = resolved ? std::get_if<ScenePattern>(&*resolved) : nullptr;
    if (pattern != nullptr) {
        // The tile's size on the output: its sides mapped through pattern → device.
        const Transform m = xf * pattern->transform;
        const Rect tile = pattern->tile;
        const Point side_x = m.map_vector({tile.width(), 0.0f});
        const Point side_y = m.map_vector({0.0f, tile.height()});
        // A tile is rendered at most twice the output's longer side (and kMaxTileSize): a tile
        // that large already covers the output four times over, and past it the cost grows
        // with the zoom instead of the output — a pattern under scale(2e9) rendered a 4096²
        // tile per use, seconds each on llvmpipe (found by robustness_tests). Only a single
        // tile zoomed past that size loses sharpness.
        const double cap = std::min(
            static_cast<double>(kMaxTileSize),
            std::max(256.0,
                     2.0 * static_cast<double>(std::max(options.width_px, options.height_px))));
        const auto side = [cap](Point v) {
            const double len = std::hypot(static_cast<double>(v.x), static_cast<double>(v.y));
            // ceil so the tile is never coarser than the output; 1 px at least.
            return static_cast<int>(std::clamp(std::ceil(len - 1e-3), 1.0, cap));
        };
        const int tw = side(side_x);
        const int th = side(side_y);
        Scene scene;
        scene.width = tile.width();
        scene.height = tile.height();
        scene.root.children.push_back(Node{*pattern->content});
        RenderOptions o = options;
        o.width_px = tw;
        o.height_px = th;
        o.background = Color::transparent();
        const double sx = tw / static_cast<double>(tile.width());
        const double sy = th / static_cast<double>(tile.height());
        o.view = Transform::scale(sx, sy) * Transform::translate(-tile.left, -tile.top);
        if (std::shared_ptr<const Pixmap> pixels = render(scene, o)) {
            entry.image.image = std::move(pixels);
            // Image pixels → pattern space → user space.
            entry.image.transform = pattern->transform * Transform::translate(tile.left, tile.top) *
                                    Transform::scale(1.0 / sx, 1.0 / sy);
            entry.image.extend = Extend::kRepeat;
            entry.image.filter = ImageFilter::kBilinear;
            // A tile that lands on the output pixel for pixel (tile → device exactly a
            // translation) is sampled nearest: sharp even at a fractional offset, where
            // bilinear would blur every edge, as resvg draws it (resvg suite: pattern/
            // with-x-and-y, patternUnits=objectBoundingBox). Anything else, even rotations
            // cancelling to within rounding (pattern/transform-and-patternTransform: a = 1 −
            // 1e-16), stays bilinear, as it does there and in Cairo.
            const Transform to_device = xf * entry.image.transform;
            if (to_device.a() == 1.0 && to_device.d() == 1.0 && to_device.b() == 0.0 &&
                to_device.c() == 0.0) {
                entry.image.filter = ImageFilter::kNearest;
            }
        }
    }
    tiles.tiles.push_back(std::move(entry));
}

// Walks the scene as the planner does (gl_plan.cpp: parent · group transform) so the tiles'
// keys are the planner's.
void walk_tiles(const Group& group, const Transform& parent, const RenderOptions& options,
                const TileRenderFn& render, PatternTiles& tiles) {
    const Transform xf = parent * group.transform;
    const auto visit_shape = [&](const Shape& shape) {
        const Paint* paints[2] = {shape.fill ? &shape.fill->paint : nullptr,
                                  shape.stroke ? &shape.stroke->paint : nullptr};
        for (const Paint* paint : paints) {
            const auto* p = paint != nullptr ? std::get_if<ScenePattern>(paint) : nullptr;
            if (p != nullptr) request_tile(*p, shape_bounds(shape), xf, options, render, tiles);
        }
    };
    for (const Node& node : group.children) {
        if (const auto* shape = std::get_if<Shape>(&node.item)) {
            visit_shape(*shape);
        } else if (const auto* child = std::get_if<Group>(&node.item)) {
            walk_tiles(*child, xf, options, render, tiles);
        } else if (const auto* run = std::get_if<TextRun>(&node.item)) {
            if (std::optional<Shape> outline = run->as_shape()) visit_shape(*outline);
        }
    }
    for (const Mask* mask : {group.clip.get(), group.mask.get()}) {
        if (mask != nullptr && mask->content != nullptr) {
            walk_tiles(*mask->content, xf, options, render, tiles);
        }
    }
}

void push(std::vector<float>& out, float x, float y = 0.0f, float z = 0.0f, float w = 0.0f) {
    out.insert(out.end(), {x, y, z, w});
}

void push_matrix(std::vector<float>& out, const Transform& m) {
    push(out, static_cast<float>(m.a()), static_cast<float>(m.c()), static_cast<float>(m.e()));
    push(out, static_cast<float>(m.b()), static_cast<float>(m.d()), static_cast<float>(m.f()));
}

enum Kind : int { kLinear = 1, kRadial = 2, kSweep = 3, kImage = 4, kHatch = 5, kStipple = 6 };

float f(double v) { return static_cast<float>(v); }
double d(float v) { return static_cast<double>(v); }

// A straight colour with its channels clamped to [0, 1] (NaN to 0), premultiplied: what
// fill/src/hatch.cpp paints with.
PremulColor premul_clamped(const Color& c) {
    const auto unit = [](float v) { return std::isnan(v) ? 0.0f : std::clamp(v, 0.0f, 1.0f); };
    return Color{unit(c.r), unit(c.g), unit(c.b), unit(c.a)}.premultiplied();
}

// A hatch family's three texels (gl_paint.h's layout).
struct HatchFamilyTexels {
    std::array<float, 4> phase;   // (gx, gy, u0, period)
    std::array<float, 4> extent;  // (half width, a, b, reach)
    std::array<float, 4> color;   // premultiplied
};

// The texels of hatch family `lines` for device → paint map `to_paint`, or nullopt when it
// draws nothing: fill/hatch.h's definition with every constant moved to device space. With
// s = n·p the line coordinate, s(q) = g·q + c for device points q (g = the transposed linear
// part of `to_paint` times n), so the stripes are parallel in device space with period
// spacing / |g| and half width (width / 2) / |g|.

std::optional<HatchFamilyTexels> hatch_family(const HatchLines& lines, const Transform& to_paint) {
    const double spacing = d(lines.spacing);
    const double width = d(lines.width);
    const double offset = d(lines.offset);
    const double angle = d(lines.angle_deg);
    if (!(spacing > 0.0) || !std::isfinite(spacing) || !(width > 0.0) || !std::isfinite(offset) ||
        !std::isfinite(angle)) {
        return std::nullopt;
    }
    // The lines' unit normal: their direction (cos θ, sin θ) turned by +90°. sin and cos are
    // not exact at quarter turns (cos 90° ≈ 6e-17); those are snapped so axis-aligned lines
    // project the pixel square exactly (b = 0), as the reference's do.
    const double rad = angle * (std::numbers::pi / 180.0);
    const auto snap = [](double v) { return std::abs(v) < 1e-12 ? 0.0 : v; };
    const double nx = snap(-std::sin(rad));
    const double ny = snap(std::cos(rad));
    const double gx = nx * to_paint.a() + ny * to_paint.b();
    const double gy = nx * to_paint.c() + ny * to_paint.d();
    const double c = nx * to_paint.e() + ny * to_paint.f();
    const double len = std::hypot(gx, gy);
    const double period = spacing / len;
    // A period past float range (the family's paint zoomed by ~1e30) is constant over any output:
    // not drawn rather than turned into inf arithmetic in the shader.
    if (!(len > 0.0) || !std::isfinite(len) || !(period < 1e30) || !std::isfinite(c)) {
        return std::nullopt;
    }
    // The phase in periods at the device origin, reduced in double: the shader adds only
    // g·q for on-screen q, so a far-away origin (translate(1e6)) costs it no precision.
    double u0 = (c - offset) / spacing;
    u0 -= std::floor(u0);
    if (!(u0 >= 0.0 && u0 < 1.0)) u0 = 0.0;  // |u0| past 2^53: every phase is a line's
    const double a = std::max(std::abs(gx), std::abs(gy)) / len;
    const double b = std::min(std::abs(gx), std::abs(gy)) / len;
    double half_width = 0.5 * width / len;
    // Stripes within reach (in periods) of a pixel centre can touch the pixel square.
    double reach = (0.5 * (a + b) + half_width) / period;
    if (width >= spacing) {
        // Solid (HatchLines): the mean branch, whose 2 · half width / period is then 1.
        half_width = 0.5 * static_cast<double>(f(period));
        reach = 2.0 * kHatchMaxStripes;
    }
    // Past ~2^20 periods the count test only needs to fail; float keeps that.
    reach = std::min(reach, 1048576.0);
    const PremulColor color = premul_clamped(lines.color);
    HatchFamilyTexels texels;
    texels.phase = {f(gx / spacing), f(gy / spacing), f(u0), f(period)};
    texels.extent = {f(half_width), f(a), f(b), f(reach)};
    texels.color = {color.r, color.g, color.b, color.a};
    return texels;
}

// Header, matrix, geometry (two texels), stops. Returns the record's address.
std::size_t write_gradient(PaintTable& table, int kind, const GradientCommon& common,
                           const Transform& to_paint, const std::array<float, 8>& geometry,
                           bool dither) {
    const std::vector<ColorStop> stops = normalize_stops(common.stops);
    std::vector<float>& t = table.texels;
    const std::size_t address = t.size() / 4;
    table.kinds |= 1u << (kPaintKindShift + kind - 1);
    if (stops.size() > 4) table.kinds |= kManyStopsBit;
    const bool straight = common.interpolation == ColorInterpolation::kStraight;
    // Flags: 1 dither, 2 straight stops (the shader premultiplies after interpolating).
    push(t, static_cast<float>(kind), static_cast<float>(common.spread),
         static_cast<float>(stops.size()), (dither ? 1.0f : 0.0f) + (straight ? 2.0f : 0.0f));
    push_matrix(t, to_paint);
    push(t, geometry[0], geometry[1], geometry[2], geometry[3]);
    push(t, geometry[4], geometry[5], geometry[6], geometry[7]);
    const std::size_t offset_texels = (stops.size() + 3) / 4;
    for (std::size_t k = 0; k < offset_texels * 4; ++k) {
        // Padding 2 lies past every spread t in [0, 1], so the shader's count stops there.
        t.push_back(k < stops.size() ? stops[k].offset : 2.0f);
    }
    for (const ColorStop& s : stops) {
        if (straight) {
            push(t, s.color.r, s.color.g, s.color.b, s.color.a);
            continue;
        }
        const PremulColor c = s.color.premultiplied();
        push(t, c.r, c.g, c.b, c.a);
    }
    return address;
}

// Box-filters `src` down by an integer factor so no side exceeds `max_size` (`src` itself
// when none does).
std::shared_ptr<const Pixmap> fit_texture(const std::shared_ptr<const Pixmap>& src, int max_size) {
    const int side = std::max(src->width(), src->height());
    if (side <= max_size) return src;
    const int k = (side + max_size - 1) / max_size;
    const int w = std::max(1, src->width() / k);
    const int h = std::max(1, src->height() / k);
    auto out = std::make_shared<Pixmap>(w, h);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            int sum[4] = {0, 0, 0, 0};
            for (int j = 0; j < k; ++j) {
                for (int i = 0; i < k; ++i) {
                    const Rgba8 p = src->at(x * k + i, y * k + j);
                    sum[0] += p.r;
                    sum[1] += p.g;
                    sum[2] += p.b;
                    sum[3] += p.a;
                }
            }
            const int n = k * k;
            const auto avg = [&](int v) { return static_cast<std::uint8_t>((v + n / 2) / n); };
            out->at(x, y) = Rgba8{avg(sum[0]), avg(sum[1]), avg(sum[2]), avg(sum[3])};
        }
    }
    return out;
}

struct Writer {
    PaintTable& table;
    float opacity;
    const Transform& xf;
    const RenderOptions& options;
    PaintRef& out;

    // user → device is xf; the record maps device → paint space.
    std::optional<Transform> to_paint(const Transform& paint_to_user) const {
        std::optional<Transform> inv = (xf * paint_to_user).inverted();
        if (!inv || !inv->is_finite()) return std::nullopt;
        return inv;
    }

    AddPaint painted(std::size_t address, float alpha) {
        if (!(alpha > 0.0f)) return AddPaint::kNothing;
        out.color = PremulColor{static_cast<float>(address), 0.0f, 0.0f, std::min(alpha, 1.0f)};
        out.painted = true;
        return AddPaint::kOk;
    }

    AddPaint operator()(const SolidPaint& p) {
        out.color = p.color.with_opacity(opacity).premultiplied();
        out.painted = false;
        return out.color.a > 0.0f ? AddPaint::kOk : AddPaint::kNothing;
    }

    AddPaint operator()(const LinearGradient& g) {
        const auto m = to_paint(g.common.transform);
        if (!m) return AddPaint::kNothing;
        const double dx = d(g.end.x) - d(g.start.x);
        const double dy = d(g.end.y) - d(g.start.y);
        const double len2 = dx * dx + dy * dy;
        if (!(len2 > 0.0)) return AddPaint::kNothing;  // resolve made it solid already
        // t = ((p − start) · d) / |d|², as gradient_t.
        const double gx = dx / len2, gy = dy / len2;
        const double g0 = -(d(g.start.x) * gx + d(g.start.y) * gy);
        const std::size_t a =
            write_gradient(table, kLinear, g.common, *m, {f(gx), f(gy), f(g0), 0, 0, 0, 0, 0},
                           options.dither_gradients);
        return painted(a, opacity);
    }

    AddPaint operator()(const RadialGradient& g) {
        auto m = to_paint(g.common.transform);
        if (!m) return AddPaint::kNothing;
        // gradient_t's quadratic, with every length divided by the largest one so its terms
        // are O(1) in float (t does not change with a common scale).
        const double cdx = d(g.center.x) - d(g.focal.x);
        const double cdy = d(g.center.y) - d(g.focal.y);
        const double dr = d(g.radius) - d(g.focal_radius);
        const double size =
            std::max({static_cast<double>(g.radius), static_cast<double>(g.focal_radius),
                      std::hypot(cdx, cdy), 1e-30});
        const double s = 1.0 / size;
        *m = Transform::scale(s, s) * *m;
        const double a = (cdx * cdx + cdy * cdy - dr * dr) * s * s;
        const double scale = (cdx * cdx + cdy * cdy + dr * dr) * s * s;
        const bool linear_case = std::abs(a) <= 1e-12 * scale;
        const std::size_t addr =
            write_gradient(table, kRadial, g.common, *m,
                           {f(d(g.focal.x) * s), f(d(g.focal.y) * s), f(d(g.focal_radius) * s),
                            f(dr * s), f(cdx * s), f(cdy * s), f(a), linear_case ? 1.0f : 0.0f},
                           options.dither_gradients);
        return painted(addr, opacity);
    }

    AddPaint operator()(const SweepGradient& g) {
        const auto m = to_paint(g.common.transform);
        if (!m) return AddPaint::kNothing;
        const double span = d(g.end_angle_deg) - d(g.start_angle_deg);
        if (!(span > 0.0)) return AddPaint::kNothing;  // resolve made it solid already
        const std::size_t a =
            write_gradient(table, kSweep, g.common, *m,
                           {g.center.x, g.center.y, g.start_angle_deg, f(1.0 / span), 0, 0, 0, 0},
                           options.dither_gradients);
        return painted(a, opacity);
    }

    // The image as it goes into a texture: too large ones downscaled once a frame.
    std::shared_ptr<const Pixmap> fitted(const std::shared_ptr<const Pixmap>& image) const {
        if (std::max(image->width(), image->height()) <= kMaxImageSide) return image;
        for (const auto& [original, copy] : table.fitted) {
            if (original == image) return copy;
        }
        table.fitted.emplace_back(image, fit_texture(image, kMaxImageSide));
        return table.fitted.back().second;
    }

    AddPaint operator()(const ImagePaint& p) {
        if (p.image == nullptr || p.image->empty()) return AddPaint::kNothing;
        const std::shared_ptr<const Pixmap> image = fitted(p.image);
        // Image pixels → the (possibly downscaled) texture's pixels.
        const Transform texture_to_image =
            Transform::scale(static_cast<double>(p.image->width()) / image->width(),
                             static_cast<double>(p.image->height()) / image->height());
        const auto m = to_paint(p.transform * texture_to_image);
        if (!m) return AddPaint::kNothing;
        // A slot holding this image already, else a free one the array's budget allows.
        int slot = -1;
        for (int s = 0; s < kImageSlots && slot < 0; ++s) {
            if (table.images[static_cast<std::size_t>(s)] == image) slot = s;
        }
        if (slot < 0) {
            int w = image->width(), h = image->height(), layers = 1, free_slot = -1;
            for (int s = 0; s < kImageSlots; ++s) {
                const auto& held = table.images[static_cast<std::size_t>(s)];
                if (held == nullptr) {
                    if (free_slot < 0) free_slot = s;
                    continue;
                }
                w = std::max(w, held->width());
                h = std::max(h, held->height());
                layers = std::max(layers, s + 1);
            }
            if (free_slot < 0) return AddPaint::kSlotsFull;
            layers = std::max(layers, free_slot + 1);
            const std::size_t bytes = std::size_t{4} * static_cast<std::size_t>(w) *
                                      static_cast<std::size_t>(h) *
                                      static_cast<std::size_t>(layers);
            if (layers > 1 && bytes > kImageArrayBudget) return AddPaint::kSlotsFull;
            slot = free_slot;
        }
        table.images[static_cast<std::size_t>(slot)] = image;
        table.open_slots |= 1u << slot;
        table.kinds |= kImageBit;
        // Texels per device pixel: the longer column of device → texture.
        const double texels = std::max(std::hypot(m->a(), m->b()), std::hypot(m->c(), m->d()));
        const double top = std::floor(std::log2(std::max(image->width(), image->height())));
        float lod = 0.0f;
        if (p.filter == ImageFilter::kSmooth && texels > 1.0) {
            lod = static_cast<float>(std::min(std::log2(texels), top));
            table.mip_slots |= 1u << slot;
            table.kinds |= kSmoothImageBit;
        }
        std::vector<float>& t = table.texels;
        const std::size_t address = t.size() / 4;
        push(t, static_cast<float>(kImage), static_cast<float>(p.extend),
             static_cast<float>(p.filter), 0.0f);
        push_matrix(t, *m);
        push(t, static_cast<float>(slot), lod, static_cast<float>(top));
        push(t, static_cast<float>(image->width()), static_cast<float>(image->height()));
        return painted(address, opacity * std::clamp(p.opacity, 0.0f, 1.0f));
    }

    AddPaint operator()(const ScenePattern&) {
        // Patterns arrive here as their tiles' ImagePaint (add_paint).
        return AddPaint::kNothing;
    }

    AddPaint operator()(const HatchPaint& p) {
        const auto m = to_paint(p.transform);
        if (!m) return AddPaint::kNothing;
        std::vector<HatchFamilyTexels> families;
        const std::size_t given = std::min(p.families.size(), kMaxHatchFamilies);
        for (std::size_t k = 0; k < given; ++k) {
            if (auto texels = hatch_family(p.families[k], *m)) families.push_back(*texels);
        }
        const PremulColor background = premul_clamped(p.background);
        if (families.empty() && !(background.a > 0.0f)) return AddPaint::kNothing;
        const std::size_t count = families.size();
        // Two slots at least, as the vertex shader copies both: a missing family's colour 0
        // adds nothing (its geometry meets one stripe of width 0).
        while (families.size() < 2) {
            families.push_back({{0, 0, 0, 1}, {0, 1, 0, 0}, {0, 0, 0, 0}});
        }
        std::vector<float>& t = table.texels;
        const std::size_t address = t.size() / 4;
        table.kinds |= kHatchBit;
        push(t, static_cast<float>(kHatch), 0.0f, static_cast<float>(count), 0.0f);
        push(t, background.r, background.g, background.b, background.a);
        for (const HatchFamilyTexels& family : families) {
            for (const auto* texel : {&family.phase, &family.extent, &family.color}) {
                t.insert(t.end(), texel->begin(), texel->end());
            }
        }
        return painted(address, opacity);
    }

    AddPaint operator()(const StipplePaint& p) {
        auto m = to_paint(p.transform);
        if (!m) return AddPaint::kNothing;
        // The mask repeats every 32 cells, so the translation is taken mod 32 in double: paint
        // coordinates stay O(32 + device size × scale) and keep their cell in float at any
        // offset (translate(1e6) would leave 1/16 of a cell of float precision).
        const auto mod32 = [](double v) { return v - 32.0 * std::floor(v / 32.0); };
        *m = Transform(m->a(), m->b(), m->c(), m->d(), mod32(m->e()), mod32(m->f()));
        std::vector<float>& t = table.texels;
        const std::size_t address = t.size() / 4;
        table.kinds |= kStippleBit;
        push(t, static_cast<float>(kStipple));
        push_matrix(t, *m);
        const PremulColor color = premul_clamped(p.color);
        const PremulColor background = premul_clamped(p.background);
        push(t, color.r, color.g, color.b, color.a);
        push(t, background.r, background.g, background.b, background.a);
        // 16 bits a channel: integers below 2^24 are exact in float.
        for (std::size_t r = 0; r < p.rows.size(); ++r) {
            t.push_back(static_cast<float>(p.rows[r] >> 16));
            t.push_back(static_cast<float>(p.rows[r] & 0xFFFFu));
        }
        return painted(address, opacity);
    }
};

}  // namespace

void render_pattern_tiles(const Scene& scene, const RenderOptions& options,
                          const TileRenderFn& render, PatternTiles& tiles) {
    walk_tiles(scene.root, options.view, options, render, tiles);
}

AddPaint add_paint(PaintTable& table, const Paint& paint, float opacity, const Transform& xf,
                   const Rect& bounds, const RenderOptions& options, const PatternTiles* tiles,
                   PaintRef& out) {
    opacity = std::clamp(opacity, 0.0f, 1.0f);
    if (!(opacity > 0.0f)) return AddPaint::kNothing;
    Writer writer{table, opacity, xf, options, out};
    if (const auto* solid = std::get_if<SolidPaint>(&paint)) return writer(*solid);
    if (const auto* pattern = std::get_if<ScenePattern>(&paint)) {
        // The tile render_pattern_tiles made for this pattern, shape and scale.
        const PatternTile* tile =
            tiles != nullptr ? find_tile(*tiles, *pattern, bounds, xf) : nullptr;
        if (tile == nullptr || tile->image.image == nullptr) return AddPaint::kNothing;
        return writer(tile->image);
    }
    const std::optional<Paint> resolved = resolve_paint_units(paint, bounds);
    if (!resolved) return AddPaint::kNothing;
    return std::visit(writer, *resolved);
}

void PaintTextures::begin_frame() {
    uploaded_ = 0;
    // The array is kept: a next frame with the same images (the same pointers, held here)
    // binds it again without an upload.
}

void PaintTextures::release() {
    table_texture_.reset();
    array_texture_.reset();
    table_rows_ = 0;
    uploaded_ = 0;
    array_images_ = {};
    array_mipmapped_ = false;
}

Status PaintTextures::bind(const Api& api, const PaintTable& table, int max_size) {
    Status s = upload_and_bind(api, table, max_size);
    // Leave the scratch unit active (gl_objects.h), so a texture bound later without choosing a
    // unit cannot replace the paint table or the images.
    api.ActiveTexture(kScratchUnit);
    return s;
}

Status PaintTextures::upload_and_bind(const Api& api, const PaintTable& table, int max_size) {
    const std::size_t texels = table.texels.size() / 4;
    const auto width = static_cast<std::size_t>(kPaintTableWidth);
    const auto rows = static_cast<int>((texels + width - 1) / width);
    api.ActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + kPaintTableUnit));
    if (rows > table_rows_) {
        if (rows > max_size) {
            return make_error(ErrorCode::kLimit, "paint table exceeds the GL texture size");
        }
        // Doubling, so a frame reallocates a few times at most; a new texture starts empty,
        // so everything is uploaded again.
        const int capacity = std::min(std::max({rows, 2 * table_rows_, 16}), max_size);
        table_texture_ =
            make_texture(api, kPaintTableWidth, capacity, GL_RGBA32F, GL_RGBA, GL_FLOAT);
        api.ActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + kPaintTableUnit));
        table_rows_ = capacity;
        uploaded_ = 0;
    }
    api.BindTexture(GL_TEXTURE_2D, table_texture_.id());
    if (texels > uploaded_) {
        // From the start of the row holding the first new texel: whole rows, then the rest.
        const std::size_t first_row = uploaded_ / width;
        const std::size_t full_rows = texels / width;
        const float* data = table.texels.data();
        if (full_rows > first_row) {
            api.TexSubImage2D(GL_TEXTURE_2D, 0, 0, static_cast<GLint>(first_row), kPaintTableWidth,
                              static_cast<GLsizei>(full_rows - first_row), GL_RGBA, GL_FLOAT,
                              data + first_row * width * 4);
        }
        if (const std::size_t rest = texels - full_rows * width; rest > 0) {
            api.TexSubImage2D(GL_TEXTURE_2D, 0, 0, static_cast<GLint>(full_rows),
                              static_cast<GLsizei>(rest), 1, GL_RGBA, GL_FLOAT,
                              data + full_rows * width * 4);
        }
        uploaded_ = texels;
    }
    api.ActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + kImageUnit));
    int layers = 0, w = 1, h = 1;
    bool same = true;
    for (int s = 0; s < kImageSlots; ++s) {
        const auto& image = table.images[static_cast<std::size_t>(s)];
        // Layers another chunk left in the array may stay: this chunk's records never name them.
        if (image != nullptr && image != array_images_[static_cast<std::size_t>(s)]) same = false;
        if (image == nullptr) continue;
        layers = s + 1;
        w = std::max(w, image->width());
        h = std::max(h, image->height());
    }
    const bool need_mips = table.mip_slots != 0;
    if (layers == 0) return Ok{};
    if (same && array_texture_.id() != 0 && (array_mipmapped_ || !need_mips)) {
        api.BindTexture(GL_TEXTURE_2D_ARRAY, array_texture_.id());
        return Ok{};
    }
    if (w > max_size || h > max_size) {
        return make_error(ErrorCode::kLimit, "image exceeds the GL texture size");
    }
    // A new array (the last one may still be read by queued draws): each slot's image at its
    // layer's top-left corner; the rest zero, as mip levels average it in at the image edges.
    GLuint id = 0;
    api.GenTextures(1, &id);
    array_texture_ = Object(&api, Object::Kind::kTexture, id);
    api.BindTexture(GL_TEXTURE_2D_ARRAY, id);
    api.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER,
                      need_mips ? GL_NEAREST_MIPMAP_NEAREST : GL_NEAREST);
    api.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    const std::vector<std::uint8_t> zeros(need_mips ? std::size_t{4} * static_cast<std::size_t>(w) *
                                                          static_cast<std::size_t>(h) *
                                                          static_cast<std::size_t>(layers)
                                                    : 0);
    api.TexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_RGBA8, w, h, layers, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                   need_mips ? zeros.data() : nullptr);
    api.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
    for (int s = 0; s < layers; ++s) {
        const auto& image = table.images[static_cast<std::size_t>(s)];
        array_images_[static_cast<std::size_t>(s)] = image;
        if (image == nullptr) continue;
        api.TexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, 0, 0, s, image->width(), image->height(), 1,
                          GL_RGBA, GL_UNSIGNED_BYTE, image->data());
    }
    for (int s = layers; s < kImageSlots; ++s) array_images_[static_cast<std::size_t>(s)].reset();
    if (need_mips) api.GenerateMipmap(GL_TEXTURE_2D_ARRAY);
    array_mipmapped_ = need_mips;
    return Ok{};
}

void set_paint_samplers(const Api& api, GLuint program) {
    // Samplers a shader without paint modes lacks have location −1, which GL ignores.
    api.Uniform1i(api.GetUniformLocation(program, "u_paint"), kPaintTableUnit);
    api.Uniform1i(api.GetUniformLocation(program, "u_images"), kImageUnit);
}

}  // namespace vellum::gl
