// The Cairo reference renderer (docs/architecture.md §4): a Scene walked into Cairo calls, with
// every graphics-state parameter set before each fill and stroke so no Cairo default leaks in.

#include "vellum/cairo_ref/cairo_renderer.h"

#include "cairo_mask.h"
#include "cairo_paint.h"
#include "cairo_text.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <type_traits>
#include <unordered_set>
#include <variant>
#include <vector>

#include "vellum/scene/group_transform.h"
#include "vellum/scene/work_budget.h"

namespace vellum {
namespace {

// Cairo's image surfaces are limited to 32767 pixels a side (its fixed-point range).
constexpr int kCairoMaxSide = 32767;
// Deeper nesting than this is refused rather than risking the stack; SVG documents from
// libxml2 are capped at 256 levels already.
constexpr int kMaxGroupDepth = 1024;
// A Cairo error is sticky on its context, so a node that puts the context into one is left out
// and the document drawn again without it (render()); past this many such nodes the document
// fails, so a hostile one costs at most this many renders more.
constexpr int kMaxDroppedNodes = 8;

struct SurfaceDeleter {
    void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
    void operator()(cairo_t* cr) const { cairo_destroy(cr); }
};
using SurfacePtr = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
using ContextPtr = std::unique_ptr<cairo_t, ContextDeleter>;

Error cairo_failure(cairo_status_t status, const std::string& what) {
    const ErrorCode code = status == CAIRO_STATUS_NO_MEMORY || status == CAIRO_STATUS_INVALID_SIZE
                               ? ErrorCode::kLimit
                               : ErrorCode::kInvalid;
    return make_error(code, "cairo: " + what + ": " + cairo_status_to_string(status));
}

// Local rather than Transform::is_finite so the reference leans on as little of vector/ as
// it can.
bool is_finite(const Transform& t) {
    return std::isfinite(t.a()) && std::isfinite(t.b()) && std::isfinite(t.c()) &&
           std::isfinite(t.d()) && std::isfinite(t.e()) && std::isfinite(t.f());
}

cairo_matrix_t to_cairo(const Transform& t) {
    cairo_matrix_t m;
    cairo_matrix_init(&m, t.a(), t.b(), t.c(), t.d(), t.e(), t.f());
    return m;
}

// SVG's dash normalisation (the contract of normalize_dashes in vector/dash.h), kept here as
// well so the reference does not depend on the code it checks: odd arrays repeat once; empty,
// negative, non-finite or zero-sum arrays mean solid (Cairo would enter an error state on
// negative values or a zero sum).
std::vector<double> normalized_dashes(const std::vector<float>& dashes) {
    std::vector<double> out;
    double sum = 0.0;
    for (float d : dashes) {
        if (!std::isfinite(d) || d < 0.0f) return {};
        sum += static_cast<double>(d);
    }
    if (!(sum > 0.0) || !std::isfinite(sum)) return {};
    const std::size_t repeat = dashes.size() % 2 == 1 ? 2 : 1;
    for (std::size_t r = 0; r < repeat; ++r) {
        for (float d : dashes) out.push_back(static_cast<double>(d));
    }
    return out;
}

cairo_line_join_t to_cairo(LineJoin join) {
    switch (join) {
        case LineJoin::kMiter:
            return CAIRO_LINE_JOIN_MITER;
        case LineJoin::kRound:
            return CAIRO_LINE_JOIN_ROUND;
        case LineJoin::kBevel:
            return CAIRO_LINE_JOIN_BEVEL;
    }
    return CAIRO_LINE_JOIN_MITER;
}

cairo_line_cap_t to_cairo(LineCap cap) {
    switch (cap) {
        case LineCap::kButt:
            return CAIRO_LINE_CAP_BUTT;
        case LineCap::kRound:
            return CAIRO_LINE_CAP_ROUND;
        case LineCap::kSquare:
            return CAIRO_LINE_CAP_SQUARE;
    }
    return CAIRO_LINE_CAP_BUTT;
}

cairo_fill_rule_t to_cairo(FillRule rule) {
    return rule == FillRule::kEvenOdd ? CAIRO_FILL_RULE_EVEN_ODD : CAIRO_FILL_RULE_WINDING;
}

// Cairo's image backend rasterises GRAY, GOOD and BEST with the same exact-area scan
// converter (256 × 15 sub-pixel grid, exact for pixel-aligned boxes), its best coverage; GRAY
// is named rather than DEFAULT so no default is relied on. Cairo has no MSAA, so kMsaa maps to
// the same. kNone is Cairo's mono converter: a pixel is in when its centre is.
cairo_antialias_t to_cairo(Antialias aa) {
    return aa == Antialias::kNone ? CAIRO_ANTIALIAS_NONE : CAIRO_ANTIALIAS_GRAY;
}

// Appends `path` to Cairo's current path (in the current user space).
void emit_path(cairo_t* cr, const Path& path) {
    cairo_new_path(cr);
    path.for_each_segment([&](Verb verb, std::span<const Point> pts) {
        const auto x = [&](std::size_t i) { return static_cast<double>(pts[i].x); };
        const auto y = [&](std::size_t i) { return static_cast<double>(pts[i].y); };
        switch (verb) {
            case Verb::kMove:
                cairo_move_to(cr, x(0), y(0));
                break;
            case Verb::kLine:
                cairo_line_to(cr, x(1), y(1));
                break;
            case Verb::kQuad: {
                // Degree elevation, exact: c1 = p0 + 2/3 (c − p0), c2 = p1 + 2/3 (c − p1).
                constexpr double k = 2.0 / 3.0;
                cairo_curve_to(cr, x(0) + k * (x(1) - x(0)), y(0) + k * (y(1) - y(0)),
                               x(2) + k * (x(1) - x(2)), y(2) + k * (y(1) - y(2)), x(2), y(2));
                break;
            }
            case Verb::kCubic:
                cairo_curve_to(cr, x(1), y(1), x(2), y(2), x(3), y(3));
                break;
            case Verb::kClose:
                cairo_close_path(cr);
                break;
        }
    });
}

// What one pass of the walk shares with the walkers of its pattern tiles: the nodes left out
// after an earlier pass, the warnings of this pass, and the first node that put a context
// into an error state.
struct WalkState {
    std::unordered_set<const Node*> skip;
    std::vector<RenderWarning> warnings;
    const Node* failed = nullptr;
    SourcePos failed_at;
    cairo_status_t failed_status = CAIRO_STATUS_SUCCESS;
};

class SceneWalker {
  public:
    SceneWalker(cairo_t* cr, const RenderOptions& options, WalkState& state, SourcePos at)
        : cr_(cr), options_(options), state_(state), at_(at) {
        const float tol = options.approximation.tolerance_px;
        // flatten.h: values below 1e-4 are raised to 1e-4; a NaN falls back to the default.
        tolerance_px_ = std::isnan(tol) ? 0.1 : std::max(static_cast<double>(tol), 1e-4);
    }

