// Degenerate parts of a scene drop alone in the Cairo reference (issue #12): the rest of the
// document renders and a warning names the part with its position.

#include <memory>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "degenerate_scenes.h"
#include "vellum/cairo_ref/cairo_renderer.h"

namespace vellum {
namespace {

using test::kDegenerateAt;

Pixmap render(const Scene& scene, const RenderOptions& o) {
    Result<Pixmap> out = CairoRenderer().render(scene, o);
    EXPECT_TRUE(out.ok()) << (out.ok() ? "" : out.error().message);
    return out.ok() ? std::move(out).value() : Pixmap(o.width_px, o.height_px);
}

void expect_square_alone(const Pixmap& out) { EXPECT_EQ(test::square_alone_failure(out), ""); }

TEST(CairoDegenerate, OutOfRangeGroupIsLeftOutAloneWithItsPosition) {
    test::WarningLog log;
    expect_square_alone(render(test::out_of_range_group(), test::degenerate_options(log)));
    ASSERT_EQ(log.warnings.size(), 1u);
    EXPECT_EQ(log.warnings[0].source.line, kDegenerateAt.line);
    EXPECT_EQ(log.warnings[0].source.column, kDegenerateAt.column);
    EXPECT_NE(log.warnings[0].message.find("group left out"), std::string::npos)
        << log.warnings[0].message;
}

TEST(CairoDegenerate, NonFiniteGroupIsLeftOutAlone) {
    test::WarningLog log;
    expect_square_alone(render(test::non_finite_group(), test::degenerate_options(log)));
    ASSERT_EQ(log.warnings.size(), 1u);
    EXPECT_EQ(log.warnings[0].source.line, kDegenerateAt.line);
}

TEST(CairoDegenerate, SingularGroupDrawsNothingWithoutAWarning) {
    test::WarningLog log;
    expect_square_alone(render(test::singular_group(), test::degenerate_options(log)));
    EXPECT_TRUE(log.warnings.empty());
}

TEST(CairoDegenerate, TinyPatternTileDrawsItsAverage) {
    // Cairo failed the whole document "out of memory" here (pixman's matrix range).
    test::WarningLog log;
    const Pixmap out = render(test::tiny_pattern_tile(), test::degenerate_options(log));
    EXPECT_EQ(out.at(10, 10), (Rgba8{0, 0, 255, 255}));
    EXPECT_EQ(out.at(30, 30), (Rgba8{0, 255, 0, 255}));
    EXPECT_TRUE(log.warnings.empty());
}

// An image squeezed to a ten-millionth of a pixel: no rule foresees it, and pixman refuses
// its matrix, putting the context into an error state. The shape alone is left out, by the
// render-again-without-it net, with Cairo's reason and the position.
TEST(CairoDegenerate, ACairoErrorLeavesOutTheNodeThatCausedIt) {
    auto image = std::make_shared<Pixmap>(2, 2);
    for (int y = 0; y < 2; ++y) {
        for (int x = 0; x < 2; ++x) image->at(x, y) = Rgba8{255, 0, 0, 255};
    }
    ImagePaint paint;
    paint.image = image;
    paint.transform = Transform::scale(1e-8, 1e-8);
    paint.extend = Extend::kRepeat;
    test::WarningLog log;
    const Scene scene =
        test::with_square(test::degenerate_fill(test::degenerate_rect(20, 20, 20, 20), paint));
    const Pixmap out = render(scene, test::degenerate_options(log));
    EXPECT_EQ(out.at(10, 10), (Rgba8{0, 0, 255, 255}));
    ASSERT_EQ(log.warnings.size(), 1u);
    EXPECT_EQ(log.warnings[0].source.line, kDegenerateAt.line);
    EXPECT_NE(log.warnings[0].message.find("cairo"), std::string::npos) << log.warnings[0].message;
}

}  // namespace
}  // namespace vellum
