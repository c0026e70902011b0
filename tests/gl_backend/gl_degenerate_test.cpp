// The GL renderer on the degenerate scenes of tests/cairo_ref/degenerate_scenes.h (issue #12):
// it drops the same parts as the Cairo reference, for the same rule (scene/group_transform.h),
// with the same warnings, and draws the rest.

#include <memory>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "../cairo_ref/degenerate_scenes.h"
#include "gl_test_util.h"
#include "vellum/cairo_ref/cairo_renderer.h"

namespace vellum {
namespace {

using test::kDegenerateAt;

struct Rendered {
    Pixmap pixels;
    std::vector<RenderWarning> warnings;
};

Rendered render_with(Renderer& renderer, const Scene& scene) {
    test::WarningLog log;
    const RenderOptions o = test::degenerate_options(log);
    Result<Pixmap> out = renderer.render(scene, o);
    EXPECT_TRUE(out.ok()) << (out.ok() ? "" : out.error().message);
    return {out.ok() ? std::move(out).value() : Pixmap(o.width_px, o.height_px),
            std::move(log.warnings)};
}

// GL and Cairo on `scene`: the square drawn, the degenerate part left out by both, and the
// same warnings (GL may repeat one; compared without repeats).
void expect_both_drop(const Scene& scene, std::size_t warnings) {
    GlRenderer* gl = test::osmesa_renderer();
    ASSERT_NE(gl, nullptr);
    const Rendered g = render_with(*gl, scene);
    CairoRenderer cairo_renderer;
    const Rendered c = render_with(cairo_renderer, scene);
    EXPECT_EQ(test::square_alone_failure(g.pixels), "") << "GL";
    EXPECT_EQ(test::square_alone_failure(c.pixels), "") << "Cairo";
    ASSERT_EQ(c.warnings.size(), warnings);
    ASSERT_GE(g.warnings.size(), warnings);
    for (const RenderWarning& w : g.warnings) {
        EXPECT_EQ(w.source.line, kDegenerateAt.line);
        EXPECT_EQ(w.source.column, kDegenerateAt.column);
        if (!c.warnings.empty()) {
            EXPECT_EQ(w.message, c.warnings[0].message);
        }
    }
}

TEST(GlDegenerate, OutOfRangeGroupIsLeftOutAsByCairo) {
    expect_both_drop(test::out_of_range_group(), 1);
}

TEST(GlDegenerate, NonFiniteGroupIsLeftOutAsByCairo) {
    expect_both_drop(test::non_finite_group(), 1);
}

TEST(GlDegenerate, SingularGroupDrawsNothingWithoutAWarning) {
    expect_both_drop(test::singular_group(), 0);
}

TEST(GlDegenerate, TinyPatternTileDrawsItsAverageAsCairoDoes) {
    GlRenderer* gl = test::osmesa_renderer();
    ASSERT_NE(gl, nullptr);
    const Scene scene = test::tiny_pattern_tile();
    const Rendered g = render_with(*gl, scene);
    CairoRenderer cairo_renderer;
    const Rendered c = render_with(cairo_renderer, scene);
    for (const Rendered* r : {&g, &c}) {
        EXPECT_EQ(r->pixels.at(10, 10), (Rgba8{0, 0, 255, 255}));
        EXPECT_EQ(r->pixels.at(30, 30), (Rgba8{0, 255, 0, 255}));
        EXPECT_TRUE(r->warnings.empty());
    }
}

}  // namespace
}  // namespace vellum
