// The planner (docs/architecture.md §3, with the changes the measurements asked for):
// - Every fill and stroke is flattened to device space (strokes via stroke_to_path, filled
//   nonzero so translucent strokes blend once).
// - Stencil modes (msaa, none): one triangle fan per contour into the stencil, then the
//   bounding rectangle as cover. Paths whose rectangles do not overlap share a batch (one
//   stencil draw per rule, one cover draw); a path's batch is 1 + the highest batch of earlier
//   paths it overlaps, tracked on a coarse grid, so painter's order holds.
// - Analytic: a single triangle draws straight with its exact coverage (no mask). Other paths
//   get a float mask of ∫ winding per pixel, then a cover applying the fill rule. The mask is
//   either rasterised on the GPU (each fan triangle's conservative footprint adds the exact
//   area of triangle ∩ pixel, batched like the stencil) or accumulated on the CPU into a shelf-
//   packed atlas (accumulate_coverage), which needs no batches at all: the default on llvmpipe,
//   where it measured several times faster (bench/render_bench.cpp), and the fallback
//   anywhere for fans that would cover their rectangle many times over (long chords).
#include "gl_plan.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "vellum/scene/group_transform.h"
#include "vellum/text/outline.h"
#include "vellum/vector/flatten.h"
#include "vellum/vector/stroke.h"

namespace vellum::gl {
namespace {

// An integer pixel rectangle [x0, x1) × [y0, y1).
struct PixelRect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    bool empty() const { return x1 <= x0 || y1 <= y0; }
    // The smallest rectangle holding both (either may be empty).
    PixelRect joined(const PixelRect& o) const {
        if (empty()) return o;
        if (o.empty()) return *this;
        return {std::min(x0, o.x0), std::min(y0, o.y0), std::max(x1, o.x1), std::max(y1, o.y1)};
    }
};

// The pixels a path can touch: its bounds plus one pixel of AA fringe (a partly covered pixel
// is at most one pixel outside the bounds after flooring), clipped to the target.
PixelRect pixel_rect(const Rect& bounds, int width, int height) {
    if (bounds.is_empty()) return {};
    const auto clampi = [](float v, int hi) {
        return static_cast<int>(std::clamp(v, 0.0f, static_cast<float>(hi)));
    };
    PixelRect r;
    r.x0 = clampi(std::floor(bounds.left) - 1.0f, width);
    r.y0 = clampi(std::floor(bounds.top) - 1.0f, height);
    r.x1 = clampi(std::ceil(bounds.right) + 1.0f, width);
    r.y1 = clampi(std::ceil(bounds.bottom) + 1.0f, height);
    return r;
}

// A coarse grid of "highest batch touching this cell", so a path's batch is found in
// O(cells it covers) instead of O(earlier paths). Cells make overlap conservative: two paths in
// one cell count as overlapping, which costs a batch at worst and never breaks painter's order.
class BatchGrid {
  public:
    BatchGrid(int width, int height) {
        // 16 px cells, coarser for huge targets so the grid stays ≤ 256 × 256.
        cell_ = std::max(16, (std::max(width, height) + 255) / 256);
        cols_ = (width + cell_ - 1) / cell_;
        rows_ = (height + cell_ - 1) / cell_;
        any_.assign(static_cast<std::size_t>(cols_ * rows_), 0);
        mask_.assign(any_.size(), 0);
    }

    void reset() {
        std::fill(any_.begin(), any_.end(), 0);
        std::fill(mask_.begin(), mask_.end(), 0);
    }

    // Highest batch over r's cells in the "any path" and "mask path" layers.
    std::pair<int, int> max_over(const PixelRect& r) const {
        int any = 0;
        int mask = 0;
        for_cells(r, [&](std::size_t i) {
            any = std::max(any, any_[i]);
            mask = std::max(mask, mask_[i]);
        });
        return {any, mask};
    }

    void mark(const PixelRect& r, int batch, bool uses_mask) {
        for_cells(r, [&](std::size_t i) {
            any_[i] = std::max(any_[i], batch);
            if (uses_mask) mask_[i] = std::max(mask_[i], batch);
        });
    }

  private:
    template <typename F>
    void for_cells(const PixelRect& r, F&& f) const {
        const int cx0 = r.x0 / cell_;
        const int cy0 = r.y0 / cell_;
        const int cx1 = (r.x1 - 1) / cell_;
        const int cy1 = (r.y1 - 1) / cell_;
        for (int cy = cy0; cy <= cy1; ++cy) {
            for (int cx = cx0; cx <= cx1; ++cx) f(static_cast<std::size_t>(cy * cols_ + cx));
        }
    }

    int cell_ = 16, cols_ = 0, rows_ = 0;
    std::vector<int> any_;
    std::vector<int> mask_;
};

// Geometry of one batch while it is being collected; concatenated into Plan::vertices when the
// segment (the run of paths between layer boundaries) ends.
// An upper bound on |winding| anywhere: a closed polygon of n edges winds at most n/2 times
// around a point (a ray meets each edge once and crossings alternate), so sum that over the
// contours whose bboxes cover each cell of a 16 × 16 grid over the path.
int winding_bound(const FlatPath& flat) {
    constexpr int kCells = 16;
    const Rect b = flat.bounds;
    const float cw = std::max(b.width(), 1e-3f) / kCells;
    const float ch = std::max(b.height(), 1e-3f) / kCells;
    int cells[kCells * kCells] = {};
    int total = 0;
    for (const Contour& c : flat.contours) {
        const int n = static_cast<int>(c.end - c.begin);
        if (n < 3) continue;
        const int bound = n / 2;
        total += bound;
        Rect box;
        for (std::uint32_t i = c.begin; i < c.end; ++i) box = box.joined(flat.points[i]);
        const auto cell = [](float v, float origin, float size) {
            return std::clamp(static_cast<int>((v - origin) / size), 0, kCells - 1);
        };
        const int cx0 = cell(box.left, b.left, cw), cx1 = cell(box.right, b.left, cw);
        const int cy0 = cell(box.top, b.top, ch), cy1 = cell(box.bottom, b.top, ch);
        for (int y = cy0; y <= cy1; ++y) {
            for (int x = cx0; x <= cx1; ++x) cells[y * kCells + x] += bound;
        }
    }
    if (total <= kMaxStencilWinding) return total;
    return *std::max_element(std::begin(cells), std::end(cells));
}

// Clips every contour of `flat` to `guard` (Sutherland–Hodgman, one rectangle side at a
// time; clipping a closed polygon to a convex region keeps the winding number of every point
// inside it, so fills inside the guard are unchanged). Runs of points on one side collapse to
// their ends. This bounds the work for absurd geometry — a circle under scale(1e30) flattens
// to 262,144 segments, each spanning the whole target, and its convex fan took minutes on
// llvmpipe — so the planner only calls it for paths reaching far past the target.
void clip_to_guard(FlatPath& flat, const Rect& guard, std::vector<Point>& scratch_a,
                   std::vector<Point>& scratch_b) {
    std::vector<Point> points;
    std::vector<Contour> contours;
    Rect bounds = Rect::empty();
    for (const Contour& c : flat.contours) {
        if (c.end - c.begin < 3) continue;  // Fills skip these too (accumulate_rows).
        std::vector<Point>* in = &scratch_a;
        std::vector<Point>* out = &scratch_b;
        in->assign(flat.points.begin() + c.begin, flat.points.begin() + c.end);
        for (int side = 0; side < 4 && in->size() >= 3; ++side) {
            // side 0..3: x ≥ left, x ≤ right, y ≥ top, y ≤ bottom.
            const bool vertical = side < 2;
            const double edge = side == 0   ? guard.left
                                : side == 1 ? guard.right
                                : side == 2 ? guard.top
                                            : guard.bottom;
            const double dir = side % 2 == 0 ? 1.0 : -1.0;
            const auto inside = [&](Point p) {
                return dir * ((vertical ? static_cast<double>(p.x) : static_cast<double>(p.y)) -
                              edge) >=
                       0.0;
            };
            out->clear();
            for (std::size_t i = 0; i < in->size(); ++i) {
                const Point p = (*in)[i];
                const Point q = (*in)[(i + 1) % in->size()];
                const bool pin = inside(p);
                if (pin) out->push_back(p);
                if (pin != inside(q)) {
                    // In double: the endpoints may be 1e31 apart.
                    const double pa = vertical ? p.x : p.y, qa = vertical ? q.x : q.y;
                    const double pb = vertical ? p.y : p.x, qb = vertical ? q.y : q.x;
                    const double t = (edge - pa) / (qa - pa);
                    const auto b = static_cast<float>(pb + (qb - pb) * t);
                    const auto e = static_cast<float>(edge);
                    out->push_back(vertical ? Point{e, b} : Point{b, e});
                }
            }
            std::swap(in, out);
        }
        if (in->size() < 3) continue;
        // Drop points whose neighbours lie on the same guard side as they do.
        const auto on_same_side = [&](Point a, Point b, Point d) {
            return (a.x == b.x && b.x == d.x && (b.x == guard.left || b.x == guard.right)) ||
                   (a.y == b.y && b.y == d.y && (b.y == guard.top || b.y == guard.bottom));
        };
        const std::size_t n = in->size();
        Contour kept{static_cast<std::uint32_t>(points.size()), 0, true};
        for (std::size_t i = 0; i < n; ++i) {
            const Point prev = (*in)[(i + n - 1) % n];
            const Point cur = (*in)[i];
            const Point next = (*in)[(i + 1) % n];
            if (on_same_side(prev, cur, next)) continue;
            points.push_back(cur);
            bounds = bounds.joined(cur);
        }
        kept.end = static_cast<std::uint32_t>(points.size());
        if (kept.end - kept.begin >= 3) {
            contours.push_back(kept);
        } else {
            points.resize(kept.begin);
        }
    }
    flat.points.swap(points);
    flat.contours.swap(contours);
    flat.bounds = bounds;
}

// Grows `r` to multiples of 4 px on both axes (clamped to the target): llvmpipe shades 4 × 4
// pixel blocks, and a rectangle on that grid fills whole blocks (its fast path).
void align_text_rect(PixelRect& r, int width, int height) {
    r.x0 &= ~3;
    r.y0 &= ~3;
    r.x1 = std::min(width, (r.x1 + 3) & ~3);
    r.y1 = std::min(height, (r.y1 + 3) & ~3);
}

// The open strip of atlas text on software GL (Builder::add_atlas_text_cpu): full target
// width, device rows [y0, y0 + rows) at atlas (ax, ay), holding the composed coverage of
// consecutive runs of one colour. Runs of one opaque colour union into it (a + b − ab): for
// source-over of one colour P, drawing coverage a then b leaves d(1 − a)(1 − b) +
// P(1 − (1 − a)(1 − b)), the same as one draw of the union, so overlapping line boxes are
// shaded once. A translucent colour's runs keep a strip each (the union would need α·ab).
struct TextStrip {
    // Bands of device rows that the covering spans follow (llvmpipe shades 16 × 16 blocks):
    // 16 beat 4 and 32 in text_bench (ratio 0.45–0.51 vs 0.40–0.41 and 0.46–0.48).
    static constexpr int kRows = 16;
    // Rows of an opaque colour's strip: about 20 lines of 14 px text, which then share it.
    static constexpr int kStripRows = 256;
    bool open = false;
    PremulColor color;
    int ax = 0, ay = 0;
    int y0 = 0, rows = 0;
    int zeroed = 0;  // rows [0, zeroed) of the strip are zeroed
    int band_y = 0, bands = 0, blocks = 0;
    PixelRect bounds;  // the joined runs' rectangles: the cover's batch and grid cells
};

struct Builder {
    const RenderOptions& options;
    Plan& plan;
    const PlanConfig& config;
    const SegmentSink& sink;
    BatchGrid grid;
    std::vector<BatchBuild>& batches;  // batches[k - 1] is batch k of the open segment
    std::size_t used = 0;              // batches in use (the rest is spare capacity)
    int page = -1;                     // the open segment's atlas page, if any
    bool glyph_quads = false;          // the open segment has kGlyph quads (gl_text.h)
    int shelf_x = 0, shelf_y = 0, shelf_h = 0;
    TextStrip strip;                    // the open strip of atlas text (add_atlas_text_cpu)
    FlatPath& flat;                     // reused between paths
    std::vector<Point> clip_a, clip_b;  // clip_to_guard's scratch
    int depth = 0;
    // Per layer depth, the pixels drawn into that layer so far (every draw goes through mark):
    // a layer's composite, and a mask applied to it, cover only these, not the whole target.
    std::vector<PixelRect> content{PixelRect{}};
    SourcePos at;  // the current node's position, or its nearest enclosing known one

