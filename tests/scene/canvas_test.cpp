// The Canvas recording API: save/restore, transform concatenation, layers.

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "vellum/scene/canvas.h"
#include "vellum/vector/path_builder.h"

namespace vellum {
namespace {

Path unit_square() { return PathBuilder().add_rect(Rect::from_xywh(0, 0, 1, 1)).finish().value(); }

const SolidPaint kRed{Color{1, 0, 0, 1}};

// Every shape of a scene with the transform from its coordinates to the document's and the
// product of the opacities of the groups above it.
struct Placed {
    const Shape* shape;
    Transform to_document;
    float opacity;
};

void collect(const Group& g, const Transform& parent, float opacity, std::vector<Placed>& out) {
    const Transform t = parent * g.transform;
    for (const Node& n : g.children) {
        if (const auto* s = std::get_if<Shape>(&n.item)) {
            out.push_back({s, t, opacity * g.opacity});
        } else if (const auto* child = std::get_if<Group>(&n.item)) {
            collect(*child, t, opacity * g.opacity, out);
        }  // Canvas records no TextRun.
    }
}

std::vector<Placed> placed(const Scene& scene) {
    std::vector<Placed> out;
    collect(scene.root, Transform{}, 1.0f, out);
    return out;
}

void expect_maps(const Transform& t, Point from, Point to) {
    const Point p = t.map(from);
    EXPECT_NEAR(p.x, to.x, 1e-5f);
    EXPECT_NEAR(p.y, to.y, 1e-5f);
}

TEST(Canvas, UntransformedShapesStayFlat) {
    Canvas canvas(100, 50);
    canvas.fill(unit_square(), kRed, FillRule::kEvenOdd);
    const Scene scene = canvas.finish();
    EXPECT_EQ(scene.width, 100);
    EXPECT_EQ(scene.height, 50);
    ASSERT_EQ(scene.root.children.size(), 1u);
    const auto* shape = std::get_if<Shape>(&scene.root.children[0].item);
    ASSERT_NE(shape, nullptr);
    ASSERT_TRUE(shape->fill.has_value());
    EXPECT_EQ(shape->fill->rule, FillRule::kEvenOdd);
    EXPECT_FALSE(shape->stroke.has_value());
    EXPECT_EQ(*shape->path, unit_square());
}

TEST(Canvas, ConcatAppliesTheNewTransformFirst) {
    Canvas canvas(10, 10);
    canvas.translate(10, 0);
    canvas.scale(2, 2);  // Applies first: (1, 0) → (2, 0) → (12, 0).
    expect_maps(canvas.transform(), {1, 0}, {12, 0});
    canvas.fill(unit_square(), kRed);
    const Scene scene = canvas.finish();
    const auto shapes = placed(scene);
    ASSERT_EQ(shapes.size(), 1u);
    expect_maps(shapes[0].to_document, {1, 1}, {12, 2});
}

TEST(Canvas, RotateIsClockwiseOnScreen) {
    Canvas canvas(10, 10);
    canvas.rotate(std::numbers::pi_v<float> / 2);
    expect_maps(canvas.transform(), {1, 0}, {0, 1});
}

TEST(Canvas, RestoreBringsBackTheSavedTransform) {
    Canvas canvas(10, 10);
    canvas.translate(5, 5);
    canvas.save();
    canvas.scale(3, 3);
    canvas.fill(unit_square(), kRed);
    canvas.restore();
    EXPECT_EQ(canvas.transform(), Transform::translate(5, 5));
    canvas.fill(unit_square(), kRed);
    canvas.restore();  // Unbalanced: ignored.
    EXPECT_EQ(canvas.transform(), Transform::translate(5, 5));
    const auto shapes = placed(canvas.finish());
    ASSERT_EQ(shapes.size(), 2u);
    expect_maps(shapes[0].to_document, {1, 1}, {8, 8});
    expect_maps(shapes[1].to_document, {1, 1}, {6, 6});
    EXPECT_EQ(shapes[0].opacity, 1.0f);  // A plain save opens no layer.
}

TEST(Canvas, LayerCollectsItsShapesAndCompositesWithOpacity) {
    Canvas canvas(10, 10);
    canvas.fill(unit_square(), kRed);
    canvas.translate(2, 0);
    canvas.save_layer(0.5f);
    canvas.scale(2, 2);
    canvas.fill(unit_square(), kRed);
    StrokeStyle style;
    style.width = 3;
    canvas.stroke(unit_square(), kRed, style);
    canvas.restore();
    canvas.fill(unit_square(), kRed);
    const Scene scene = canvas.finish();

    ASSERT_EQ(scene.root.children.size(), 3u);
    const auto* layer = std::get_if<Group>(&scene.root.children[1].item);
    ASSERT_NE(layer, nullptr);
    EXPECT_FLOAT_EQ(layer->opacity, 0.5f);
    EXPECT_TRUE(layer->needs_layer());
    EXPECT_EQ(layer->children.size(), 2u);

    const auto shapes = placed(scene);
    ASSERT_EQ(shapes.size(), 4u);
    EXPECT_EQ(shapes[0].opacity, 1.0f);
    EXPECT_FLOAT_EQ(shapes[1].opacity, 0.5f);
    EXPECT_FLOAT_EQ(shapes[2].opacity, 0.5f);
    EXPECT_EQ(shapes[3].opacity, 1.0f);
    // The transform inside the layer is the canvas transform at drawing time.
    expect_maps(shapes[1].to_document, {1, 1}, {4, 2});
    ASSERT_TRUE(shapes[2].shape->stroke.has_value());
    EXPECT_EQ(shapes[2].shape->stroke->style.width, 3.0f);
    // After restore, the transform before save_layer applies again.
    expect_maps(shapes[3].to_document, {1, 1}, {3, 1});
}

TEST(Canvas, NestedLayersMultiplyOpacity) {
    Canvas canvas(10, 10);
    canvas.save_layer(0.5f);
    canvas.save();
    canvas.save_layer(0.5f);
    canvas.fill(unit_square(), kRed);
    const Scene scene = canvas.finish();  // Closes all three open frames.
    const auto shapes = placed(scene);
    ASSERT_EQ(shapes.size(), 1u);
    EXPECT_FLOAT_EQ(shapes[0].opacity, 0.25f);
}

TEST(Canvas, FinishLeavesAnEmptyCanvasOfTheSameSize) {
    Canvas canvas(30, 20);
    canvas.translate(1, 1);
    canvas.save_layer(0.5f);
    canvas.fill(unit_square(), kRed);
    const Scene first = canvas.finish();
    EXPECT_EQ(first.root.children.size(), 1u);
    EXPECT_TRUE(canvas.transform().is_identity());
    const Scene second = canvas.finish();
    EXPECT_TRUE(second.root.children.empty());
    EXPECT_EQ(second.width, 30);
    EXPECT_EQ(second.height, 20);
}

}  // namespace
}  // namespace vellum
