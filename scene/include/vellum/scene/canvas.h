#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "vellum/scene/scene.h"
#include "vellum/text/font.h"
#include "vellum/text/shape.h"

namespace vellum {

/// How save_layer() composites its layer on the matching restore(). A struct so that further
/// compositing settings (blend modes) join it without changing the call.
struct LayerOptions {
    /// Multiplies the layer. Clamped to [0, 1]; NaN counts as 1. Default: 1.
    float opacity = 1.0f;
    /// Multiplies the layer by its alpha or luminance (scene.h's Mask). Its content is given in
    /// the coordinates of the canvas at save_layer() time: the current transform maps it, as it
    /// maps what is drawn. A mask with null or empty content hides the whole layer. Build one
    /// with a second Canvas: `Mask{kind, std::make_shared<Group>(other.finish().root)}`.
    /// Default: none.
    std::shared_ptr<const Mask> mask;
};

/// How draw_text() and measure_text() shape (text/shape.h's ShapeOptions without the size,
/// which they take as an argument).
struct TextOptions {
    /// Kerning (GPOS and the legacy kern table). Default: true.
    bool kerning = true;
    /// Standard and contextual ligatures. Default: true.
    bool ligatures = true;
    /// More OpenType features, e.g. {{"smcp", 1}, {"onum", 1}}, applied after kerning and
    /// ligatures so they can override them. Default: none.
    std::vector<text::FontFeature> features;
    /// Added after each character, user units. Default: 0.
    float letter_spacing = 0.0f;
    /// Added after each word separator, user units. Default: 0.
    float word_spacing = 0.0f;
    /// Default: kAuto (from the script).
    text::TextDirection direction = text::TextDirection::kAuto;
    /// BCP 47 language tag for language-specific forms; empty = HarfBuzz's default. Default: "".
    std::string language;
};

/// What measure_text() finds, in the text's own user units with the pen starting at (0, 0) on
/// the baseline, y down (not mapped by the canvas transform).
struct TextMetrics {
    /// Where the pen ends: the sum of the shaped advances along x. Default: 0.
    float advance = 0.0f;
    /// The tight bounds of the drawn glyph outlines. Empty when nothing has ink (spaces only,
    /// an empty text). Default: empty.
    Rect ink_bounds;
    /// The line box: from the pen start to its end along x (whichever is left), the font's
    /// ascent above the baseline to its descent below. Empty for an empty text. Default: empty.
    Rect logical_bounds;
};

/// A recording canvas, for C++ users who draw as they would with Cairo or Skia: state (the
/// transform and the clip) is saved and restored, transforms concatenate, clips intersect,
/// and each draw call appends to the scene; finish() hands the scene over for any Renderer.
///
///   Canvas canvas(200, 100);
///   canvas.translate(10, 10);
///   canvas.clip(circle);
///   canvas.fill(path, SolidPaint{Color{1, 0, 0, 1}});
///   canvas.draw_text("Hello", font, 24, {0, 40}, SolidPaint{});
///   Scene scene = canvas.finish();
///
/// How calls become the scene model: drawing is recorded in document coordinates, each node
/// wrapped in a Group carrying the current transform when that is not the identity; clip()
/// opens a Group whose clip is the path (an alpha Mask of it, under the transform at the time
/// of the call), holding everything drawn until the matching restore(); save_layer() opens a
/// Group with the layer's opacity and mask. Groups that end up empty are dropped.
///
/// A Canvas is one object per thread; the fonts, images and paths it records are shared
/// immutable values.
class Canvas {
  public:
    /// A canvas for a document of width × height user units.
    Canvas(float width, float height);