    Builder(const RenderOptions& o, Plan& p, const PlanConfig& c, const SegmentSink& s)
        : options(o),
          plan(p),
          config(c),
          sink(s),
          grid(o.width_px, o.height_px),
          batches(p.scratch),
          flat(p.scratch_flat) {}

    // Records that `r` is drawn in batch `index` (the grid) and into the open layer.
    void mark(const PixelRect& r, int index, bool uses_mask) {
        grid.mark(r, index, uses_mask);
        PixelRect& c = content[static_cast<std::size_t>(depth)];
        c = c.joined(r);
    }

    // Opens a layer one deeper, empty.
    void push_layer() {
        plan.steps.push_back(Step{Step::Kind::kPushLayer, {}, {}});
        ++depth;
        plan.max_layer_depth = std::max(plan.max_layer_depth, depth);
        content.resize(static_cast<std::size_t>(depth) + 1);
        content[static_cast<std::size_t>(depth)] = PixelRect{};
    }

    bool analytic() const { return options.antialias == Antialias::kAnalytic; }

    BatchBuild& batch(int index) {
        const auto n = static_cast<std::size_t>(index);
        if (n > batches.size()) batches.resize(n);
        while (used < n) batches[used++].clear();
        return batches[n - 1];
    }

    Range append(std::vector<Vertex>& v) {
        Range r{static_cast<std::uint32_t>(plan.vertices.size()),
                static_cast<std::uint32_t>(v.size())};
        if (plan.vertices.empty() && v.size() > plan.vertices.capacity()) {
            // The frame's first (often only) range: take the buffer instead of copying it
            // (megabytes for 2,000 banded covers); the scratch keeps the old one's capacity.
            plan.vertices.swap(v);
            v.clear();
            return r;
        }
        plan.vertices.insert(plan.vertices.end(), v.begin(), v.end());
        return r;
    }

    void flush_segment() {
        close_strip();  // its covers belong to this segment's batches
        const std::size_t first_new = plan.vertices.size();
        // The glyphs this segment's quads read, written before its first batch (gl_text.h).
        int glyph_upload = -1;
        if (plan.glyphs != nullptr && used > 0 && glyph_quads) {
            if (std::optional<GlyphUpload> up = plan.glyphs->take_upload()) {
                plan.glyph_uploads.push_back(std::move(*up));
                glyph_upload = static_cast<int>(plan.glyph_uploads.size()) - 1;
            }
        }
        // One reservation for the whole segment: growing by doubling would copy (and fault
        // in) the frame's vertices several times over on a first frame.
        std::size_t total = plan.vertices.size();
        for (std::size_t k = 0; k < used; ++k) {
            const BatchBuild& b = batches[k];
            total += b.mask_clear.size() + b.mask_area.size() + b.stencil[0].size() +
                     b.stencil[1].size() + b.cover_stencil.size() + b.cover.size();
        }
        // (Unless the first range alone is most of it: append then takes its buffer.)
        std::size_t biggest = 0;
        for (std::size_t k = 0; k < used; ++k) biggest = std::max(biggest, batches[k].cover.size());
        const bool take_first = plan.vertices.empty() && 2 * biggest > total;
        if (total > plan.vertices.capacity() && !take_first) {
            plan.vertices.reserve(std::max(total, 2 * plan.vertices.capacity()));
        }
        for (std::size_t k = 0; k < used; ++k) {
            BatchBuild& b = batches[k];
            Step step;
            step.kind = Step::Kind::kBatch;
            step.batch.mask_clear = append(b.mask_clear);
            step.batch.mask_area = append(b.mask_area);
            step.batch.stencil[0] = append(b.stencil[0]);
            step.batch.stencil[1] = append(b.stencil[1]);
            step.batch.cover_stencil = append(b.cover_stencil);
            step.batch.cover = append(b.cover);
            if (k == 0 && page >= 0) step.batch.atlas_page = page;
            if (k == 0) step.batch.glyph_upload = glyph_upload;
            if (!step.batch.mask_area.empty()) plan.uses_mask = true;
            plan.steps.push_back(step);
        }
        used = 0;
        grid.reset();
        if (page >= 0) {
            AtlasPage& p = plan.pages[static_cast<std::size_t>(page)];
            p.height = shelf_y + shelf_h;
            plan.atlas_width = std::max(plan.atlas_width, p.width);
            plan.atlas_height = std::max(plan.atlas_height, p.height);
        }
        page = -1;
        glyph_quads = false;
        // A pass over the new vertices: cheap next to writing them, and it cannot miss a mode.
        std::uint32_t modes = plan.modes;
        for (std::size_t i = first_new; i < plan.vertices.size(); ++i) {
            modes |= 1u << static_cast<unsigned>(plan.vertices[i].mode);
        }
        // With the paint kinds the records use (gl_paint.h), which specialise the shader.
        plan.modes = modes | plan.paints.kinds;
        if (sink && !plan.steps.empty()) {
            sink(plan);
            plan.vertices.clear();
            plan.steps.clear();
            plan.pages.clear();
            plan.glyph_uploads.clear();
            plan.atlas_width = plan.atlas_height = 0;
            plan.modes = 0;
            plan.paints.end_chunk();
        }
    }