    Status draw_group(const Group& group, int depth) {
        if (depth > kMaxGroupDepth) {
            return make_error(ErrorCode::kLimit,
                              "cairo: groups nested deeper than " + std::to_string(kMaxGroupDepth));
        }
        // NaN opacity draws nothing, as opacity 0 does.
        if (!(group.opacity > 0.0f)) return Ok{};
        // The shared rule (group_transform.h) on the composed matrix, before Cairo sees it: a
        // singular one renders nothing in SVG; one out of a double's range would put the
        // context into a sticky INVALID_MATRIX state, so that group alone is left out.
        cairo_matrix_t composed = to_cairo(group.transform);
        cairo_matrix_t ctm;
        cairo_get_matrix(cr_, &ctm);
        cairo_matrix_multiply(&composed, &composed, &ctm);  // parent · child, as Cairo applies.
        const Transform to_device{composed.xx, composed.yx, composed.xy,
                                  composed.yy, composed.x0, composed.y0};
        switch (classify_group_transform(to_device)) {
            case GroupTransform::kDrawable:
                break;
            case GroupTransform::kSingular:
                return Ok{};
            case GroupTransform::kOutOfRange:
                warn(group_transform_warning(to_device));
                return Ok{};
        }
        cairo_save(cr_);
        cairo_set_matrix(cr_, &composed);
        const bool layer = group.needs_layer();
        if (layer) cairo_push_group_with_content(cr_, CAIRO_CONTENT_COLOR_ALPHA);
        Status status = Ok{};
        const SourcePos parent_at = at_;
        for (const Node& node : group.children) {
            if (state_.skip.count(&node) != 0) continue;
            if (node.source.line > 0) at_ = node.source;
            if (const auto* shape = std::get_if<Shape>(&node.item)) {
                draw_shape(*shape);
            } else if (const auto* child = std::get_if<Group>(&node.item)) {
                status = draw_group(*child, depth + 1);
            } else if (const auto* run = std::get_if<TextRun>(&node.item)) {
                draw_text(*run);
            }
            // The innermost node after which the context is in error is the one to leave out
            // (checked here, before the enclosing groups see it).
            if (status && state_.failed == nullptr) {
                if (const cairo_status_t s = cairo_status(cr_); s != CAIRO_STATUS_SUCCESS) {
                    state_.failed = &node;
                    state_.failed_at = at_;
                    state_.failed_status = s;
                    // The context draws nothing more: stop the walk here.
                    status = cairo_failure(s, "rendering");
                }
            }
            at_ = parent_at;
            if (!status) break;
        }
        if (layer && (group.clip != nullptr || group.mask != nullptr)) {
            // Clip and mask layers (cairo_mask.cpp); on failure the group is still popped.
            const Status masked = cairo_detail::composite_masked_layer(
                cr_, group, [&](const Group& content) { return draw_group(content, depth + 1); });
            if (status) status = masked;
        } else if (layer) {
            // Isolated layer composited with the group's opacity (SVG group opacity).
            cairo_pop_group_to_source(cr_);
            cairo_set_operator(cr_, CAIRO_OPERATOR_OVER);
            cairo_paint_with_alpha(cr_, static_cast<double>(group.opacity));
        }
        cairo_restore(cr_);
        return status;
    }

