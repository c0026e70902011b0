// Hit testing (scene/hit_test.h): the topmost visible node under a point, with fills by
// their rule, strokes by their outline, transforms, clips, masks and invisibility, on scenes
// whose answers follow from their geometry.

#include "vellum/scene/hit_test.h"

#include <gtest/gtest.h>

#include <memory>
#include <numbers>
#include <vector>

#include "../text/text_test_util.h"
#include "vellum/scene/canvas.h"
#include "vellum/vector/path_builder.h"

namespace vellum {
namespace {

std::shared_ptr<const Path> rect(float x, float y, float w, float h) {
    return std::make_shared<const Path>(
        PathBuilder().add_rect(Rect::from_xywh(x, y, w, h)).finish().value());
}

Node filled(std::shared_ptr<const Path> path, Color color = Color::black(),
            FillRule rule = FillRule::kNonZero) {
    Shape s;
    s.path = std::move(path);
    s.fill = FillStyle{SolidPaint{color}, rule, 1.0f};
    return Node{std::move(s)};
}

Node group(std::vector<Node> children, Transform t = {}) {
    Group g;
    g.transform = t;
    g.children = std::move(children);
    return Node{std::move(g)};
}

Scene scene_of(std::vector<Node> children) {
    Scene s;
    s.width = s.height = 100;
    s.root.children = std::move(children);
    return s;
}

std::shared_ptr<const Mask> mask_of(Mask::Kind kind, std::vector<Node> content) {
    auto g = std::make_shared<Group>();
    g->children = std::move(content);
    auto m = std::make_shared<Mask>();
    m->kind = kind;
    m->content = std::move(g);
    return m;
}

using Indices = std::vector<std::size_t>;

// The index path of what `point` hits, or {} for nothing (no real hit has an empty path).
Indices hit_path(const Scene& scene, Point point) {
    const std::optional<HitResult> hit = hit_test(scene, point);
    return hit ? hit->path : Indices{};
}

TEST(HitTest, EmptySceneAndMissesGiveNothing) {
    EXPECT_FALSE(hit_test(Scene{}, {0, 0}).has_value());
    const Scene s = scene_of({filled(rect(10, 10, 10, 10))});
    EXPECT_FALSE(hit_test(s, {5, 5}).has_value());
    EXPECT_FALSE(hit_test(s, {25, 15}).has_value());
}

TEST(HitTest, TopmostWins) {
    const Scene s = scene_of({filled(rect(0, 0, 60, 60)), filled(rect(40, 40, 60, 60))});
    EXPECT_EQ(hit_path(s, {50, 50}), (Indices{1}));  // Both hold it: the later one is on top.
    EXPECT_EQ(hit_path(s, {10, 10}), (Indices{0}));
    EXPECT_EQ(hit_path(s, {90, 90}), (Indices{1}));
    const std::optional<HitResult> hit = hit_test(s, {50, 50});
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->node, &s.root.children[1]);
    EXPECT_EQ(hit->part, HitPart::kFill);
}

TEST(HitTest, NestedGroupsAndTransforms) {
    // A unit square scaled by 10 and moved to (50, 0), inside a group rotated 90° about the
    // origin: (x, y) ↦ (−y, x), so the square lands on [−10, 0] × [50, 60].
    const Scene s = scene_of({filled(rect(0, 0, 100, 100)),
                              group({group({filled(rect(0, 0, 1, 1))},
                                           Transform::translate(50, 0) * Transform::scale(10, 10))},
                                    Transform::rotate(std::numbers::pi / 2))});
    EXPECT_EQ(hit_path(s, {-5, 55}), (Indices{1, 0, 0}));
    EXPECT_EQ(hit_path(s, {55, 5}), (Indices{0}));  // Where the square was before the rotation.
    EXPECT_EQ(hit_path(s, {-11, 55}), Indices{});
    const std::optional<HitResult> hit = hit_test(s, {-5, 55});
    ASSERT_TRUE(hit);
    const Point corner = hit->to_document.map({1, 1});
    EXPECT_NEAR(corner.x, -10, 1e-4);
    EXPECT_NEAR(corner.y, 60, 1e-4);
}

TEST(HitTest, EvenOddHolesLetThePointThrough) {
    PathBuilder b;
    b.add_rect(Rect::from_xywh(10, 10, 80, 80)).add_rect(Rect::from_xywh(30, 30, 40, 40));
    auto ring = std::make_shared<const Path>(b.finish().value());
    const Scene s =
        scene_of({filled(rect(45, 45, 10, 10)), filled(ring, Color::black(), FillRule::kEvenOdd)});
    EXPECT_EQ(hit_path(s, {50, 50}), (Indices{0}));  // Through the hole, onto the square below.
    EXPECT_EQ(hit_path(s, {35, 50}), Indices{});     // In the hole, nothing below.
    EXPECT_EQ(hit_path(s, {20, 50}), (Indices{1}));
    const Scene nonzero = scene_of({filled(rect(45, 45, 10, 10)), filled(ring)});
    EXPECT_EQ(hit_path(nonzero, {50, 50}), (Indices{1}));
}

TEST(HitTest, StrokesByHalfTheWidthInDocumentUnits) {
    // A horizontal line stroked 5 wide under scale(2): 5 document units each side of y = 40.
    Shape line;
    line.path = std::make_shared<const Path>(
        PathBuilder().move_to({0, 20}).line_to({50, 20}).finish().value());
    StrokeStyle style;
    style.width = 5;
    line.stroke = StrokeFill{SolidPaint{}, style, 1.0f};
    const Scene s = scene_of({group({Node{line}}, Transform::scale(2, 2))});
    for (const float dy : {-4.9f, 0.0f, 4.9f}) {
        const std::optional<HitResult> hit = hit_test(s, {50, 40 + dy});
        ASSERT_TRUE(hit) << dy;
        EXPECT_EQ(hit->part, HitPart::kStroke);
    }
    EXPECT_FALSE(hit_test(s, {50, 45.1f}));
    EXPECT_FALSE(hit_test(s, {50, 34.9f}));
    EXPECT_FALSE(hit_test(s, {100.5f, 40}));  // Past the butt end at x = 100.
}

TEST(HitTest, StrokeOverFillAndNoFillNoInterior) {
    Shape box;
    box.path = rect(20, 20, 60, 60);
    box.fill = FillStyle{SolidPaint{}, FillRule::kNonZero, 1.0f};
    StrokeStyle style;
    style.width = 10;
    box.stroke = StrokeFill{SolidPaint{}, style, 1.0f};
    const Scene both = scene_of({Node{box}});
    EXPECT_EQ(hit_test(both, {23, 50})->part, HitPart::kStroke);  // Inside, within the stroke.
    EXPECT_EQ(hit_test(both, {17, 50})->part, HitPart::kStroke);  // Outside, within it.
    EXPECT_EQ(hit_test(both, {50, 50})->part, HitPart::kFill);
    EXPECT_FALSE(hit_test(both, {14, 50}));
    box.fill.reset();
    const Scene outline = scene_of({Node{box}});
    EXPECT_FALSE(hit_test(outline, {50, 50}));  // pointer-events visiblePainted: no fill.
    EXPECT_TRUE(hit_test(outline, {23, 50}));
}

TEST(HitTest, ClipsHideWhatIsOutsideThem) {
    Group clipped;
    clipped.children.push_back(filled(rect(0, 0, 100, 100)));
    clipped.clip = mask_of(Mask::Kind::kAlpha, {filled(rect(0, 0, 50, 100))});
    const Scene s = scene_of({filled(rect(60, 0, 10, 10)), Node{clipped}});
    EXPECT_EQ(hit_path(s, {20, 5}), (Indices{1, 0}));
    EXPECT_EQ(hit_path(s, {65, 5}), (Indices{0}));  // Outside the clip: the shape below.
    EXPECT_EQ(hit_path(s, {80, 5}), Indices{});
    // A clip with no content hides everything; a clip's own clip nests.
    Group none = clipped;
    none.clip = std::make_shared<Mask>();
    EXPECT_EQ(hit_path(scene_of({Node{none}}), {20, 5}), Indices{});
    auto content = std::make_shared<Group>();
    content->children.push_back(filled(rect(0, 0, 50, 100)));
    content->clip = mask_of(Mask::Kind::kAlpha, {filled(rect(0, 0, 100, 50))});
    auto nested = std::make_shared<Mask>();
    nested->content = content;
    Group twice = clipped;
    twice.clip = nested;
    const Scene t = scene_of({Node{twice}});
    EXPECT_EQ(hit_path(t, {20, 20}), (Indices{0, 0}));
    EXPECT_EQ(hit_path(t, {20, 70}), Indices{});
    EXPECT_EQ(hit_path(t, {70, 20}), Indices{});
}

TEST(HitTest, ClipsFromCanvasFollowTheirTransform) {
    Canvas canvas(100, 100);
    canvas.translate(50, 0);
    canvas.clip(*rect(0, 0, 10, 10));
    canvas.translate(-50, 0);
    canvas.fill(*rect(0, 0, 100, 100), SolidPaint{});
    const Scene s = canvas.finish();
    EXPECT_TRUE(hit_test(s, {55, 5}));
    EXPECT_FALSE(hit_test(s, {5, 5}));
}

TEST(HitTest, InvisibleNodesAreIgnored) {
    const Node below = filled(rect(0, 0, 100, 100));
    Group faded;
    faded.opacity = 0;
    faded.children.push_back(filled(rect(0, 0, 100, 100)));
    EXPECT_EQ(hit_path(scene_of({below, Node{faded}}), {50, 50}), (Indices{0}));
    Shape clear = std::get<Shape>(filled(rect(0, 0, 100, 100)).item);
    clear.fill->opacity = 0;
    EXPECT_EQ(hit_path(scene_of({below, Node{clear}}), {50, 50}), (Indices{0}));
    EXPECT_EQ(
        hit_path(scene_of({below, filled(rect(0, 0, 100, 100), Color::transparent())}), {50, 50}),
        (Indices{0}));
    Shape empty_image = std::get<Shape>(filled(rect(0, 0, 100, 100)).item);
    empty_image.fill->paint = ImagePaint{};
    EXPECT_EQ(hit_path(scene_of({below, Node{empty_image}}), {50, 50}), (Indices{0}));
    // A singular transform draws nothing.
    EXPECT_EQ(
        hit_path(scene_of({below, group({filled(rect(0, 0, 100, 100))}, Transform::scale(0, 1))}),
                 {50, 50}),
        (Indices{0}));
}

TEST(HitTest, LuminanceMasksOfBlackHide) {
    const auto masked = [](Mask::Kind kind, Color c) {
        Group g;
        g.children.push_back(filled(rect(0, 0, 100, 100)));
        g.mask = mask_of(
            kind, {filled(rect(0, 0, 50, 100), Color::white()), filled(rect(0, 0, 20, 100), c)});
        return scene_of({Node{g}});
    };
    const Scene black = masked(Mask::Kind::kLuminance, Color::black());
    EXPECT_EQ(hit_path(black, {10, 5}), Indices{});        // Black on top: luminance 0.
    EXPECT_EQ(hit_path(black, {30, 5}), (Indices{0, 0}));  // White.
    EXPECT_EQ(hit_path(black, {70, 5}), Indices{});        // No mask content.
    // In an alpha mask the colour does not matter.
    EXPECT_EQ(hit_path(masked(Mask::Kind::kAlpha, Color::black()), {10, 5}), (Indices{0, 0}));
}

TEST(HitTest, GroupsTestedWithTheirOwnTransform) {
    Group g;
    g.transform = Transform::translate(100, 0);
    g.children.push_back(filled(rect(0, 0, 10, 10)));
    EXPECT_TRUE(hit_test(g, {105, 5}));
    EXPECT_FALSE(hit_test(g, {5, 5}));
}

TEST(HitTest, TextByItsGlyphOutlines) {
    VELLUM_REQUIRE_DEJAVU();
    const text::FontPtr font = text::testing::load_or_fail(text::testing::dejavu("DejaVuSans.ttf"));
    ASSERT_NE(font, nullptr);
    Canvas canvas(300, 100);
    canvas.draw_text("I I", font, 100, {0, 80}, SolidPaint{});
    const Scene s = canvas.finish();
    const TextMetrics i = Canvas::measure_text("I", font, 100);
    const float stem = 0.5f * (i.ink_bounds.left + i.ink_bounds.right);
    EXPECT_TRUE(hit_test(s, {stem, 50}));                     // In the first I's stem.
    EXPECT_FALSE(hit_test(s, {i.ink_bounds.right + 1, 50}));  // Beside it.
    EXPECT_FALSE(hit_test(s, {stem, 5}));                     // Above the cap height.
}

}  // namespace
}  // namespace vellum
