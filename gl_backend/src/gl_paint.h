#pragma once

// Paints in the GL backend (issue #4, docs/architecture.md §3): the CPU half writes one record per
// painted path into a frame-wide paint table (an RGBA32F texture, gl_paint_shader.h reads it), and
// the GL half uploads the table and the images of each chunk. Solid paint never comes here: it
// stays a flat vertex colour, so solid scenes run exactly as before.
//
// Record layout, in texels from its address h (what the vertex colour's r carries):
//   h+0  kind (1 linear, 2 radial, 3 sweep, 4 image, 5 hatch, 6 stipple), spread or extend,
//        stop count or filter (hatch: family count), flags (gradients: 1 dither, + 2 straight
//        stops, ColorInterpolation::kStraight)
//   h+1  row 0 of the device → paint space map (a, c, e) (the vertex shader maps each vertex;
//   h+2  row 1 (b, d, f)                                   the map is affine, so interpolation
//                                                          is exact)
//   h+3  linear: (gx, gy, g0) with t = gx·x + gy·y + g0
//        radial: (fx, fy, fr, dr), focal circle and radius change, normalised so the largest
//        length is 1 (float precision of the quadratic)
//        sweep: (cx, cy, start_deg, 1 / span_deg)
//        image: (layer, level of detail, top mip level, 0)
//   h+4  radial: (cdx, cdy, a, 1 if a ≈ 0: the linear case); image: (width, height) in pixels
//   h+5  gradients: offsets, four to a texel (padded with 2, past any t), then one colour
//        texel per stop: premultiplied, or straight with flag 2 (the shader premultiplies
//        after interpolating: one multiply, no branch).
// Hatch (kind 5), every constant in device space for the record's own device (a band's own
// translation, so render_to_png's bands agree); h+0's count is the families', but two family
// slots are written at least (the vertex shader copies both; a missing one has colour 0):
//   h+1  background, premultiplied
//   h+2+3k  family k: (gx, gy, u0, period) with the stripe phase u(q) = gx·qx + gy·qy + u0 in
//           periods at device point q (line centres at integer u; u0 reduced to [0, 1) in
//           double, so large coordinates keep their phase), period in device pixels
//   h+3+3k  (half width px, a, b, reach) with a ≥ b the |components| of the unit normal (the
//           pixel square's projection, unit_square_cdf) and reach = ((a + b) / 2 + half
//           width) / period (the stripes a footprint meets); a solid family (width ≥ spacing) has
//           half width = period / 2 and reach past kHatchMaxStripes, so it takes the mean, 1
//   h+4+3k  the family's colour, premultiplied
// Stipple (kind 6): h+1, h+2 device → paint space with its translation reduced mod 32 (the
// mask's period), h+3 the colour, h+4 the background (premultiplied), h+5…h+20 the mask, two
// rows a texel, 16 bits a channel (exact in float): (row 2j bits 31–16, bits 15–0, row 2j + 1
// bits 31–16, bits 15–0).
// Stops are evaluated in the shader rather than baked into a ramp texture: hard stops stay
// exact at any zoom, the semantics are sample_ramp's own (last stop at a shared offset), and
// 1,000 gradients cost ~10 texels each instead of 1,000 baked 1024-texel rows (16 MiB of
// RGBA32F a frame). Pad does not clamp t, as apply_spread does not: t < 0 takes the first stop
// even when several share offset 0 (Cairo and resvg do so too).
//
// llvmpipe runs both sides of every branch (masked lanes still fetch), so the costs are shaped
// for it: the record's constants are fetched per vertex into flat varyings (with up to four
// stops), not per fragment; the shader is specialised by the paint kinds a frame uses (kind
// bits in Plan::modes); and a chunk's images share one texture array (one fetch path, not one
// per sampler). render_bench's gradients1k fell from ~2,300 to ~300 ms with these (a loaded
// 2-core VM; Cairo ~300 ms in the same runs).

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "gl_api.h"
#include "gl_objects.h"
#include "vellum/base/result.h"
#include "vellum/fill/paint.h"
#include "vellum/image/pixmap.h"
#include "vellum/scene/renderer.h"
#include "vellum/vector/rect.h"
#include "vellum/vector/transform.h"