  private:
    void warn(std::string message) {
        state_.warnings.push_back(RenderWarning{at_, std::move(message)});
    }

    // Sets the source for a fill or stroke (cairo_paint.h); false when it paints nothing. A
    // paint that failed (a pattern tile Cairo could not draw) is left out with a warning.
    bool set_paint(const Shape& shape, const Paint& paint, float opacity) {
        Result<bool> painted = cairo_detail::set_paint_source(
            cr_, paint, opacity, paint_bounds(shape, paint), tile_drawer());
        if (!painted) {
            warn("paint left out: " + painted.error().message);
            return false;
        }
        return *painted;
    }

    // `text`: the run `shape` outlines, whose path comes from cairo_glyph_path (cairo_text.h).
    void draw_shape(const Shape& shape, const TextRun* text = nullptr) {
        if (shape.path == nullptr || shape.path->empty()) return;
        if (text != nullptr) {
            cairo_detail::text_path(cr_, *text, to_cairo(options_.antialias));
        } else {
            emit_path(cr_, *shape.path);
        }
        const cairo_antialias_t aa = to_cairo(options_.antialias);
        if (shape.fill && shape.fill->opacity > 0.0f) {
            cairo_set_operator(cr_, CAIRO_OPERATOR_OVER);
            cairo_set_antialias(cr_, aa);
            cairo_set_tolerance(cr_, tolerance_px_);
            cairo_set_fill_rule(cr_, to_cairo(shape.fill->rule));
            if (set_paint(shape, shape.fill->paint, shape.fill->opacity)) {
                cairo_fill_preserve(cr_);
            }
        }
        if (shape.stroke && shape.stroke->opacity > 0.0f && shape.stroke->style.width > 0.0f &&
            std::isfinite(shape.stroke->style.width)) {
            const StrokeStyle& style = shape.stroke->style;
            cairo_set_operator(cr_, CAIRO_OPERATOR_OVER);
            cairo_set_antialias(cr_, aa);
            cairo_set_tolerance(cr_, tolerance_px_);
            // The stroke outline is filled nonzero inside Cairo whatever this says; set anyway.
            cairo_set_fill_rule(cr_, CAIRO_FILL_RULE_WINDING);
            // In user units under the current CTM, so a non-uniform scale distorts the pen.
            cairo_set_line_width(cr_, static_cast<double>(style.width));
            // Cairo's default is 10; SVG's (and StrokeStyle's) 4. Range [1, ∞).
            const double miter = static_cast<double>(style.miter_limit);
            cairo_set_miter_limit(cr_, std::isfinite(miter) ? std::max(miter, 1.0) : 4.0);
            cairo_set_line_cap(cr_, to_cairo(style.cap));
            cairo_set_line_join(cr_, to_cairo(style.join));
            const std::vector<double> dashes = normalized_dashes(style.dashes);
            if (dashes.empty()) {
                cairo_set_dash(cr_, nullptr, 0, 0.0);
            } else {
                double period = 0.0;
                for (double d : dashes) period += d;
                // Wrap the offset into [0, period) ourselves (Cairo does too, but this keeps
                // the semantics explicit and a non-finite offset harmless).
                double offset = static_cast<double>(style.dash_offset);
                offset = std::isfinite(offset) ? std::fmod(offset, period) : 0.0;
                if (offset < 0.0) offset += period;
                cairo_set_dash(cr_, dashes.data(), static_cast<int>(dashes.size()), offset);
            }
            if (set_paint(shape, shape.stroke->paint, shape.stroke->opacity)) {
                cairo_stroke_preserve(cr_);
            }
        }
        cairo_new_path(cr_);
    }

