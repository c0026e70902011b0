#pragma once

// The CPU half of the renderer: walks the scene, flattens every fill and stroke to device
// space, assigns paths to batches and writes all of a frame's geometry into one vertex array,
// with the draw ranges the GL half issues (gl_renderer.cpp). No GL calls here, so the batching
// and footprints are testable on their own.

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include "gl_paint.h"
#include "gl_text.h"
#include "vellum/scene/renderer.h"
#include "vellum/vector/flatten.h"
#include "vellum/vector/point.h"

namespace vellum::gl {

/// What the one shader does with a vertex's primitive (the `mode` attribute).
enum class Mode : std::uint8_t {
    kCoverNonZero = 0,    ///< Reads the float mask: min(|w|, 1) × colour.
    kCoverEvenOdd = 1,    ///< Reads the float mask: triangle wave of |w| × colour.
    kDirectTriangle = 2,  ///< Exact coverage of the triangle (a, b, c) × colour, no mask.
    kSolid = 3,           ///< Colour as is (stencil-mode cover, stencil writes).
    kComposite = 4,       ///< Layer texture × opacity (colour.a).
    kMaskArea = 5,        ///< Signed area of triangle (a, b, c) ∩ pixel, into the mask.
    kMaskClear = 6,       ///< Zero, into the mask (blending off).
    /// Coverage (R8, fill rule already applied on the CPU) from the atlas at pixel + (ax, ay)
    /// × colour.
    kAtlasCoverage = 7,
    /// Multiplies the target by the alpha of the finished layer (u_layer) under blend
    /// kMultiply: a clip or an alpha mask applied to the layer below it (gl_mask.h).
    kMaskAlpha = 8,
    /// As kMaskAlpha with luminance × alpha of the layer (scene.h's coefficients).
    kMaskLuminance = 9,
    /// Glyph coverage (R8) from the glyph atlas texture at pixel + (ax, ay) × colour: atlas
    /// text, one quad per glyph (gl_text.h).
    kGlyph = 10,
};

/// One vertex of the frame's single vertex buffer. The triangle (a, b, c) is the same on every
/// vertex of a primitive (read "flat" in the shader).
struct Vertex {
    float x = 0.0f, y = 0.0f;
    float ax = 0.0f, ay = 0.0f, bx = 0.0f, by = 0.0f, cx = 0.0f, cy = 0.0f;
    float r = 0.0f, g = 0.0f, b = 0.0f, a = 0.0f;
    float mode = 0.0f;
};

/// A run of vertices drawn as GL_TRIANGLES.
struct Range {
    std::uint32_t first = 0;
    std::uint32_t count = 0;
    bool empty() const { return count == 0; }
};

/// Paths whose device rectangles do not overlap (direct triangles excepted, see gl_plan.cpp),
/// drawn with one mask pass and one cover pass.
struct Batch {
    Range mask_clear;              ///< kMaskClear quads over each mask path's rectangle.
    Range mask_area;               ///< kMaskArea conservative triangle footprints.
    std::array<Range, 2> stencil;  ///< Fan triangles, by FillRule (stencil modes).
    Range cover_stencil;           ///< kSolid bounding quads, stencil test ≠ 0.
    Range cover;                   ///< Mask covers and direct triangles, in scene order.
    /// The Plan::pages entry uploaded into the atlas texture before this batch, or −1.
    int atlas_page = -1;
    /// The Plan::glyph_uploads entry written into the glyph texture before this batch, or −1.
    int glyph_upload = -1;
};

/// A page of the CPU mask atlas: CPU-accumulated coverage of many paths (fill rule applied,
/// quantised to 8 bits: the output is 8-bit anyway), shelf-packed, rows top-down, `width`
/// bytes a row, in Plan::atlas_buffers[index of the page]. Paths in the atlas need no batching
/// (their masks never share texels), so a whole segment covers in one draw. Texels between the
/// packed rectangles are never written nor read.
struct AtlasPage {
    int width = 0;
    int height = 0;
};

/// Atlas pages hold at most this many texels (16 MiB of R8), and are at least 4096 wide.
inline constexpr std::size_t kAtlasPageTexels = std::size_t{16} << 20;
inline constexpr int kAtlasMinWidth = 4096;

/// One step of a frame, in order.
struct Step {
    /// kApplyMask pops a layer holding a clip's or mask's content and multiplies the layer
    /// below by it (its `composite` quad is kMaskAlpha or kMaskLuminance).
    enum class Kind : std::uint8_t { kBatch, kPushLayer, kPopLayer, kApplyMask };
    Kind kind = Kind::kBatch;
    Batch batch;  ///< kBatch.
    /// kPopLayer, kApplyMask: the composite quad, over the rectangle drawn into the layer it
    /// composites (kPopLayer) or masks (kApplyMask); that layer is transparent elsewhere.
    Range composite;
};

/// Geometry of one batch while it is being collected (planner scratch, kept between frames so
/// its capacity is reused: page faults on fresh memory dominate planning on a VM).
struct BatchBuild {
    std::vector<Vertex> mask_clear, mask_area, stencil[2], cover_stencil, cover;
    void clear() {
        for (auto* v :
             {&mask_clear, &mask_area, &stencil[0], &stencil[1], &cover_stencil, &cover}) {
            v->clear();
        }
    }
};

/// Working memory of accumulate_coverage_u8, reused between paths and frames. `deltas` is all
/// zero between calls.
struct CoverageScratch {
    std::vector<double> deltas;
    std::vector<std::pair<int, int>> rows;
};

/// A frame's geometry and steps.
struct Plan {
    std::vector<Vertex> vertices;
    std::vector<Step> steps;
    std::vector<AtlasPage> pages;
    /// One buffer of kAtlasPageTexels bytes per atlas page, allocated uninitialised and kept
    /// between frames: only the rows a frame packs are ever touched, so an unused tail costs no
    /// page faults, and nothing is zeroed or moved as the atlas grows (it never reallocates).
    std::vector<std::unique_ptr<std::uint8_t[]>> atlas_buffers;
    /// The glyph atlas of atlas text (gl_text.h), kept between frames as the renderer keeps the
    /// glyph texture it mirrors; made by build_plan on first use.
    std::unique_ptr<GlyphCache> glyphs;
    /// Glyph page rectangles to write into the glyph texture, by Batch::glyph_upload (the
    /// chunk's, with a sink).
    std::vector<GlyphUpload> glyph_uploads;
    /// Widest and tallest atlas page of the plan (of the chunk, with a sink), 0 when none.
    int atlas_width = 0;
    int atlas_height = 0;
    /// Deepest layer nesting (0 when no group needs a layer).
    int max_layer_depth = 0;
    /// Whether any step uses the float mask (the mask texture is made only then).
    bool uses_mask = false;
    /// The Modes the plan's vertices use (the chunk's, with a sink), bit k for Mode k: the
    /// renderer compiles a fragment shader for just these.
    std::uint32_t modes = 0;
    /// Paint records (frame-wide) and the chunk's images for the painted modes (gl_paint.h).
    PaintTable paints;
    /// Planner scratch (see BatchBuild); not part of the result.
    std::vector<BatchBuild> scratch;
    FlatPath scratch_flat;
    CoverageScratch scratch_coverage;
    std::vector<std::pair<int, int>> scratch_spans;
    /// A band's columns of coverage OR'ed over its rows (gl_plan.cpp cover_blocks); scratch.
    std::vector<std::uint8_t> scratch_columns;
    /// Atlas text's 4 × 4 blocks in use (gl_plan.cpp); scratch reused between frames.
    std::vector<std::uint8_t> scratch_blocks;
    /// Atlas text's glyph quads of the run being planned; scratch reused between frames.
    std::vector<GlyphQuad> scratch_glyph_quads;
};

/// The stencil's low 7 bits count winding (bit 7 is reserved for clipping), modulo 128: a point
/// inside 128 same-direction contours would read as outside. So a nonzero path whose |winding|
/// bound (gl_plan.cpp) exceeds this goes through the float mask, which has no limit. (Even-odd
/// needs only the parity bit: no limit.)
inline constexpr int kMaxStencilWinding = 127;

/// Accumulates the exact signed area coverage (∫ winding over each pixel) of the closed
/// polygons in `flat` over the pixel rectangle [x0, x0 + width) × [y0, y0 + height), on the CPU:
/// per edge and row, the area right of the edge goes into a delta buffer whose prefix sum along
/// the row is the winding integral (the font-rs accumulation, R. Levien 2016; idea only). Used
/// for every mask on software GL (PlanConfig::cpu_mask), and elsewhere where a GPU fan would
/// touch far more pixels than the path's rectangle (a 10,000-point star whose fan triangles
/// each span the disc). `winding` receives height rows of width values, `stride` floats apart;
/// `scratch` is reused working memory. When `spans` is given it receives, per row, the half-open
/// column range [first, last) holding every non-zero winding ({0, 0} for an empty row), so the
/// cover can skip the empty parts of the rectangle.
/// `scratch` must be all zero on entry (a fresh vector is) and is left all zero: each row is
/// cleared as its prefix sum reads it, so no per-path clear of the whole rectangle is needed.
void accumulate_coverage(const FlatPath& flat, int x0, int y0, int width, int height,
                         std::vector<double>& scratch, float* winding, std::size_t stride,
                         std::vector<std::pair<int, int>>* spans = nullptr);

/// accumulate_coverage with `rule` applied on the CPU: writes 8-bit coverage, round(255 ·
/// min(|w|, 1)) for nonzero or round(255 · triangle wave of |w|) for even-odd, and spans of
/// the non-zero coverage bytes. Same scratch contract.
void accumulate_coverage_u8(const FlatPath& flat, FillRule rule, int x0, int y0, int width,
                            int height, CoverageScratch& scratch, std::uint8_t* coverage,
                            std::size_t stride, std::vector<std::pair<int, int>>* spans = nullptr);

/// The triangle (a, b, c) with each edge pushed outwards by 0.5·(|nx| + |ny|): a 3-point
/// conservative footprint (it holds triangle_footprint's polygon). Returns 0 for a degenerate
/// triangle or one whose pushed corners move more than 3 px (sharp angles), else 3.
int dilated_triangle(Point a, Point b, Point c, Point (&out)[8]);

/// How the planner draws the analytic mask.
struct PlanConfig {
    /// Accumulate every analytic mask on the CPU (accumulate_coverage) and upload it, instead
    /// of rasterising fan-triangle footprints: the faster choice on software GL (llvmpipe),
    /// where each footprint vertex and fragment costs CPU anyway. Paths whose fan would cover
    /// many times their rectangle use the CPU either way. Default: false.
    bool cpu_mask = false;
    /// The frame's pattern tiles (gl_paint.h), rendered before planning. Null: patterns draw
    /// nothing. Default: null.
    const PatternTiles* tiles = nullptr;
    /// Side of the glyph atlas page of atlas text, px (gl_text.h; tests shrink it to make
    /// "atlas full" happen). Default: kGlyphPageSize.
    int glyph_page_size = kGlyphPageSize;
    /// Software GL (cpu_mask): consecutive atlas text runs of one opaque colour compose into
    /// one strip of coverage, shaded once where their boxes overlap (gl_plan.cpp TextStrip);
    /// false gives each run its own (tests and text_bench compare the two). Default: true.
    bool merge_text_runs = true;
};

/// Receives a frame's plan segment by segment (see build_plan).
using SegmentSink = std::function<void(Plan&)>;

/// With a sink, a segment also ends after this many vertices, and atlas pages hold at most
/// kSinkAtlasRows rows: the GL half then draws (and llvmpipe rasterises, on its own threads)
/// one chunk while the next is planned, and memory stays bounded by a chunk (~4 MiB of atlas,
/// ~3 MiB of vertices) instead of growing with the scene.
inline constexpr std::size_t kSinkSegmentVertices = std::size_t{1} << 16;
inline constexpr int kSinkAtlasRows = 1024;

/// Builds the frame for `scene` under `options` (size, view, AA, tolerance). Without a sink
/// the whole frame ends in `plan`. With one, `sink(plan)` is called after each segment with
/// `plan` holding only the steps, vertices and atlas pages not yet passed on (ranges and page
/// indices relative to those), which build_plan then clears; max_layer_depth and uses_mask
/// accumulate over the frame, and the plan is empty of steps on return.
void build_plan(const Scene& scene, const RenderOptions& options, Plan& plan,
                const PlanConfig& config = {}, const SegmentSink& sink = {});

/// The conservative footprint of triangle (a, b, c): every pixel square that meets the
/// triangle has its centre inside the returned convex polygon (≤ 7 points; empty for a
/// degenerate triangle). It is the triangle's Minkowski sum with the pixel square: the edges
/// pushed out by 0.5·(|nx| + |ny|) intersected with the bbox grown by 0.5. Writes the polygon
/// into `out` and returns its point count (0 for a zero-area triangle).
int triangle_footprint(Point a, Point b, Point c, Point (&out)[8]);

}  // namespace vellum::gl
