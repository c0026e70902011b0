// The Canvas recording API: save/restore, transform concatenation, layers, clips, masks,
// text, images and scenes as nodes. What the recorded scenes look like when rendered is
// tests/gl_backend/gl_canvas_test.cpp's part.

#include <hb.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../text/text_test_util.h"
#include "vellum/scene/canvas.h"
#include "vellum/vector/path_builder.h"

namespace vellum {
namespace {

Path unit_square() { return PathBuilder().add_rect(Rect::from_xywh(0, 0, 1, 1)).finish().value(); }

const SolidPaint kRed{Color{1, 0, 0, 1}};

// A mask over a drawn node, with the transform of the masked group's coordinates.
struct PlacedMask {
    const Mask* mask;
    Transform group_to_document;
};

// Every shape (or text run) of a scene with the transform from its coordinates to the
// document's, the product of the opacities of the groups above it, and their clips and masks.
struct Placed {
    const Shape* shape;
    const TextRun* text;
    Transform to_document;
    float opacity;
    std::vector<PlacedMask> clips;
    std::vector<PlacedMask> masks;

    // True when every clip above holds `p` (document coordinates): some shape of each clip's
    // content contains it. Clip contents made by Canvas are shapes under one group.
    bool clip_holds(Point p) const {
        for (const PlacedMask& c : clips) {
            if (c.mask->content == nullptr) return false;
            const Transform t = c.group_to_document * c.mask->content->transform;
            bool in = false;
            for (const Node& n : c.mask->content->children) {
                const auto* s = std::get_if<Shape>(&n.item);
                const std::optional<Transform> back = t.inverted();
                if (s != nullptr && back && s->path->contains(back->map(p), s->fill->rule)) {
                    in = true;
                }
            }
            if (!in) return false;
        }
        return true;
    }
};

void collect(const Group& g, const Transform& parent, const Placed& above,
             std::vector<Placed>& out) {
    Placed here = above;
    here.to_document = parent * g.transform;
    here.opacity *= g.opacity;
    if (g.clip) here.clips.push_back({g.clip.get(), here.to_document});
    if (g.mask) here.masks.push_back({g.mask.get(), here.to_document});
    for (const Node& n : g.children) {
        if (const auto* s = std::get_if<Shape>(&n.item)) {
            out.push_back(here);
            out.back().shape = s;
        } else if (const auto* r = std::get_if<TextRun>(&n.item)) {
            out.push_back(here);
            out.back().text = r;
        } else if (const auto* child = std::get_if<Group>(&n.item)) {
            collect(*child, here.to_document, here, out);
        }
    }
}

std::vector<Placed> placed(const Scene& scene) {
    std::vector<Placed> out;
    collect(scene.root, Transform{}, Placed{nullptr, nullptr, Transform{}, 1.0f, {}, {}}, out);
    return out;
}
// The result points into the scene: a temporary one would leave it dangling.
std::vector<Placed> placed(const Scene&& scene) = delete;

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
    const Scene scene = canvas.finish();
    const auto shapes = placed(scene);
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

Path rect(float x, float y, float w, float h) {
    return PathBuilder().add_rect(Rect::from_xywh(x, y, w, h)).finish().value();
}

TEST(CanvasClip, IntersectsUnderTheTransformAndRestoreUndoesIt) {
    Canvas canvas(100, 100);
    canvas.save();
    canvas.translate(10, 0);
    canvas.clip(rect(0, 0, 50, 50));   // Document [10, 60] × [0, 50].
    canvas.clip(rect(25, 0, 50, 50));  // Document [35, 85]: the intersection is [35, 60].
    canvas.fill(rect(-100, -100, 300, 300), kRed);
    canvas.restore();
    canvas.fill(rect(-100, -100, 300, 300), kRed);
    const Scene scene = canvas.finish();
    const auto shapes = placed(scene);
    ASSERT_EQ(shapes.size(), 2u);
    EXPECT_EQ(shapes[0].clips.size(), 2u);
    EXPECT_TRUE(shapes[0].clip_holds({40, 10}));
    EXPECT_TRUE(shapes[0].clip_holds({59, 49}));
    EXPECT_FALSE(shapes[0].clip_holds({20, 10}));  // In the first clip only.
    EXPECT_FALSE(shapes[0].clip_holds({70, 10}));  // In the second only.
    EXPECT_FALSE(shapes[0].clip_holds({40, 60}));
    // After restore the clip is gone.
    EXPECT_TRUE(shapes[1].clips.empty());
    EXPECT_EQ(canvas.save_count(), 0u);
}

TEST(CanvasClip, StaysWhereItWasSetWhenTheTransformMovesOn) {
    Canvas canvas(100, 100);
    canvas.clip(rect(0, 0, 20, 20), FillRule::kEvenOdd);
    canvas.translate(50, 50);
    canvas.scale(4, 4);
    canvas.fill(unit_square(), kRed);
    const Scene scene = canvas.finish();
    const auto shapes = placed(scene);
    ASSERT_EQ(shapes.size(), 1u);
    EXPECT_TRUE(shapes[0].clip_holds({10, 10}));
    EXPECT_FALSE(shapes[0].clip_holds({52, 52}));  // Where the square is: clipped out.
    expect_maps(shapes[0].to_document, {1, 1}, {54, 54});
    const Mask& clip = *shapes[0].clips[0].mask;
    EXPECT_EQ(clip.kind, Mask::Kind::kAlpha);
    const auto& clip_shape = std::get<Shape>(clip.content->children.at(0).item);
    EXPECT_EQ(clip_shape.fill->rule, FillRule::kEvenOdd);
}

TEST(CanvasClip, AnEmptyPathClipsEverythingOut) {
    Canvas canvas(10, 10);
    canvas.clip(Path{});
    canvas.fill(unit_square(), kRed);
    const Scene scene = canvas.finish();
    const auto shapes = placed(scene);
    ASSERT_EQ(shapes.size(), 1u);
    EXPECT_FALSE(shapes[0].clip_holds({0.5f, 0.5f}));
}

TEST(CanvasClip, InsideALayerIsUndoneWithIt) {
    Canvas canvas(100, 100);
    canvas.save_layer(0.5f);
    canvas.clip(rect(0, 0, 10, 10));
    canvas.save();
    canvas.clip(rect(0, 0, 5, 5));
    canvas.restore();  // Undoes the second clip only.
    canvas.fill(unit_square(), kRed);
    canvas.restore();
    canvas.fill(unit_square(), kRed);
    const Scene scene = canvas.finish();
    const auto shapes = placed(scene);
    ASSERT_EQ(shapes.size(), 2u);
    EXPECT_EQ(shapes[0].clips.size(), 1u);
    EXPECT_TRUE(shapes[0].clip_holds({8, 8}));
    EXPECT_FLOAT_EQ(shapes[0].opacity, 0.5f);
    EXPECT_TRUE(shapes[1].clips.empty());
    EXPECT_EQ(shapes[1].opacity, 1.0f);
}

TEST(CanvasLayer, MaskIsPlacedByTheTransformAtSaveLayer) {
    auto content = std::make_shared<Group>();
    Shape s;
    s.path = std::make_shared<const Path>(unit_square());
    s.fill = FillStyle{SolidPaint{Color::white()}, FillRule::kNonZero, 1.0f};
    content->children.push_back(Node{s});
    auto mask = std::make_shared<Mask>();
    mask->kind = Mask::Kind::kLuminance;
    mask->content = content;

    Canvas canvas(100, 100);
    canvas.translate(10, 20);
    canvas.scale(2, 2);
    canvas.save_layer(LayerOptions{0.25f, mask});
    canvas.fill(unit_square(), kRed);
    canvas.restore();
    const Scene scene = canvas.finish();
    const auto shapes = placed(scene);
    ASSERT_EQ(shapes.size(), 1u);
    EXPECT_FLOAT_EQ(shapes[0].opacity, 0.25f);
    ASSERT_EQ(shapes[0].masks.size(), 1u);
    const PlacedMask& m = shapes[0].masks[0];
    EXPECT_EQ(m.mask->kind, Mask::Kind::kLuminance);
    // The mask's unit square lands where the layer's unit square does: (1, 1) → (12, 22).
    const Transform to_doc = m.group_to_document * m.mask->content->transform;
    const auto& inner = std::get<Group>(m.mask->content->children.at(0).item);
    expect_maps(to_doc * inner.transform, {1, 1}, {12, 22});
    expect_maps(shapes[0].to_document, {1, 1}, {12, 22});
}

TEST(CanvasLayer, OpacityIsClampedAndEmptyLayersAreDropped) {
    const float cases[][2] = {{2.0f, 1.0f}, {-1.0f, 0.0f}, {NAN, 1.0f}, {0.5f, 0.5f}};
    for (const auto& c : cases) {
        Canvas canvas(10, 10);
        canvas.save_layer(c[0]);
        canvas.fill(unit_square(), kRed);
        const Scene scene = canvas.finish();
        const auto shapes = placed(scene);
        ASSERT_EQ(shapes.size(), 1u);
        EXPECT_FLOAT_EQ(shapes[0].opacity, c[1]) << c[0];
    }
    Canvas canvas(10, 10);
    canvas.save_layer(0.5f);
    canvas.clip(unit_square());
    EXPECT_EQ(canvas.save_count(), 1u);
    canvas.restore();
    EXPECT_TRUE(canvas.finish().root.children.empty());
}

TEST(CanvasImage, StretchesTheImageOverTheRectangle) {
    auto image = std::make_shared<const Pixmap>(4, 2);
    Canvas canvas(100, 100);
    canvas.translate(5, 0);
    canvas.draw_image(image, Rect::from_xywh(10, 20, 40, 10), ImageFilter::kNearest);
    canvas.draw_image(nullptr, Rect::from_xywh(0, 0, 10, 10));
    canvas.draw_image(image, Rect::from_xywh(0, 0, 0, 10));
    const Scene scene = canvas.finish();
    const auto shapes = placed(scene);
    ASSERT_EQ(shapes.size(), 1u);
    const auto& paint = std::get<ImagePaint>(shapes[0].shape->fill->paint);
    EXPECT_EQ(paint.image, image);
    EXPECT_EQ(paint.filter, ImageFilter::kNearest);
    EXPECT_EQ(paint.extend, Extend::kPad);
    // Image corners onto the rectangle's, then the canvas transform.
    expect_maps(shapes[0].to_document * paint.transform, {0, 0}, {15, 20});
    expect_maps(shapes[0].to_document * paint.transform, {4, 2}, {55, 30});
    EXPECT_EQ(shapes[0].shape->path->tight_bounds(), Rect::from_xywh(10, 20, 40, 10));
}

TEST(CanvasScene, IsDrawnAsANodeUnderTheTransformAndClip) {
    Canvas inner(20, 20);
    inner.translate(1, 0);
    inner.fill(unit_square(), kRed);
    inner.fill(unit_square(), kRed);
    const Scene doc = inner.finish();

    Canvas canvas(100, 100);
    canvas.clip(rect(0, 0, 50, 50));
    canvas.scale(10, 10);
    canvas.draw_scene(doc);
    const Scene scene = canvas.finish();
    const auto shapes = placed(scene);
    ASSERT_EQ(shapes.size(), 2u);
    for (const Placed& p : shapes) {
        expect_maps(p.to_document, {1, 1}, {20, 10});
        EXPECT_EQ(p.clips.size(), 1u);
    }
}

// Text: DejaVu Sans (fonts-dejavu-core); skipped without it.
class CanvasText : public ::testing::Test {
  protected:
    void SetUp() override {
        VELLUM_REQUIRE_DEJAVU();
        font_ = text::testing::load_or_fail(text::testing::dejavu("DejaVuSans.ttf"));
        ASSERT_NE(font_, nullptr);
    }
    // HarfBuzz's own advances for `utf8` with default features, × size / upem: what
    // measure_text must agree with, computed without Vellum's shaper.
    double harfbuzz_advance(const std::string& utf8, float size) const {
        hb_buffer_t* buffer = hb_buffer_create();
        hb_buffer_add_utf8(buffer, utf8.data(), static_cast<int>(utf8.size()), 0, -1);
        hb_buffer_guess_segment_properties(buffer);
        hb_shape(static_cast<hb_font_t*>(font_->native_hb_font()), buffer, nullptr, 0);
        unsigned count = 0;
        const hb_glyph_position_t* pos = hb_buffer_get_glyph_positions(buffer, &count);
        double sum = 0;
        for (unsigned i = 0; i < count; ++i) sum += pos[i].x_advance;
        hb_buffer_destroy(buffer);
        return sum * double{size} / font_->units_per_em();
    }
    text::FontPtr font_;
};

TEST_F(CanvasText, AdvanceIsHarfBuzzsSumScaled) {
    for (const std::string s : {"Hello, world", "AVATAR", "office", "fi"}) {
        const TextMetrics m = Canvas::measure_text(s, font_, 37.0f);
        EXPECT_NEAR(m.advance, harfbuzz_advance(s, 37.0f), 1e-3) << s;
    }
}

TEST_F(CanvasText, KerningMakesAVNarrower) {
    const float av = Canvas::measure_text("AV", font_, 100).advance;
    const float a = Canvas::measure_text("A", font_, 100).advance;
    const float v = Canvas::measure_text("V", font_, 100).advance;
    EXPECT_LT(av, a + v - 1.0f);  // DejaVu kerns AV by about 0.07 em.
    TextOptions no_kern;
    no_kern.kerning = false;
    EXPECT_NEAR(Canvas::measure_text("AV", font_, 100, no_kern).advance, a + v, 1e-3);
}

TEST_F(CanvasText, FeaturesReachTheShaper) {
    // DejaVu Sans has an fi ligature: one glyph with liga on, two with it off by feature.
    const auto glyph_count = [&](const TextOptions& o) {
        Canvas canvas(100, 100);
        canvas.draw_text("fi", font_, 20, {0, 20}, kRed, o);
        const Scene scene = canvas.finish();
        const auto shapes = placed(scene);
        return shapes.size() == 1 && shapes[0].text != nullptr ? shapes[0].text->glyphs.size()
                                                               : std::size_t{0};
    };
    if (!font_->glyph_for(U'\uFB01')) GTEST_SKIP() << "no fi ligature in this DejaVu Sans";
    EXPECT_EQ(glyph_count({}), 1u);
    TextOptions off;
    off.features = {{"liga", 0}};
    EXPECT_EQ(glyph_count(off), 2u);
}

TEST_F(CanvasText, RecordsAFilledRunUnderTheTransform) {
    Canvas canvas(200, 100);
    canvas.translate(10, 0);
    canvas.draw_text("Hi", font_, 50, {5, 60}, kRed);
    canvas.draw_text("", font_, 50, {5, 60}, kRed);
    canvas.draw_text("Hi", nullptr, 50, {5, 60}, kRed);
    canvas.draw_text("Hi", font_, 0, {5, 60}, kRed);
    const Scene scene = canvas.finish();
    const auto shapes = placed(scene);
    ASSERT_EQ(shapes.size(), 1u);
    const TextRun* run = shapes[0].text;
    ASSERT_NE(run, nullptr);
    ASSERT_EQ(run->glyphs.size(), 2u);
    EXPECT_EQ(run->size_px, 50);
    EXPECT_EQ(run->glyphs[0].position, (Point{5, 60}));
    ASSERT_TRUE(run->fill.has_value());
    EXPECT_EQ(std::get<SolidPaint>(run->fill->paint), kRed);
    ASSERT_NE(run->outline, nullptr);
    expect_maps(shapes[0].to_document, {5, 60}, {15, 60});
}

TEST_F(CanvasText, BoundsHoldTheInkAndTheLineBox) {
    const TextMetrics h = Canvas::measure_text("H", font_, 100);
    const text::FontMetrics fm = font_->metrics(100);
    // "H" sits on the baseline, cap height 0.73 em, inside its advance.
    EXPECT_NEAR(h.ink_bounds.bottom, 0, 0.01);
    EXPECT_NEAR(h.ink_bounds.top, -72.9, 0.5);
    EXPECT_GT(h.ink_bounds.left, 0);
    EXPECT_LT(h.ink_bounds.right, h.advance);
    EXPECT_EQ(h.logical_bounds, Rect::from_ltrb(0, -fm.ascent_px, h.advance, fm.descent_px));
    const TextMetrics space = Canvas::measure_text("  ", font_, 100);
    EXPECT_GT(space.advance, 0);
    EXPECT_TRUE(space.ink_bounds.is_empty());
    const TextMetrics none = Canvas::measure_text("", font_, 100);
    EXPECT_EQ(none.advance, 0);
    EXPECT_TRUE(none.logical_bounds.is_empty());
}

}  // namespace
}  // namespace vellum