    // Vertices collected in the open segment's batches.
    std::size_t segment_vertices() const {
        std::size_t n = 0;
        for (std::size_t k = 0; k < used; ++k) {
            const BatchBuild& b = batches[k];
            n += b.mask_clear.size() + b.mask_area.size() + b.stencil[0].size() +
                 b.stencil[1].size() + b.cover_stencil.size() + b.cover.size();
        }
        return n;
    }

    // Places a w × h rectangle in the open segment's atlas page (shelf packing), or returns
    // false when the page is full (the caller ends the segment) or the rectangle too large.
    bool atlas_alloc(int w, int h, int& ax, int& ay) {
        const int page_w = std::max(kAtlasMinWidth, options.width_px);
        int page_h = static_cast<int>(kAtlasPageTexels / static_cast<std::size_t>(page_w));
        if (sink) page_h = std::min(page_h, kSinkAtlasRows);
        if (w > page_w || h > page_h) return false;
        if (page < 0) {
            plan.pages.push_back(AtlasPage{page_w, 0});
            page = static_cast<int>(plan.pages.size()) - 1;
            shelf_x = shelf_y = shelf_h = 0;
            // Default-initialised (not zeroed): untouched rows stay virtual memory.
            if (plan.atlas_buffers.size() < plan.pages.size()) {
                plan.atlas_buffers.emplace_back(new std::uint8_t[kAtlasPageTexels]);
            }
        }
        if (shelf_x + w > page_w) {
            shelf_y += shelf_h;
            shelf_x = 0;
            shelf_h = 0;
        }
        if (shelf_y + h > page_h) return false;
        ax = shelf_x;
        ay = shelf_y;
        shelf_x += w;
        shelf_h = std::max(shelf_h, h);
        return true;
    }

    static Vertex vertex(Point p, Mode mode, const PremulColor& c) {
        Vertex v;
        v.x = p.x;
        v.y = p.y;
        v.r = c.r;
        v.g = c.g;
        v.b = c.b;
        v.a = c.a;
        v.mode = static_cast<float>(mode);
        return v;
    }

