#pragma once

#include <vector>

#include "vellum/scene/scene.h"

namespace vellum {

/// A recording canvas, for C++ users who draw as they would with Cairo or Skia: state is
/// saved and restored, transforms concatenate, and each fill or stroke appends a Shape to the
/// scene. finish() hands the scene over.
///
///   Canvas canvas(200, 100);
///   canvas.translate(10, 10);
///   canvas.fill(path, SolidPaint{Color{1, 0, 0, 1}});
///   Scene scene = canvas.finish();
class Canvas {
  public:
    /// A canvas for a document of width × height user units.
    Canvas(float width, float height);

    /// Pushes the current transform. Each save() needs a restore().
    void save();
    /// Pushes the current transform and opens a layer composited with `opacity` on restore().
    void save_layer(float opacity);
    /// Pops the state pushed by the matching save() or save_layer(). Unbalanced calls are
    /// ignored.
    void restore();

    void translate(float dx, float dy);
    void scale(float sx, float sy);
    /// Rotates by angle_rad, clockwise on screen.
    void rotate(float angle_rad);
    /// Post-multiplies t onto the current transform (t applies first).
    void concat(const Transform& t);
    /// The current transform, user space to document space.
    const Transform& transform() const;

    /// Fills `path` with `paint` under `rule`.
    void fill(const Path& path, const Paint& paint, FillRule rule = FillRule::kNonZero);
    /// Strokes `path` with `paint` and `style`.
    void stroke(const Path& path, const Paint& paint, const StrokeStyle& style);
    /// Appends a fully described shape.
    void draw(Shape shape);

    /// The recorded scene; open saves are closed. The canvas is left empty.
    Scene finish();

  private:
    struct Frame {
        Group group;  // Collects children when this frame is a layer.
        Transform transform;
        bool is_layer = false;
    };
    Group& current_group();

    Scene scene_;
    std::vector<Frame> stack_;
    Transform transform_;
};

}  // namespace vellum