    /// Pushes the state: the transform and the clip. Each save() needs a restore().
    void save();
    /// Pushes the state and opens a layer composited with `opacity` on restore():
    /// save_layer(LayerOptions{opacity}).
    void save_layer(float opacity);
    /// Pushes the state and opens a layer composited as `options` say on restore().
    void save_layer(const LayerOptions& options);
    /// Pops the state pushed by the matching save() or save_layer(): the transform comes back,
    /// clips set since are undone, a layer is composited. Unbalanced calls are ignored.
    void restore();
    /// The number of save() and save_layer() calls not yet restored. 0 on a new canvas.
    std::size_t save_count() const { return saves_.size(); }

    void translate(float dx, float dy);
    void scale(float sx, float sy);
    /// Rotates by angle_rad, clockwise on screen.
    void rotate(float angle_rad);
    /// Post-multiplies t onto the current transform (t applies first).
    void concat(const Transform& t);
    /// The current transform, user space to document space.
    const Transform& transform() const;

    /// Intersects the clip with the interior of `path` under `rule`, the path mapped by the
    /// current transform (as Skia's clipPath and cairo_clip). Later calls intersect further;
    /// the matching restore() undoes it. An empty path clips everything out. Clip edges are
    /// antialiased as the renderer's mask layers are.
    void clip(const Path& path, FillRule rule = FillRule::kNonZero);

    /// Fills `path` with `paint` under `rule`.
    void fill(const Path& path, const Paint& paint, FillRule rule = FillRule::kNonZero);
    /// Strokes `path` with `paint` and `style` (dashes, caps and joins as StrokeStyle says).
    void stroke(const Path& path, const Paint& paint, const StrokeStyle& style);
    /// Appends a fully described shape.
    void draw(Shape shape);
    /// Appends a run of positioned glyphs (its outline as update_outline() made it).
    void draw(TextRun run);
    /// Appends any node (a Shape, a TextRun or a whole Group) under the current transform and
    /// clip.
    void draw(Node node);

    /// Shapes `utf8` with `font` (HarfBuzz: kerning, ligatures and `options.features`) at `size`
    /// user units per em and fills the glyphs with `paint`, the pen starting at `origin` on the
    /// baseline, under the current transform. Characters the font lacks draw nothing; a null
    /// font, an empty text or a size that is not > 0 draws nothing.
    void draw_text(std::string_view utf8, const text::FontPtr& font, float size, Point origin,
                   const Paint& paint, const TextOptions& options = {});
    /// The advance and bounds draw_text() with the same arguments would give, before the
    /// canvas transform and relative to the origin. Zero metrics for what draws nothing.
    static TextMetrics measure_text(std::string_view utf8, const text::FontPtr& font, float size,
                                    const TextOptions& options = {});

    /// Draws `image` (premultiplied) stretched over `dst`, user units, under the current
    /// transform, sampled as `sampling` says (kNearest; kBilinear; kSmooth: smoothed when
    /// minified, mipmapped or bicubic as the renderer chooses). The image's edge pixels are
    /// padded out to `dst`'s edges, so they stay sharp. A null or empty image, or an empty
    /// `dst`, draws nothing. Default sampling: kBilinear.
    void draw_image(std::shared_ptr<const Pixmap> image, const Rect& dst,
                    ImageFilter sampling = ImageFilter::kBilinear);

    /// Draws `scene`'s root group as a node under the current transform and clip: a document
    /// read with load_svg()/parse_svg() (svg/svg.h) placed into this one, at its own user
    /// units (scale() to fit it). The scene's width and height do not clip; clip() first to
    /// keep it inside its box.
    void draw_scene(const Scene& scene);

    /// The recorded scene; open saves are closed. The canvas is left empty.
    Scene finish();

  private:
    struct Frame {
        Transform transform;
        /// open_.size() when the frame was pushed: restore() closes the groups opened since.
        std::size_t open_groups = 0;
    };
    Group& current_group();
    /// Moves the innermost open group into its parent (dropped when it holds nothing).
    void close_group();

    Scene scene_;
    /// Open layer and clip groups, outermost first; scene_.root holds the outermost.
    std::vector<Group> open_;
    std::vector<Frame> saves_;
    Transform transform_;
};

}  // namespace vellum
