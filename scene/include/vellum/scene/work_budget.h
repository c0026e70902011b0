#pragma once

// A document-wide work budget (issue #6, hardening): the per-element caps (65536 segments a
// curve, 1e6 dashes a path, pattern tiles at twice the output) bound one element, but `use`
// multiplies elements, so 64 copies of a dashed circle under scale(2e9) could still take a
// renderer tens of seconds. estimate_work walks the scene once, as the renderers will, and
// estimates in device space what rendering will cost, without flattening or dashing anything;
// both renderers refuse a scene whose estimate passes RenderOptions::max_work.

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "vellum/base/result.h"
#include "vellum/scene/renderer.h"
#include "vellum/scene/scene.h"

namespace vellum {

/// The kinds of work estimate_work counts.
enum class WorkKind : std::uint8_t {
    kSegments,        ///< Polyline segments of flattened fills (and text outlines), device space.
    kDashSegments,    ///< Dashes cut from dashed strokes (dash.h's count, capped as it caps).
    kStrokeSegments,  ///< Segments of stroke outlines: both sides, caps and joins.
    kGlyphs,          ///< Glyphs of text runs.
    kTilePixels,      ///< Pattern tile pixels, sized as the renderers size tiles.
    kLayerPixels,     ///< Pixels of full-target layers (opacity, clip and mask layers).
    kImagePixels,     ///< Pixels of images painted (per use).
    /// Pixel cells the flattened edges of fills and stroke outlines cross within the target
    /// (the coverage accumulation's and the scan converter's work per edge).
    kEdgeCells,
};
/// The number of WorkKind enumerators.
inline constexpr std::size_t kWorkKindCount = 8;

/// A name for messages, plural ("dash segments"). Never null.
const char* work_kind_name(WorkKind kind);
/// The cost of one item of `kind` in work units, one unit being about the cost of one
/// flattened segment through a renderer (measured: work_budget.cpp). Always > 0.
double work_weight(WorkKind kind);

/// Estimated counts of each kind of work. Default: all zero.
struct WorkEstimate {
    std::array<double, kWorkKindCount> counts{};

    /// The count of `kind`.
    double count(WorkKind kind) const { return counts[static_cast<std::size_t>(kind)]; }
    /// Adds `n` items of `kind`.
    void add(WorkKind kind, double n) { counts[static_cast<std::size_t>(kind)] += n; }
    /// Adds every count of `other`, times `times`.
    void add(const WorkEstimate& other, double times = 1.0);
    /// The weighted sum of the counts, in work units.
    double total() const;
    /// The kind with the largest weighted share of total() (kSegments when all are zero).
    WorkKind dominant() const;
};

/// What estimate_work found.
struct WorkReport {
    /// The estimated counts (partial when `complete` is false).
    WorkEstimate estimate;
    /// False when the walk stopped early, far past the limit (see estimate_work).
    bool complete = true;
    /// The first item whose cost took the running total past the limit, described for a
    /// message ("a stroked path (dashed: 1.39e+05 dashes) of 6.94e+06 work units (mostly ...),
    /// over device box (...)"); empty when the total stayed within it or there was no limit.
    std::string first_over;
    /// The kind that item added most of. Meaningful only when first_over is not empty.
    WorkKind first_over_kind = WorkKind::kSegments;
    /// Where that item came from: the Node::source of the innermost node on the walk's path
    /// to it that has one (the shape, text run or group itself, else its nearest positioned
    /// ancestor; for content instanced by SVG `use`, the element inside the used content, not
    /// the `use`). Unknown when first_over is empty or no node on the path has a position
    /// (scenes built through the API). Default: unknown.
    SourcePos first_over_source;
};

/// Estimates what rendering `scene` with `options` costs, in device space: the transforms
/// with options.view, group layers, clip and mask contents, pattern contents per use (each
/// distinct tile walked once), text runs and images. Per curve it takes the flattener's own
/// estimate (flatten.h's quad/cubic_segment_estimate) capped as flatten() caps, per dashed
/// path dash.h's dash_count_bound (a path past kMaxDashes strokes solid, as dash_path leaves
/// it); shapes whose device bounds (grown by the stroke's reach) miss the target cost one unit,
/// as the renderers skip them. Linear in the scene's size; flattens and dashes nothing. With
/// `limit` > 0 it records the first item past it and stops once the total passes 64 × limit
/// (the answer is then "far over", and a hostile scene costs no more to reject). 0: no limit.
WorkReport estimate_work(const Scene& scene, const RenderOptions& options, double limit = 0.0);

/// The verdict on `report`, estimate_work's for `limit`: Ok when `limit` is 0, negative or
/// NaN, or the estimate is within it; else check_work_budget's error without the position
/// (for callers that name WorkReport::first_over_source their own way, as the CLI's
/// "FILE:LINE:COL: ..." does).
Status check_work_report(const WorkReport& report, double limit);

/// Ok when options.max_work is 0, negative or NaN, or the scene's estimate is within it; else
/// an ErrorCode::kLimit error: "the scene needs about 4.4e+08 units of work (mostly 4.3e+08
/// stroke outline segments), over the work limit of 2e+07; first past it: a stroked path
/// (dashed: ...) ..., at line 6, column 5", the position being WorkReport::first_over_source's
/// (left out when unknown). The renderers call it at the top of render (and render_to_png).
Status check_work_budget(const Scene& scene, const RenderOptions& options);

}  // namespace vellum