    static void quad(std::vector<Vertex>& out, const PixelRect& r, Mode mode,
                     const PremulColor& c) {
        const auto x0 = static_cast<float>(r.x0), y0 = static_cast<float>(r.y0);
        const auto x1 = static_cast<float>(r.x1), y1 = static_cast<float>(r.y1);
        const Point corners[6] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y0}, {x1, y1}, {x0, y1}};
        for (Point p : corners) out.push_back(vertex(p, mode, c));
    }

    // The footprint of triangle (a, b, c), each vertex carrying the triangle: the triangle with
    // its edges pushed out (3 vertices) when no corner is sharp, else the exact ≤ 7-gon.
    static void footprint(std::vector<Vertex>& out, Point a, Point b, Point c, Mode mode,
                          const PremulColor& color) {
        Point poly[8];
        // Small triangles (fan slivers of short edges): the grown bbox is 4 vertices and at
        // most a few pixels more than the exact footprint.
        const float x0 = std::min({a.x, b.x, c.x}) - 0.5f, x1 = std::max({a.x, b.x, c.x}) + 0.5f;
        const float y0 = std::min({a.y, b.y, c.y}) - 0.5f, y1 = std::max({a.y, b.y, c.y}) + 0.5f;
        int n = 0;
        if ((x1 - x0) * (y1 - y0) <= 16.0f) {
            poly[0] = {x0, y0};
            poly[1] = {x1, y0};
            poly[2] = {x1, y1};
            poly[3] = {x0, y1};
            n = 4;
        } else {
            n = dilated_triangle(a, b, c, poly);
            if (n == 0) n = triangle_footprint(a, b, c, poly);
        }
        for (int i = 1; i + 1 < n; ++i) {
            for (Point p : {poly[0], poly[i], poly[i + 1]}) {
                Vertex v = vertex(p, mode, color);
                v.ax = a.x;
                v.ay = a.y;
                v.bx = b.x;
                v.by = b.y;
                v.cx = c.x;
                v.cy = c.y;
                out.push_back(v);
            }
        }
    }

    // Calls f(pivot, p, q) for each fan triangle of each contour. The pivot is the contour's
    // bbox centre rather than its first point: any pivot gives the right winding, and a central
    // one keeps the fan's triangles from overlapping on round shapes (less overdraw).
    template <typename F>
    void for_each_fan_triangle(F&& f) const {
        for (const Contour& contour : flat.contours) {
            if (contour.end - contour.begin < 3) continue;  // no area
            Rect box;
            for (std::uint32_t i = contour.begin; i < contour.end; ++i) {
                box = box.joined(flat.points[i]);
            }
            const Point pivot{0.5f * (box.left + box.right), 0.5f * (box.top + box.bottom)};
            for (std::uint32_t i = contour.begin; i < contour.end; ++i) {
                const Point p = flat.points[i];
                const Point q = flat.points[i + 1 < contour.end ? i + 1 : contour.begin];
                if (p == q) continue;
                f(pivot, p, q);
            }
        }
    }

    // A single closed contour of three distinct points: drawn straight with its exact coverage.
    std::optional<std::array<Point, 3>> as_triangle() const {
        if (flat.contours.size() != 1) return std::nullopt;
        const Contour& c = flat.contours[0];
        std::uint32_t n = c.end - c.begin;
        if (n == 4 && flat.points[c.begin] == flat.points[c.end - 1]) n = 3;
        if (n != 3) return std::nullopt;
        return std::array<Point, 3>{flat.points[c.begin], flat.points[c.begin + 1],
                                    flat.points[c.begin + 2]};
    }

    // A single contour that turns one way only and goes round once (x and y each change
    // direction at most twice, which rules out star polygons whose turns share a sign): its
    // fan from the first point tiles it exactly, so either fill rule gives winding 1 inside.
    bool is_convex() const {
        if (flat.contours.size() != 1) return false;
        const Contour& c = flat.contours[0];
        const std::uint32_t n = c.end - c.begin;
        if (n < 3) return false;
        int sign = 0, x_flips = 0, y_flips = 0;
        float last_dx = 0.0f, last_dy = 0.0f;
        for (std::uint32_t k = 0; k < n; ++k) {
            const Point a = flat.points[c.begin + k];
            const Point b = flat.points[c.begin + (k + 1) % n];
            const Point d = flat.points[c.begin + (k + 2) % n];
            const float turn = cross(b - a, d - b);
            if (turn != 0.0f) {
                const int s = turn > 0.0f ? 1 : -1;
                if (sign != 0 && s != sign) return false;
                sign = s;
            }
            const float dx = b.x - a.x, dy = b.y - a.y;
            if (dx != 0.0f) {
                if (last_dx != 0.0f && (dx > 0.0f) != (last_dx > 0.0f)) ++x_flips;
                last_dx = dx;
            }
            if (dy != 0.0f) {
                if (last_dy != 0.0f && (dy > 0.0f) != (last_dy > 0.0f)) ++y_flips;
                last_dy = dy;
            }
        }
        return sign != 0 && x_flips <= 2 && y_flips <= 2;
    }

    // The cover of a path's atlas coverage (`coverage`: its rectangle's rows, `stride` bytes
    // apart): quads over the runs of non-empty 4-pixel block columns of each kBand-row band,
    // bands and blocks on the device's 4-pixel grid. llvmpipe shades whole 4 × 4 blocks, so a
    // band off that grid shades a block row more, and every block a quad touches costs a shader
    // call even when its coverage is zero: the empty inside of a stroked loop or a ring is
    // skipped. Bands of 16 rows, not 4: each quad is two triangles llvmpipe sets up and bins on
    // the main thread, and the blocks on their shared diagonal are shaded twice (cubics2k,
    // callgrind: 4 rows 2.61 G instructions, 8 rows 2.20 G, 16 rows 2.13 G). Runs are joined
    // across gaps of up to kGap blocks: a quad fewer costs more than a few empty blocks shaded.
    void cover_blocks(std::vector<Vertex>& cover, const PixelRect& rect,
                      const std::uint8_t* coverage, std::size_t stride, Mode mode,
                      const PremulColor& color) {
        constexpr int kBand = 16;
        constexpr int kGap = 2;
        std::vector<std::uint8_t>& columns = plan.scratch_columns;
        for (int top = rect.y0 & ~(kBand - 1); top < rect.y1; top += kBand) {
            const int r0 = std::max(top, rect.y0) - rect.y0;
            const int r1 = std::min(top + kBand, rect.y1) - rect.y0;
            int lo = rect.x1 - rect.x0, hi = 0;
            for (int k = r0; k < r1; ++k) {
                const auto [a, b] = plan.scratch_spans[static_cast<std::size_t>(k)];
                if (a < b) {
                    lo = std::min(lo, a);
                    hi = std::max(hi, b);
                }
            }
            if (lo >= hi) continue;
            // Block b spans device columns [4b, 4b + 4); the non-empty ones of the band.
            const int b0 = (rect.x0 + lo) >> 2;
            const int b1 = (rect.x0 + hi - 1) >> 2;
            columns.assign(static_cast<std::size_t>(hi - lo), 0);
            for (int k = r0; k < r1; ++k) {
                const std::uint8_t* row = coverage + static_cast<std::size_t>(k) * stride;
                for (int i = lo; i < hi; ++i) columns[static_cast<std::size_t>(i - lo)] |= row[i];
            }
            const auto occupied = [&](int block) {
                const int c0 = std::max(4 * block, rect.x0 + lo) - rect.x0 - lo;
                const int c1 = std::min(4 * block + 4, rect.x0 + hi) - rect.x0 - lo;
                for (int c = c0; c < c1; ++c) {
                    if (columns[static_cast<std::size_t>(c)] != 0) return true;
                }
                return false;
            };
            int block = b0;
            while (block <= b1) {
                if (!occupied(block)) {
                    ++block;
                    continue;
                }
                const int start = block;
                int end = block + 1;  // one past the last used block of the run
                for (int k = end; k <= b1 && k <= end + kGap; ++k) {
                    if (occupied(k)) end = k + 1;
                }
                block = end;
                quad(cover,
                     PixelRect{std::max(4 * start, rect.x0 + lo), rect.y0 + r0,
                               std::min(4 * end, rect.x0 + hi), rect.y0 + r1},
                     mode, color);
            }
        }
    }

    // `painted`: `color` is a paint reference (gl_paint.h's PaintRef), drawn with the painted
    // twins of the cover modes.
    void add_flat(FillRule rule, const PremulColor& color, bool painted = false) {
        if (color.a <= 0.0f) return;
        if (sink && segment_vertices() > kSinkSegmentVertices) flush_segment();
        const PixelRect rect = pixel_rect(flat.bounds, options.width_px, options.height_px);
        if (rect.empty()) return;
        std::size_t contours = 0;
        for (const Contour& c : flat.contours) contours += (c.end - c.begin >= 3) ? 1 : 0;
        if (contours == 0) return;
        auto [any, mask] = grid.max_over(rect);

        if (analytic()) {
            if (auto tri = as_triangle()) {
                // No mask: it may share a batch with what it overlaps, as the cover range keeps
                // scene order.
                const int index = std::max(1, any);
                footprint(batch(index).cover, (*tri)[0], (*tri)[1], (*tri)[2],
                          paint_mode(Mode::kDirectTriangle, painted), color);
                mark(rect, index, false);
                return;
            }
        }
        const bool use_mask =
            analytic() || (rule == FillRule::kNonZero && winding_bound(flat) > kMaxStencilWinding);
        if (use_mask) {
            // The fan touches about Σ|triangle area| pixels. Where that is many times the
            // rectangle (long chords through the middle), accumulate on the CPU instead, at
            // about one cell per pixel of edge length plus one per pixel of the rectangle.
            const int w = rect.x1 - rect.x0;
            const int h = rect.y1 - rect.y0;
            bool cpu = config.cpu_mask;
            if (!cpu && static_cast<double>(w) * h > 4096.0) {
                double fan_area = 0.0;
                for_each_fan_triangle([&](Point pivot, Point p, Point q) {
                    fan_area += 0.5 * std::fabs(static_cast<double>(cross(p - pivot, q - pivot)));
                });
                cpu = fan_area > 8.0 * static_cast<double>(w) * h;
            }
            int ax = 0, ay = 0;
            if (cpu && !atlas_alloc(w, h, ax, ay)) {
                // Page full: end the segment (painter's order holds: later steps draw later).
                flush_segment();
                any = 0;
                mask = 0;
                cpu = atlas_alloc(w, h, ax, ay);
            }
            if (cpu) {
                // Its own texels in the atlas: it only has to draw after what it overlaps.
                const int index = std::max(1, any);
                const AtlasPage& p = plan.pages[static_cast<std::size_t>(page)];
                std::uint8_t* dst =
                    plan.atlas_buffers[static_cast<std::size_t>(page)].get() +
                    static_cast<std::size_t>(ay) * static_cast<std::size_t>(p.width) +
                    static_cast<std::size_t>(ax);
                plan.scratch_spans.clear();
                accumulate_coverage_u8(flat, rule, rect.x0, rect.y0, w, h, plan.scratch_coverage,
                                       dst, static_cast<std::size_t>(p.width), &plan.scratch_spans);
                std::vector<Vertex>& cover = batch(index).cover;
                const std::size_t first = cover.size();
                const Mode mode = paint_mode(Mode::kAtlasCoverage, painted);
                cover_blocks(cover, rect, dst, static_cast<std::size_t>(p.width), mode, color);
                for (std::size_t i = first; i < cover.size(); ++i) {
                    cover[i].ax = static_cast<float>(ax - rect.x0);
                    cover[i].ay = static_cast<float>(ay - rect.y0);
                }
                mark(rect, index, false);
                return;
            }
            // Its mask must not overlap another mask of the batch, and it must draw after
            // every earlier path it overlaps.
            const int index = std::max(mask + 1, any);
            BatchBuild& b = batch(index);
            quad(b.mask_clear, rect, Mode::kMaskClear, color);
            for_each_fan_triangle([&](Point pivot, Point p, Point q) {
                footprint(b.mask_area, pivot, p, q, Mode::kMaskArea, color);
            });
            quad(b.cover, rect,
                 paint_mode(rule == FillRule::kNonZero ? Mode::kCoverNonZero : Mode::kCoverEvenOdd,
                            painted),
                 color);
            mark(rect, index, true);
            return;
        }
        if (is_convex()) {
            // Convex paths skip the stencil (issue #3): each sample lies in exactly one fan
            // triangle, so the fan draws straight, after whatever it overlaps in the batch.
            const int index = std::max(1, any);
            const Contour& c = flat.contours[0];
            std::vector<Vertex>& cover = batch(index).cover;
            const Point p0 = flat.points[c.begin];
            for (std::uint32_t i = c.begin + 1; i + 1 < c.end; ++i) {
                for (Point v : {p0, flat.points[i], flat.points[i + 1]}) {
                    cover.push_back(vertex(v, paint_mode(Mode::kSolid, painted), color));
                }
            }
            mark(rect, index, false);
            return;
        }
        // Stencil modes: members of a batch never overlap, so their stencil writes and covers
        // can each go out as one draw.
        const int index = any + 1;
        BatchBuild& b = batch(index);
        std::vector<Vertex>& fan = b.stencil[rule == FillRule::kNonZero ? 0 : 1];
        for_each_fan_triangle([&](Point pivot, Point p, Point q) {
            for (Point v : {pivot, p, q}) fan.push_back(vertex(v, Mode::kSolid, color));
        });
        quad(b.cover_stencil, rect, paint_mode(Mode::kSolid, painted), color);
        mark(rect, index, false);
    }

    static PremulColor paint_color(const Paint& paint, float opacity) {
        // Solid paints only (gradients and patterns go through add_painted_flat).
        const auto* solid = std::get_if<SolidPaint>(&paint);
        if (solid == nullptr) return PremulColor{};
        return solid->color.with_opacity(opacity).premultiplied();
    }

    // The painted twin of a colour-using mode (gl_paint.h).
    static Mode paint_mode(Mode mode, bool painted) {
        return painted ? static_cast<Mode>(static_cast<int>(mode) + kPaintedModeOffset) : mode;
    }

    // add_flat with any paint: solid paints as a flat colour, others as a paint record. A
    // chunk whose image slots are full ends first (with a sink; without one such a path draws
    // nothing).
    void add_painted_flat(FillRule rule, const Paint& paint, float opacity, const Shape& shape,
                          const Transform& xf) {
        if (std::holds_alternative<SolidPaint>(paint)) {
            add_flat(rule, paint_color(paint, opacity));
            return;
        }
        const Rect bounds = shape.path->tight_bounds();
        PaintRef ref;
        AddPaint added =
            add_paint(plan.paints, paint, opacity, xf, bounds, options, config.tiles, ref);
        if (added == AddPaint::kSlotsFull && sink) {
            flush_segment();
            added = add_paint(plan.paints, paint, opacity, xf, bounds, options, config.tiles, ref);
        }
        if (added == AddPaint::kOk) add_flat(rule, ref.color, ref.painted);
        plan.paints.open_slots = 0;
    }

    // Whether the path's control bounds grown by `margin` user units can reach the target:
    // a band or tile of a large output skips what lies wholly outside it before the costly
    // flatten and stroke (the control points' hull holds the curve).
    bool may_touch_target(const Shape& shape, const Transform& xf, float margin) const {
        const Rect b = shape.path->control_bounds();
        const Rect d = xf.map_rect(
            Rect::from_ltrb(b.left - margin, b.top - margin, b.right + margin, b.bottom + margin));
        // One pixel of slack: the AA fringe (pixel_rect) reaches a pixel past the bounds.
        return !(d.right < -1.0f || d.bottom < -1.0f ||
                 d.left > static_cast<float>(options.width_px) + 1.0f ||
                 d.top > static_cast<float>(options.height_px) + 1.0f);
    }

    // Paths reaching further than the target's own size past it are clipped to that guard
    // (clip_to_guard): nothing visible changes, and absurd coordinates cost no more than
    // the visible part.
    void guard(FlatPath& f) {
        const auto w = static_cast<float>(options.width_px);
        const auto h = static_cast<float>(options.height_px);
        const Rect g = Rect::from_ltrb(-w - 64.0f, -h - 64.0f, 2.0f * w + 64.0f, 2.0f * h + 64.0f);
        const Rect b = f.bounds;
        if (b.is_empty() ||
            (b.left >= g.left && b.right <= g.right && b.top >= g.top && b.bottom <= g.bottom)) {
            return;
        }
        clip_to_guard(f, g, clip_a, clip_b);
    }

    void add_shape(const Shape& shape, const Transform& xf) {
        if (!shape.path || shape.path->empty()) return;
        if (shape.fill && may_touch_target(shape, xf, 0.0f)) {
            flatten(*shape.path, xf, options.approximation, flat);
            guard(flat);
            add_painted_flat(shape.fill->rule, shape.fill->paint, shape.fill->opacity, shape, xf);
        }
        // A stroke reaches at most width/2 × the miter limit past the path (miter joins), or
        // width/2 × √2 (square caps); 1.5 stands in for √2 with margin.
        if (shape.stroke && shape.stroke->style.width > 0.0f &&
            may_touch_target(shape, xf,
                             0.5f * shape.stroke->style.width *
                                 std::max(shape.stroke->style.miter_limit, 1.5f))) {
            // The stroker works in user units: the device tolerance shrunk by the scale.
            const double scale = std::max(xf.max_scale(), 1e-9);
            const auto tolerance =
                static_cast<float>(static_cast<double>(options.approximation.tolerance_px) / scale);
            const std::optional<Path> outline =
                stroke_to_path(*shape.path, shape.stroke->style, tolerance);
            if (!outline) return;
            flatten(*outline, xf, options.approximation, flat);
            guard(flat);
            // Strokes are filled nonzero, so overlapping parts of one stroke blend once.
            add_painted_flat(FillRule::kNonZero, shape.stroke->paint, shape.stroke->opacity, shape,
                             xf);
        }
    }

    // A TextRun (gl_text.cpp): the fill from the glyph atlas where gl_text.h's rules allow
    // it, else the outline as a shape; a stroke always as an outline, after the fill.
    void add_text(const TextRun& run, const Transform& xf) {
        const std::optional<double> scale = atlas_text_scale(run, xf, options.text_mode);
        if (!scale) {
            close_strip();
            if (std::optional<Shape> s = run.as_shape()) add_shape(*s, xf);
            return;
        }
        add_atlas_text(run, xf, *scale);
        if (run.stroke && run.outline != nullptr) {
            close_strip();  // the stroke draws over this run's fill
            add_shape(Shape{run.outline, {}, run.stroke}, xf);
        }
    }

    // One pixel-aligned kGlyph quad per glyph (GlyphCache::place); glyphs the atlas cannot
    // hold are drawn as their own outline.
    void add_atlas_text(const TextRun& run, const Transform& xf, double scale) {
        const PremulColor color = paint_color(run.fill->paint, run.fill->opacity);
        if (color.a <= 0.0f) return;
        if (plan.glyphs == nullptr) {
            plan.glyphs = std::make_unique<GlyphCache>(config.glyph_page_size);
        }
        const auto size = static_cast<float>(static_cast<double>(run.size_px) * scale);
        if (config.cpu_mask && add_atlas_text_cpu(run, xf, size, color)) return;
        close_strip();  // quads from here on: what the strip holds draws first
        const std::function<void()> flush = [this] { flush_segment(); };
        const auto w = static_cast<float>(options.width_px);
        const auto h = static_cast<float>(options.height_px);
        for (const TextGlyph& g : run.glyphs) {
            if (g.font >= run.fonts.size() || run.fonts[g.font] == nullptr) continue;
            const text::Font& font = *run.fonts[g.font];
            // Glyphs wholly outside the target (another band or tile) are not rasterised: no
            // glyph reaches further from its origin than the font's bbox (+ 1 px of AA).
            const Rect fb = font.bbox_font_units();
            const float reach = std::max({std::fabs(fb.left), std::fabs(fb.top),
                                          std::fabs(fb.right), std::fabs(fb.bottom)}) *
                                    size / static_cast<float>(std::max(font.units_per_em(), 1)) +
                                1.0f;
            const Point o = xf.map(g.position);
            if (!(o.x + reach >= 0.0f && o.x - reach <= w && o.y + reach >= 0.0f &&
                  o.y - reach <= h)) {
                continue;
            }
            GlyphQuad q;
            const GlyphCache::Placed placed =
                plan.glyphs->place(font, g.glyph_id, size, o, flush, q);
            if (placed == GlyphCache::Placed::kEmpty) continue;
            if (placed == GlyphCache::Placed::kOutline) {
                // Larger than a page (or no raster): this glyph alone as a path.
                if (std::optional<Path> p = text::glyph_outline(font, g.glyph_id, run.size_px)) {
                    add_shape(Shape{std::make_shared<const Path>(std::move(*p)), run.fill, {}},
                              xf * Transform::translate(g.position.x, g.position.y));
                }
                continue;
            }
            if (sink && segment_vertices() > kSinkSegmentVertices) flush_segment();
            const PixelRect r{
                std::clamp(q.x0, 0, options.width_px), std::clamp(q.y0, 0, options.height_px),
                std::clamp(q.x1, 0, options.width_px), std::clamp(q.y1, 0, options.height_px)};
            if (r.empty()) continue;
            // As CPU-mask covers: no mask to share, so it only draws after what it overlaps.
            const int index = std::max(1, grid.max_over(r).first);
            std::vector<Vertex>& cover = batch(index).cover;
            const std::size_t first = cover.size();
            quad(cover, r, Mode::kGlyph, color);
            for (std::size_t i = first; i < cover.size(); ++i) {
                cover[i].ax = static_cast<float>(q.atlas_dx);
                cover[i].ay = static_cast<float>(q.atlas_dy);
                cover[i].bx = q.frac_y;
            }
            mark(r, index, false);
            glyph_quads = true;
        }
    }

    // Software GL (PlanConfig::cpu_mask): the same glyph rasters and placement, composited on
    // the CPU into a strip of the coverage atlas (glyph over glyph, a + b − ab, as Cairo
    // composites overlapping glyphs) and covered by one quad per span of glyph-touched 4 px ×
    // 16-row blocks (on the device grid, as llvmpipe shades): a few quads per line instead of
    // two triangles per glyph. Consecutive runs of one opaque colour share the strip (see
    // TextStrip), so where their boxes overlap (line boxes are taller than the line pitch)
    // each pixel is shaded once: llvmpipe's cost is per shaded pixel (~5 ns of CPU each, 2/3
    // of it the coverage fetch, measured in a standalone OSMesa test), and its "linear" span
    // path for textured rectangles does not engage on Mesa 22.3 for any shader we tried.
    // False when the run's rectangle does not fit an atlas page: then quads are drawn.
    bool add_atlas_text_cpu(const TextRun& run, const Transform& xf, float size,
                            const PremulColor& color) {
        if (run.outline == nullptr) return true;  // no glyph has ink
        if (sink && segment_vertices() > kSinkSegmentVertices) flush_segment();
        // Every glyph's quad first: their union is the run's rectangle, exact and cheaper than
        // the outline's control box (a walk over every point of every glyph, each frame: ~10 %
        // of the planner's time in text_bench).
        std::vector<GlyphQuad>& quads = plan.scratch_glyph_quads;
        quads.clear();
        const int clears = plan.glyphs->clears();
        PixelRect rect{options.width_px, options.height_px, 0, 0};
        for (const TextGlyph& g : run.glyphs) {
            if (g.font >= run.fonts.size() || run.fonts[g.font] == nullptr) continue;
            const text::Font& font = *run.fonts[g.font];
            GlyphQuad q;
            // No flush: rasters are copied out below, and a cleared page is detected.
            const GlyphCache::Placed placed =
                plan.glyphs->place(font, g.glyph_id, size, xf.map(g.position), {}, q);
            if (placed == GlyphCache::Placed::kEmpty) continue;
            if (placed == GlyphCache::Placed::kOutline) {
                // Larger than a page: this glyph alone as a path, before the run's covers (the
                // same colour: source-over of one colour commutes, so the order is free).
                if (std::optional<Path> o = text::glyph_outline(font, g.glyph_id, run.size_px)) {
                    add_shape(Shape{std::make_shared<const Path>(std::move(*o)), run.fill, {}},
                              xf * Transform::translate(g.position.x, g.position.y));
                }
                continue;
            }
            quads.push_back(q);
            rect = PixelRect{std::min(rect.x0, q.x0), std::min(rect.y0, q.y0),
                             std::max(rect.x1, q.x1), std::max(rect.y1, q.y1)};
        }
        const bool cleared = plan.glyphs->clears() != clears;
        if (cleared) {
            // The glyph page filled and was cleared mid-run (rare): the earlier quads' rasters
            // are gone. Place again, composing each at once, in the outline's control box.
            rect = pixel_rect(xf.map_rect(run.outline->control_bounds()), options.width_px,
                              options.height_px);
        } else {
            rect = PixelRect{std::clamp(rect.x0, 0, options.width_px),
                             std::clamp(rect.y0, 0, options.height_px),
                             std::clamp(rect.x1, 0, options.width_px),
                             std::clamp(rect.y1, 0, options.height_px)};
        }
        if (rect.empty()) return true;
        align_text_rect(rect, options.width_px, options.height_px);
        if (!attach_strip(rect, color)) return false;
        if (!cleared) {
            for (const GlyphQuad& q : quads) compose_glyph(q, rect);
            return true;
        }
        for (const TextGlyph& g : run.glyphs) {
            if (g.font >= run.fonts.size() || run.fonts[g.font] == nullptr) continue;
            GlyphQuad q;
            if (plan.glyphs->place(*run.fonts[g.font], g.glyph_id, size, xf.map(g.position), {},
                                   q) == GlyphCache::Placed::kQuad) {
                compose_glyph(q, rect);  // outlines were drawn in the first pass
            }
        }
        return true;
    }

    // Composes glyph quad `q`, clipped to the run's rectangle `rect`, into the open strip.
    void compose_glyph(const GlyphQuad& q, const PixelRect& rect) {
        const text::AtlasPage& src = plan.glyphs->page();
        const auto f = static_cast<int>(std::lround(q.frac_y * 256.0f));  // 8-bit blend
        const int x0 = std::max(q.x0, rect.x0), x1 = std::min(q.x1, rect.x1);
        const int y0 = std::max(q.y0, rect.y0), y1 = std::min(q.y1, rect.y1);
        if (x0 >= x1 || y0 >= y1) return;
        const AtlasPage& p = plan.pages[static_cast<std::size_t>(page)];
        const auto stride = static_cast<std::size_t>(p.width);
        std::uint8_t* dst = strip_row(strip.y0);
        // The texel rows of this pixel row and the one above (the padding reads as 0).
        const std::uint8_t* texels = src.pixels.data();
        const auto src_stride = static_cast<std::size_t>(src.width);
        const auto texel = [&](int x, int y) -> int {
            return texels[static_cast<std::size_t>(y) * src_stride + static_cast<std::size_t>(x)];
        };
        for (int y = y0; y < y1; ++y) {
            std::uint8_t* row = dst + static_cast<std::size_t>(y - strip.y0) * stride;
            const int ty = y + q.atlas_dy;
            for (int x = x0; x < x1; ++x) {
                const int tx = x + q.atlas_dx;
                int c = texel(tx, ty);
                if (f > 0) c = (c * (256 - f) + texel(tx, ty - 1) * f + 128) >> 8;
                if (c == 0) continue;
                std::uint8_t& d = row[x];
                d = static_cast<std::uint8_t>(d + c - (d * c + 127) / 255);
            }
        }
        std::vector<std::uint8_t>& blocks_used = plan.scratch_blocks;
        for (int by = (y0 - strip.band_y) / TextStrip::kRows;
             by <= (y1 - 1 - strip.band_y) / TextStrip::kRows; ++by) {
            std::fill(blocks_used.begin() + by * strip.blocks + x0 / 4,
                      blocks_used.begin() + by * strip.blocks + (x1 - 1) / 4 + 1, std::uint8_t{1});
        }
    }

    // Device row `y`'s first byte (device x = 0) in the open strip.
    std::uint8_t* strip_row(int y) {
        const AtlasPage& p = plan.pages[static_cast<std::size_t>(page)];
        return plan.atlas_buffers[static_cast<std::size_t>(page)].get() +
               static_cast<std::size_t>(strip.ay + y - strip.y0) *
                   static_cast<std::size_t>(p.width) +
               static_cast<std::size_t>(strip.ax);
    }

    // Makes the open strip one that run rectangle `rect` of colour `color` composes into: the
    // open one when it has this opaque colour and holds the rectangle's rows, else a new one
    // (kStripRows rows for an opaque colour, so later lines can join; the run's own rows
    // otherwise), and zeroes the rows the rectangle adds. False when no page can hold it.
    bool attach_strip(const PixelRect& rect, const PremulColor& color) {
        const bool mergeable = color.a >= 1.0f && config.merge_text_runs;
        const bool same = strip.open && mergeable && color.r == strip.color.r &&
                          color.g == strip.color.g && color.b == strip.color.b &&
                          color.a == strip.color.a;
        const bool joins = same && rect.y0 >= strip.y0 && rect.y1 <= strip.y0 + strip.rows;
        if (!joins) {
            close_strip();
            // A full strip ends the segment (with a sink): llvmpipe's threads rasterise it
            // while this thread composes the next one.
            if (same && sink) flush_segment();
            const int h = rect.y1 - rect.y0;
            const int rows =
                mergeable
                    ? std::max(h, std::min(TextStrip::kStripRows, options.height_px - rect.y0))
                    : h;
            int ax = 0, ay = 0;
            if (!atlas_alloc(options.width_px, rows, ax, ay)) {
                flush_segment();
                if (!atlas_alloc(options.width_px, rows, ax, ay)) return false;
            }
            strip.open = true;
            strip.color = color;
            strip.ax = ax;
            strip.ay = ay;
            strip.y0 = rect.y0;
            strip.rows = rows;
            strip.zeroed = 0;
            strip.bounds = rect;
            strip.band_y = rect.y0 & ~(TextStrip::kRows - 1);
            strip.bands = (rect.y0 + rows - strip.band_y + TextStrip::kRows - 1) / TextStrip::kRows;
            strip.blocks = (options.width_px + 3) / 4;
            plan.scratch_blocks.assign(
                static_cast<std::size_t>(strip.bands) * static_cast<std::size_t>(strip.blocks), 0);
        }
        strip.bounds =
            PixelRect{std::min(strip.bounds.x0, rect.x0), strip.bounds.y0,
                      std::max(strip.bounds.x1, rect.x1), std::max(strip.bounds.y1, rect.y1)};
        // Atlas buffers are uninitialised: zero the strip's rows down to the rectangle's
        // bottom the first time they are reached (runs arrive top-down, mostly).
        const int need = rect.y1 - strip.y0;
        if (need > strip.zeroed) {
            const AtlasPage& p = plan.pages[static_cast<std::size_t>(page)];
            const auto stride = static_cast<std::size_t>(p.width);
            std::uint8_t* row0 = strip_row(strip.y0);
            for (int y = strip.zeroed; y < need; ++y) {
                std::fill_n(row0 + static_cast<std::size_t>(y) * stride, options.width_px,
                            std::uint8_t{0});
            }
            strip.zeroed = need;
        }
        return true;
    }

    // Covers the open strip's used blocks (spans of them on each 16-row band) after whatever
    // earlier it overlaps, and closes it. Nothing when no strip is open.
    void close_strip() {
        if (!strip.open) return;
        strip.open = false;
        const PixelRect& b = strip.bounds;
        const int index = std::max(1, grid.max_over(b).first);
        std::vector<Vertex>& cover = batch(index).cover;
        const std::size_t first = cover.size();
        // Spans of used blocks, joined across gaps of up to kGap blocks: a quad fewer costs
        // llvmpipe more than a few empty blocks shaded (the gaps between words).
        constexpr int kGap = 2;
        for (int by = 0; by < strip.bands; ++by) {
            const int top = std::max(b.y0, strip.band_y + TextStrip::kRows * by);
            const int bottom = std::min(b.y1, strip.band_y + TextStrip::kRows * (by + 1));
            if (top >= bottom) continue;
            const std::uint8_t* row = plan.scratch_blocks.data() + by * strip.blocks;
            int bx = 0;
            while (bx < strip.blocks) {
                if (row[bx] == 0) {
                    ++bx;
                    continue;
                }
                const int start = bx;
                int end = bx + 1;  // one past the last used block of the span
                for (int k = end; k < strip.blocks && k <= end + kGap; ++k) {
                    if (row[k] != 0) end = k + 1;
                }
                bx = end;
                quad(cover, PixelRect{4 * start, top, std::min(options.width_px, 4 * end), bottom},
                     Mode::kAtlasCoverage, strip.color);
            }
        }
        // Texel (x + ax, y + ay) holds device pixel (x, y).
        for (std::size_t i = first; i < cover.size(); ++i) {
            cover[i].ax = static_cast<float>(strip.ax);
            cover[i].ay = static_cast<float>(strip.ay - strip.y0);
        }
        mark(b, index, false);
    }

    // A group: inline when it needs no layer, else rendered into the next layer of the stack
    // and composited with its opacity.
    void add_group(const Group& group, const Transform& parent) {
        const Transform xf = parent * group.transform;
        // The rule Cairo applies too (scene/group_transform.h): past a double's range the
        // group alone is left out, with a warning.
        if (const GroupTransform use = classify_group_transform(xf);
            use != GroupTransform::kDrawable) {
            if (use == GroupTransform::kOutOfRange && options.on_warning) {
                options.on_warning(RenderWarning{at, group_transform_warning(xf)});
            }
            return;
        }
        if (!group.needs_layer()) {
            add_children(group, xf);
            return;
        }
        if (!(group.opacity > 0.0f)) return;  // an invisible layer draws nothing
        flush_segment();
        push_layer();
        add_children(group, xf);
        flush_segment();
        // Clip, then mask (scene.h): each content into the layer above, multiplied in.
        for (const Mask* mask : {group.clip.get(), group.mask.get()}) {
            if (mask != nullptr) add_mask(*mask, xf);
        }
        const PixelRect drawn = content[static_cast<std::size_t>(depth)];
        --depth;
        // Outside what the layer's content drew it is transparent: composite only that part.
        std::vector<Vertex> q;
        quad(q, drawn, Mode::kComposite, PremulColor{0, 0, 0, std::min(group.opacity, 1.0f)});
        plan.steps.push_back(Step{Step::Kind::kPopLayer, {}, append(q)});
        plan.modes |= 1u << static_cast<unsigned>(Mode::kComposite);
        PixelRect& parent_content = content[static_cast<std::size_t>(depth)];
        parent_content = parent_content.joined(drawn);
    }

    // One clip or mask of the layer at `depth`: its content rendered into the next layer and
    // multiplied into this one (kApplyMask). Null content masks everything out: an empty
    // layer multiplies by zero.
    void add_mask(const Mask& mask, const Transform& xf) {
        push_layer();
        if (mask.content != nullptr) add_group(*mask.content, xf);
        flush_segment();
        --depth;
        const Mode mode =
            mask.kind == Mask::Kind::kLuminance ? Mode::kMaskLuminance : Mode::kMaskAlpha;
        // The masked layer is transparent outside its content, where multiplying changes
        // nothing: the quad covers that content only.
        std::vector<Vertex> q;
        quad(q, content[static_cast<std::size_t>(depth)], mode, PremulColor{0, 0, 0, 1});
        plan.steps.push_back(Step{Step::Kind::kApplyMask, {}, append(q)});
        plan.modes |= 1u << static_cast<unsigned>(mode);
    }

    void add_children(const Group& group, const Transform& xf) {
        const SourcePos parent_at = at;
        for (const Node& node : group.children) {
            if (node.source.line > 0) at = node.source;
            // A shape draws after the open strip of atlas text; a group closes it where it
            // needs a layer (flush_segment) and otherwise by its own shapes.
            if (std::holds_alternative<Shape>(node.item)) close_strip();
            if (const auto* shape = std::get_if<Shape>(&node.item)) {
                add_shape(*shape, xf);
            } else if (const auto* child = std::get_if<Group>(&node.item)) {
                add_group(*child, xf);
            } else if (const auto* run = std::get_if<TextRun>(&node.item)) {
                add_text(*run, xf);
            }
            at = parent_at;
        }
    }
};

}  // namespace