    // A TextRun: filled and stroked as its outline Shape, the path from cairo_glyph_path; in
    // kAtlas mode the fill goes through cairo_show_glyphs instead (cairo_text.h).
    void draw_text(const TextRun& run) {
        std::optional<Shape> shape = run.as_shape();
        if (!shape) return;
        // Past this device size FreeType refuses the face size and puts the context into an
        // error state (and Cairo leaks on that path; found by cli_mutation: font-size
        // 99999999999px): such runs are drawn from their own outline path, the same geometry.
        constexpr double kMaxFreeTypePx = 16384.0;
        cairo_matrix_t m;
        cairo_get_matrix(cr_, &m);
        const double scale = std::max(std::hypot(m.xx, m.yx), std::hypot(m.xy, m.yy));
        if (!(static_cast<double>(run.size_px) * scale <= kMaxFreeTypePx)) {
            draw_shape(*shape, nullptr);
            return;
        }
        if (shape->fill && cairo_detail::use_show_glyphs(run, options_.text_mode)) {
            if (shape->fill->opacity > 0.0f) {
                cairo_set_operator(cr_, CAIRO_OPERATOR_OVER);
                if (set_paint(*shape, shape->fill->paint, shape->fill->opacity)) {
                    cairo_detail::show_text_glyphs(cr_, run, to_cairo(options_.antialias));
                }
            }
            shape->fill.reset();
        }
        draw_shape(*shape, &run);
    }

    // objectBoundingBox paints need the shape's box (SVG: the tight geometry bounds, stroke
    // excluded); solid paints skip the work.
    static Rect paint_bounds(const Shape& shape, const Paint& paint) {
        if (std::holds_alternative<SolidPaint>(paint) || shape.path == nullptr) return {};
        return shape.path->tight_bounds();
    }

    // Pattern tiles are drawn by a walker of their own on the tile's context (cairo_paint.h),
    // with its own error record: an error there stays in the tile's context, so the tile
    // fails (and its paint is left out) rather than the document.
    cairo_detail::DrawContentFn tile_drawer() const {
        return [this](cairo_t* cr, const Group& content) -> Status {
            WalkState tile_state;
            tile_state.skip = state_.skip;
            SceneWalker walker(cr, options_, tile_state, at_);
            Status s = walker.draw_group(content, 1);
            state_.warnings.insert(state_.warnings.end(), tile_state.warnings.begin(),
                                   tile_state.warnings.end());
            if (s && tile_state.failed != nullptr) {
                return make_error(ErrorCode::kInvalid,
                                  std::string("pattern tile: cairo: ") +
                                      cairo_status_to_string(tile_state.failed_status));
            }
            return s;
        };
    }

    cairo_t* cr_;
    const RenderOptions& options_;
    WalkState& state_;
    SourcePos at_;  // the current node's position, or its nearest enclosing known one
    double tolerance_px_ = 0.1;
};

// Cairo's ARGB32 is premultiplied, one native-endian 32-bit word per pixel (A in the top
// byte); Pixmap is premultiplied bytes in R, G, B, A order.
void copy_out(cairo_surface_t* surface, Pixmap& out) {
    cairo_surface_flush(surface);
    const unsigned char* data = cairo_image_surface_get_data(surface);
    const auto stride = static_cast<std::size_t>(cairo_image_surface_get_stride(surface));
    for (int y = 0; y < out.height(); ++y) {
        const unsigned char* src = data + static_cast<std::size_t>(y) * stride;
        std::span<Rgba8> row = out.row(y);
        for (Rgba8& p : row) {
            std::uint32_t word;
            std::memcpy(&word, src, 4);
            src += 4;
            p = Rgba8{static_cast<std::uint8_t>(word >> 16), static_cast<std::uint8_t>(word >> 8),
                      static_cast<std::uint8_t>(word), static_cast<std::uint8_t>(word >> 24)};
        }
    }
}

}  // namespace

namespace {

// One pass: the scene drawn into a new surface, leaving out the nodes in `state.skip`. A
// Cairo error with a node to blame is returned as kInvalid with `state.failed` set.
Result<Pixmap> render_pass(const Scene& scene, const RenderOptions& options, WalkState& state) {
    const int w = options.width_px;
    const int h = options.height_px;
    SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h));
    if (cairo_status_t s = cairo_surface_status(surface.get()); s != CAIRO_STATUS_SUCCESS) {
        return cairo_failure(
            s, "creating a " + std::to_string(w) + "x" + std::to_string(h) + " surface");
    }
    ContextPtr context(cairo_create(surface.get()));
    cairo_t* cr = context.get();
    if (cairo_status_t s = cairo_status(cr); s != CAIRO_STATUS_SUCCESS) {
        return cairo_failure(s, "creating a context");
    }