namespace vellum::gl {

/// A colour-using mode k (gl_plan.h's Mode) drawn with mode value k + this reads its colour
/// from the paint table at the address in the vertex colour's r (its a is the opacity)
/// instead of the vertex colour. Bits 16–23 of Plan::modes.
inline constexpr int kPaintedModeOffset = 16;
/// Paint kinds a chunk uses, bits kPaintKindShift + kind − 1 of Plan::modes for kinds 1–4
/// (hatch and stipple: kHatchBit, kStippleBit; no vertex has these mode values): the fragment
/// shader compiles only their code.
inline constexpr int kPaintKindShift = 24;
inline constexpr std::uint32_t kLinearBit = 1u << 24;
inline constexpr std::uint32_t kRadialBit = 1u << 25;
inline constexpr std::uint32_t kSweepBit = 1u << 26;
inline constexpr std::uint32_t kImageBit = 1u << 27;
inline constexpr std::uint32_t kSmoothImageBit = 1u << 28;  ///< Mipmapped images.
inline constexpr std::uint32_t kManyStopsBit = 1u << 29;    ///< Gradients of > 4 stops.
/// Hatches and stipples (kinds 5 and 6; bits 28 and 29 went to the flags above first). With
/// these all 32 bits of Plan::modes are taken: a further kind needs a wider field.
inline constexpr std::uint32_t kHatchBit = 1u << 30;
inline constexpr std::uint32_t kStippleBit = 1u << 31;
/// Images (and pattern tiles) one chunk can sample: the layers of one texture array.
inline constexpr int kImageSlots = 8;
/// The array's bytes at most (layers × widest × tallest × 4): a chunk whose images would pass
/// it ends first. One image alone may.
inline constexpr std::size_t kImageArrayBudget = std::size_t{128} << 20;
/// Images with a side beyond this are box-filtered down on the CPU first (GL's texture limit is
/// 16384 on llvmpipe and most GPUs; this also bounds one image's upload to 256 MiB).
inline constexpr int kMaxImageSide = 8192;
/// Texture units: the paint table, then the image array (units 0–5 are the renderer's).
inline constexpr int kPaintTableUnit = 6;
inline constexpr int kImageUnit = 7;
/// Texels a row of the paint table texture.
inline constexpr int kPaintTableWidth = 1024;
/// Largest pattern tile side in pixels: a tile bigger on the output is drawn at this size and
/// magnified (bilinear).
inline constexpr int kMaxTileSize = 4096;

/// The paint records of a frame, and the images the chunk being planned samples.
struct PaintTable {
    /// RGBA32F texels of every record so far this frame (not per chunk: a path split over two
    /// chunks keeps its address).
    std::vector<float> texels;
    /// The images of the current chunk, by slot (array layer); null slots are free.
    std::array<std::shared_ptr<const Pixmap>, kImageSlots> images;
    /// Paint kind bits (kLinearBit…) of this frame's records.
    std::uint32_t kinds = 0;
    /// Images too large for a texture and their downscaled copies, for this frame.
    std::vector<std::pair<std::shared_ptr<const Pixmap>, std::shared_ptr<const Pixmap>>> fitted;
    /// Slots sampled minified with ImageFilter::kSmooth: the renderer builds their mipmaps.
    std::uint32_t mip_slots = 0;
    /// Slots of the path being added: kept when a chunk ends in the middle of it.
    std::uint32_t open_slots = 0;

    /// For a new frame.
    void clear();
    /// After a chunk went to the renderer: frees every slot but the open path's.
    void end_chunk();
};

/// A pattern tile rendered for this frame, found by the pattern and the shape it paints: the
/// key is the pattern's own fields (before units are resolved), the bounds when a unit needs
/// them, and the linear part of user → device (a tile does not depend on the translation, so
/// the bands of render_to_png share it).
struct PatternTile {
    const Group* content = nullptr;  ///< ScenePattern::content, unresolved.
    Rect tile;                       ///< ScenePattern::tile, unresolved.
    Transform transform;             ///< ScenePattern::transform.
    PaintUnits units = PaintUnits::kUserSpace;
    PaintUnits content_units = PaintUnits::kUserSpace;
    Rect bounds;                        ///< The shape's bounds; empty when no unit depends on them.
    double a = 0, b = 0, c = 0, d = 0;  ///< Linear part of user → device.
    /// The tile as an image paint in user space (repeat, bilinear); null image when the tile
    /// could not be rendered.
    ImagePaint image;
};

/// The tiles of a frame (few: lookups are linear).
struct PatternTiles {
    std::vector<PatternTile> tiles;
};

/// Renders a tile's scene; the renderer's own render(), called before its frame starts.
using TileRenderFn =
    std::function<std::shared_ptr<const Pixmap>(const Scene&, const RenderOptions&)>;

/// Renders every ScenePattern tile `scene` uses under `options` into `tiles` (each distinct
/// pattern, shape bounds and device scale once), at its device size capped at kMaxTileSize.
void render_pattern_tiles(const Scene& scene, const RenderOptions& options,
                          const TileRenderFn& render, PatternTiles& tiles);

/// What a shape's paint turned into for the planner.
struct PaintRef {
    /// The flat premultiplied colour, or (address, 0, 0, opacity) when `painted`.
    PremulColor color;
    bool painted = false;
};

/// What add_paint did.
enum class AddPaint : std::uint8_t {
    kOk,         ///< `out` is set.
    kNothing,    ///< The paint draws nothing (SVG rules, degenerate geometry, no tile).
    kSlotsFull,  ///< The chunk has no free image slot: end the chunk and try again.
};

/// Writes the record of `paint` (fill or stroke opacity `opacity`) for a shape drawn with
/// user → device map `xf` and bounds `bounds` (objectBoundingBox units), or sets a flat colour
/// for a solid one.
AddPaint add_paint(PaintTable& table, const Paint& paint, float opacity, const Transform& xf,
                   const Rect& bounds, const RenderOptions& options, const PatternTiles* tiles,
                   PaintRef& out);

/// The GL half: the paint table texture and the chunk's image array. The array is made again
/// only when a chunk's slots hold other images than the last one's (it holds the pointers, so
/// they cannot be reused meanwhile).
class PaintTextures {
  public:
    /// For a new frame: drops the image cache and the uploaded part of the table.
    void begin_frame();
    /// Uploads what `table` gained since the last call and the slot images, and binds them to
    /// their units.
    Status bind(const Api& api, const PaintTable& table, int max_size);
    /// Deletes every texture (the context must be current; destroying the object does the
    /// same).
    void release();

  private:
    Status upload_and_bind(const Api& api, const PaintTable& table, int max_size);

    Object table_texture_;
    int table_rows_ = 0;        // rows allocated
    std::size_t uploaded_ = 0;  // texels uploaded this frame
    Object array_texture_;
    std::array<std::shared_ptr<const Pixmap>, kImageSlots> array_images_;  // its layers
    bool array_mipmapped_ = false;
};

/// Points the program's paint samplers at their units (after linking, program in use).
void set_paint_samplers(const Api& api, GLuint program);

}  // namespace vellum::gl