int dilated_triangle(Point a, Point b, Point c, Point (&out)[8]) {
    const float area = cross(b - a, c - a);
    if (!(std::fabs(area) > 0.0f)) return 0;
    const Point tri[3] = {a, b, c};
    // Edge e runs tri[e] → tri[e+1]; its line pushed out: dot(n, x) = dot(n, p) + 0.5(|nx|+|ny|).
    Point nrm[3];
    float off[3];
    for (int e = 0; e < 3; ++e) {
        const Point d = tri[(e + 1) % 3] - tri[e];
        nrm[e] = area > 0.0f ? Point{d.y, -d.x} : Point{-d.y, d.x};
        off[e] = dot(nrm[e], tri[e]) + 0.5f * (std::fabs(nrm[e].x) + std::fabs(nrm[e].y));
    }
    for (int k = 0; k < 3; ++k) {
        // Vertex k lies on edges k−1 and k: intersect their pushed lines (Cramer's rule).
        const Point n1 = nrm[(k + 2) % 3], n2 = nrm[k];
        const float o1 = off[(k + 2) % 3], o2 = off[k];
        const float det = cross(n1, n2);
        if (det == 0.0f) return 0;
        const Point v{(o1 * n2.y - o2 * n1.y) / det, (n1.x * o2 - n2.x * o1) / det};
        // A sharp corner sends its vertex far out (≈ 0.7 px / sin(θ/2)); past 3 px the exact
        // footprint is cheaper than the spike's extra fragments.
        const Point dv = v - tri[k];
        if (!(dot(dv, dv) <= 9.0f)) return 0;
        out[k] = v;
    }
    return 3;
}