    // Background: SOURCE replaces the surface's pixels, even with a transparent colour.
    const Color bg = options.background;
    cairo_set_operator(cr, CAIRO_OPERATOR_SOURCE);
    cairo_set_source_rgba(cr, static_cast<double>(bg.r), static_cast<double>(bg.g),
                          static_cast<double>(bg.b), static_cast<double>(bg.a));
    cairo_paint(cr);

    // The view is the root of the transform chain: device = view · root · … · shape. A
    // singular view maps everything onto a line, so only the background shows.
    cairo_matrix_t view = to_cairo(options.view);
    cairo_matrix_t view_inverse = view;
    if (cairo_matrix_invert(&view_inverse) == CAIRO_STATUS_SUCCESS) {
        cairo_set_matrix(cr, &view);
        SceneWalker walker(cr, options, state, SourcePos{});
        if (Status s = walker.draw_group(scene.root, 0); !s) return s.error();
        if (cairo_status_t s = cairo_status(cr); s != CAIRO_STATUS_SUCCESS) {
            return cairo_failure(s, "rendering");
        }
    }
    Pixmap out(w, h);
    copy_out(surface.get(), out);
    // The --halftone screen on the CPU (image/halftone.h), the definition the GL pass matches.
    apply_halftone(out, options.halftone);
    return out;
}

// Each warning once, in order: a node inside a pattern tile warns once per use.
void report(const std::vector<RenderWarning>& warnings, const RenderOptions& options) {
    if (!options.on_warning) return;
    std::vector<const RenderWarning*> seen;
    for (const RenderWarning& w : warnings) {
        const bool repeat = std::any_of(seen.begin(), seen.end(), [&](const RenderWarning* o) {
            return o->source.line == w.source.line && o->source.column == w.source.column &&
                   o->message == w.message;
        });
        if (repeat) continue;
        seen.push_back(&w);
        options.on_warning(w);
    }
}

}  // namespace

Result<Pixmap> CairoRenderer::render(const Scene& scene, const RenderOptions& options) {
    const int w = options.width_px;
    const int h = options.height_px;
    if (w < 1 || h < 1) {
        return make_error(ErrorCode::kInvalid, "cairo: output size " + std::to_string(w) + "x" +
                                                   std::to_string(h) + " is empty");
    }
    if (w > kCairoMaxSide || h > kCairoMaxSide) {
        return make_error(ErrorCode::kLimit, "cairo: output size " + std::to_string(w) + "x" +
                                                 std::to_string(h) +
                                                 " exceeds Cairo's 32767 px limit");
    }
    if (!is_finite(options.view)) {
        return make_error(ErrorCode::kInvalid, "cairo: the view transform is not finite");
    }
    // The document-wide work budget (scene/work_budget.h), before any surface is made.
    if (Status s = check_work_budget(scene, options); !s) return s.error();
    if (Status s = validate_halftone(options.halftone); !s) return s.error();
    // A node that puts the context into an error state (one no rule above foresaw: pixman
    // refusing a pattern matrix, a sub-surface Cairo cannot make) is left out alone with a
    // warning, and the scene drawn again without it.
    std::vector<RenderWarning> dropped;
    std::unordered_set<const Node*> skip;
    for (int pass = 0;; ++pass) {
        WalkState state;
        state.skip = skip;
        Result<Pixmap> out = render_pass(scene, options, state);
        if (out) {
            dropped.insert(dropped.end(), state.warnings.begin(), state.warnings.end());
            report(dropped, options);
            return out;
        }
        if (state.failed == nullptr || pass == kMaxDroppedNodes) return out.error();
        skip.insert(state.failed);
        dropped.push_back(RenderWarning{
            state.failed_at,
            std::string("left out: cairo: ") + cairo_status_to_string(state.failed_status)});
    }
}

const char* cairo_version_string() { return ::cairo_version_string(); }

}  // namespace vellum