int triangle_footprint(Point a, Point b, Point c, Point (&out)[8]) {
    const float area = cross(b - a, c - a);
    if (!(std::fabs(area) > 0.0f)) return 0;  // zero area (or NaN): contributes nothing
    // Start from the bbox grown by half a pixel, then cut by each edge pushed outwards.
    Point buf[2][8];
    const float x0 = std::min({a.x, b.x, c.x}) - 0.5f, x1 = std::max({a.x, b.x, c.x}) + 0.5f;
    const float y0 = std::min({a.y, b.y, c.y}) - 0.5f, y1 = std::max({a.y, b.y, c.y}) + 0.5f;
    buf[0][0] = {x0, y0};
    buf[0][1] = {x1, y0};
    buf[0][2] = {x1, y1};
    buf[0][3] = {x0, y1};
    int n = 4;
    int cur = 0;
    const Point tri[3] = {a, b, c};
    for (int e = 0; e < 3; ++e) {
        const Point p = tri[e];
        const Point q = tri[(e + 1) % 3];
        const Point d = q - p;
        // Outward normal: away from the opposite vertex (its sign follows the orientation).
        Point nrm{d.y, -d.x};
        if (area < 0.0f) nrm = -nrm;
        // The pixel square's support in direction n: 0.5·(|nx| + |ny|).
        const float offset = 0.5f * (std::fabs(nrm.x) + std::fabs(nrm.y));
        const auto dist = [&](Point v) { return dot(nrm, v - p) - offset; };
        // Sutherland–Hodgman against dist ≤ 0; each cut adds at most one point (≤ 7 total).
        int m = 0;
        const Point* in = buf[cur];
        Point* outp = buf[1 - cur];
        for (int i = 0; i < n; ++i) {
            const Point s = in[i];
            const Point t = in[(i + 1) % n];
            const float ds = dist(s);
            const float dt = dist(t);
            // A convex cut adds at most one point; the bound guards against rounding.
            if (ds <= 0.0f && m < 8) outp[m++] = s;
            if ((ds <= 0.0f) != (dt <= 0.0f) && m < 8) outp[m++] = lerp(s, t, ds / (ds - dt));
        }
        n = m;
        cur = 1 - cur;
        if (n < 3) return 0;
    }
    for (int i = 0; i < n; ++i) out[i] = buf[cur][i];
    return n;
}

namespace {

// Antiderivative of h(u) = clamp(1 − u, 0, 1), as in the shader's edge_area.
double area_antiderivative(double u) { return u <= 0.0 ? u : (u >= 1.0 ? 0.5 : u - 0.5 * u * u); }

// Area of column [0, 1] right of the segment from x = u0 to x = u1 (relative to the column),
// per unit of height: the mean of h over the segment.
double right_share(double u0, double u1) {
    if (std::max(u0, u1) <= 0.0) return 1.0;
    if (std::min(u0, u1) >= 1.0) return 0.0;
    if (std::fabs(u1 - u0) < 1e-9) return std::clamp(1.0 - 0.5 * (u0 + u1), 0.0, 1.0);
    return (area_antiderivative(u1) - area_antiderivative(u0)) / (u1 - u0);
}

}  // namespace

namespace {

// v converted to int after clamping to [lo, hi] in double (NaN gives lo), so no conversion
// is out of range.
int clamped_int(double v, int lo, int hi) {
    if (!(v >= lo)) return lo;
    if (v > hi) return hi;
    return static_cast<int>(v);
}

// The shared core of accumulate_coverage{,_u8}: accumulates deltas into s.deltas (all zero
// on entry, left all zero), then calls emit(row, lo, hi, sums, tail) per row: the row's prefix
// sums are 0 left of column lo, sums[lo, hi) in [lo, hi), and `tail` from hi to the width
// (non-zero only where the path runs off the rectangle's right side). Only the columns a row's
// edges touched are summed and cleared, so a thin stroke's empty interior costs nothing here.
template <typename Emit>
void accumulate_rows(const FlatPath& flat, int x0, int y0, int width, int height,
                     CoverageScratch& s, Emit&& emit) {
    // Deltas in double: a row's prefix sum over a thousand columns would drift in float.
    // Row stride width + 1 (the delta past the last column); only grown, never cleared
    // wholesale: each row zeroes the columns it touched once read, so a path costs its edges,
    // not a memset of its whole rectangle.
    std::vector<double>& acc = s.deltas;
    const auto row_stride = static_cast<std::size_t>(width + 1);
    const std::size_t need = row_stride * static_cast<std::size_t>(height);
    if (acc.size() < need) acc.resize(need, 0.0);
    // Per row, the touched delta columns [lo, hi), hi ≤ width + 1; empty as {width, 0}.
    std::vector<std::pair<int, int>>& rows = s.rows;
    rows.assign(static_cast<std::size_t>(height), {width, 0});
    const auto add_segment = [&](double ax, double ay, double bx, double by) {
        // Going down only; the sign carries the direction.
        double sign = 1.0;
        if (ay > by) {
            std::swap(ax, bx);
            std::swap(ay, by);
            sign = -1.0;
        }
        if (by <= 0.0 || ay >= height || ay == by) return;
        const double slope = (bx - ax) / (by - ay);
        // Rows and columns are clamped in double before the conversion: a coordinate of 1e31
        // (scale(1e30) on a rect) is far outside int, and converting it is undefined — it
        // once indexed past the scratch rows. Past the rectangle ±1 every value acts alike.
        const int row0 = clamped_int(std::floor(ay), 0, height - 1);
        const int row1 = clamped_int(std::ceil(by) - 1.0, 0, height - 1);
        for (int row = row0; row <= row1; ++row) {
            const double top = std::max(ay, static_cast<double>(row));
            const double bottom = std::min(by, static_cast<double>(row + 1));
            const double dy = bottom - top;
            if (dy <= 0.0) continue;
            // x at the top and bottom of the row's piece.
            const double xt = ax + (top - ay) * slope;
            const double xb = ax + (bottom - ay) * slope;
            const int c0 = clamped_int(std::floor(std::min(xt, xb)), -1, width + 1);
            const int c1 = clamped_int(std::floor(std::max(xt, xb)), -1, width + 1);
            double* line = acc.data() + static_cast<std::size_t>(row) * row_stride;
            // Column i gets c_i = dy · right_share; columns past c1 get dy. Store differences;
            // the prefix sum starts at column 0, so columns left of the rectangle (a path
            // running off the target) fold into its first delta.
            double previous = 0.0;
            auto& [lo, hi] = rows[static_cast<std::size_t>(row)];
            const int first = std::clamp(c0, 0, width);
            for (int i = first; i <= c1 && i < width; ++i) {
                const double c = sign * dy * right_share(xt - i, xb - i);
                line[i] += c - previous;
                previous = c;
            }
            int last = std::min(c1, width - 1);
            if (c1 + 1 <= width) {
                last = std::max(c1 + 1, 0);
                line[last] += sign * dy - previous;
            }
            lo = std::min(lo, std::min(first, last));
            hi = std::max(hi, last + 1);
        }
    };
    for (const Contour& c : flat.contours) {
        if (c.end - c.begin < 3) continue;
        for (std::uint32_t i = c.begin; i < c.end; ++i) {
            const Point p = flat.points[i];
            const Point q = flat.points[i + 1 < c.end ? i + 1 : c.begin];
            add_segment(static_cast<double>(p.x) - x0, static_cast<double>(p.y) - y0,
                        static_cast<double>(q.x) - x0, static_cast<double>(q.y) - y0);
        }
    }
    for (int row = 0; row < height; ++row) {
        double* line = acc.data() + static_cast<std::size_t>(row) * row_stride;
        const auto [lo, touched_hi] = rows[static_cast<std::size_t>(row)];
        if (lo >= touched_hi) {
            emit(row, width, width, static_cast<const double*>(line), 0.0);
            continue;
        }
        const int hi = std::min(touched_hi, width);  // the delta at `width` is never shown
        double sum = 0.0;
        for (int i = lo; i < hi; ++i) {
            sum += line[i];
            line[i] = sum;
        }
        emit(row, lo, hi, static_cast<const double*>(line), sum);
        std::fill(line + lo, line + touched_hi, 0.0);
    }
}

}  // namespace

void accumulate_coverage(const FlatPath& flat, int x0, int y0, int width, int height,
                         std::vector<double>& acc, float* winding, std::size_t stride,
                         std::vector<std::pair<int, int>>* spans) {
    CoverageScratch s;
    s.deltas.swap(acc);
    accumulate_rows(flat, x0, y0, width, height, s,
                    [&](int row, int lo, int hi, const double* sums, double tail) {
                        float* out = winding + static_cast<std::size_t>(row) * stride;
                        std::fill(out, out + lo, 0.0f);
                        for (int i = lo; i < hi; ++i) out[i] = static_cast<float>(sums[i]);
                        std::fill(out + hi, out + width, static_cast<float>(tail));
                        if (spans == nullptr) return;
                        // Below 1e-6 a pixel rounds to nothing in 8 bits; residue of the sums.
                        int first = width, last = 0;
                        for (int i = 0; i < width; ++i) {
                            if (std::fabs(out[i]) > 1e-6f) {
                                first = std::min(first, i);
                                last = i + 1;
                            }
                        }
                        spans->push_back(first < last ? std::pair<int, int>{first, last}
                                                      : std::pair<int, int>{0, 0});
                    });
    acc.swap(s.deltas);
}

namespace {

// 8-bit coverage of winding integral w under `rule`: the shader's old rules moved here,
// min(|w|, 1) or the triangle wave of |w| for even-odd, rounded to nearest (GL reads R8 back
// as byte / 255).
std::uint8_t coverage_byte(double w, bool even_odd) {
    w = std::fabs(w);
    if (even_odd) w = 1.0 - std::fabs(1.0 - std::fmod(w, 2.0));
    return static_cast<std::uint8_t>(std::clamp(w, 0.0, 1.0) * 255.0 + 0.5);
}

}  // namespace

void accumulate_coverage_u8(const FlatPath& flat, FillRule rule, int x0, int y0, int width,
                            int height, CoverageScratch& scratch, std::uint8_t* coverage,
                            std::size_t stride, std::vector<std::pair<int, int>>* spans) {
    const bool even_odd = rule == FillRule::kEvenOdd;
    accumulate_rows(flat, x0, y0, width, height, scratch,
                    [&](int row, int lo, int hi, const double* sums, double tail) {
                        std::uint8_t* out = coverage + static_cast<std::size_t>(row) * stride;
                        std::fill(out, out + lo, std::uint8_t{0});
                        // Convert, then find the span: two simple loops (the first vectorises for
                        // nonzero) instead of one with a branch per pixel.
                        if (even_odd) {
                            for (int i = lo; i < hi; ++i) out[i] = coverage_byte(sums[i], true);
                        } else {
                            for (int i = lo; i < hi; ++i) {
                                const double c = std::min(std::fabs(sums[i]), 1.0);
                                out[i] = static_cast<std::uint8_t>(c * 255.0 + 0.5);
                            }
                        }
                        int first = lo;
                        while (first < hi && out[first] == 0) ++first;
                        int last = hi;
                        while (last > first && out[last - 1] == 0) --last;
                        if (first >= last) {
                            first = width;
                            last = 0;
                        }
                        const std::uint8_t tail_byte = coverage_byte(tail, even_odd);
                        std::fill(out + hi, out + width, tail_byte);
                        if (tail_byte != 0 && hi < width) {
                            first = std::min(first, hi);
                            last = width;
                        }
                        if (spans != nullptr) {
                            spans->push_back(first < last ? std::pair<int, int>{first, last}
                                                          : std::pair<int, int>{0, 0});
                        }
                    });
}

void build_plan(const Scene& scene, const RenderOptions& options, Plan& plan,
                const PlanConfig& config, const SegmentSink& sink) {
    plan.vertices.clear();
    plan.steps.clear();
    plan.pages.clear();
    plan.glyph_uploads.clear();
    plan.atlas_width = plan.atlas_height = 0;
    plan.max_layer_depth = 0;
    plan.uses_mask = false;
    plan.modes = 0;
    plan.paints.clear();
    Builder builder(options, plan, config, sink);
    builder.add_group(scene.root, options.view);
    builder.flush_segment();
}

}  // namespace vellum::gl
