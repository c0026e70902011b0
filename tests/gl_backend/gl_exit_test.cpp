// A renderer that outlives the GL library's own exit handlers (issue #12, "a crash at exit"):
// held in a static made before the first context, so its destructor runs after OSMesa's exit
// handler freed the library's state. The process must still exit cleanly. The child runs with
// glibc told to overwrite freed memory at once (no per-thread cache), so a use after free
// crashes every time rather than once in thousands of runs (tools/stress_exit.py does the
// same over every test).

#include <cstdlib>
#include <memory>

#include <gtest/gtest.h>

#include "vellum/gl_backend/gl_renderer.h"
#include "vellum/vector/path_builder.h"

namespace vellum {
namespace {

// The shape of the fault: the holder's destructor registered before the first context is
// made, so it runs after the libraries' exit handlers.
[[noreturn]] void render_then_exit_with_a_late_static(GlContextKind kind) {
    static std::unique_ptr<GlRenderer> holder;  // constructed (empty) before any context
    auto made = GlRenderer::create(kind);
    if (!made) std::exit(0);  // no such context here: nothing to test
    holder = std::move(made.value());
    Scene scene;
    scene.width = scene.height = 16;
    Shape shape;
    shape.path =
        std::make_shared<const Path>(*PathBuilder().add_rect(Rect::from_xywh(2, 2, 8, 8)).finish());
    shape.fill = FillStyle{SolidPaint{Color{1, 0, 0, 1}}, FillRule::kNonZero, 1.0f};
    scene.root.children.push_back(Node{std::move(shape)});
    RenderOptions options;
    options.width_px = options.height_px = 16;
    if (!holder->render(scene, options)) std::exit(2);
    std::exit(0);  // the exit handlers and static destructors run here
}

class GlExit : public ::testing::TestWithParam<GlContextKind> {
  protected:
    void SetUp() override {
        // Re-executed children inherit the environment, and glibc reads it at start-up.
        GTEST_FLAG_SET(death_test_style, "threadsafe");
        setenv("GLIBC_TUNABLES", "glibc.malloc.perturb=165:glibc.malloc.tcache_count=0", 1);
    }
    void TearDown() override { unsetenv("GLIBC_TUNABLES"); }
};

TEST_P(GlExit, ARendererInAStaticMadeBeforeTheContextExitsCleanly) {
    EXPECT_EXIT(render_then_exit_with_a_late_static(GetParam()), ::testing::ExitedWithCode(0), "");
}

INSTANTIATE_TEST_SUITE_P(Contexts, GlExit,
                         ::testing::Values(GlContextKind::kOsMesa, GlContextKind::kEgl),
                         [](const ::testing::TestParamInfo<GlContextKind>& param) {
                             return param.param == GlContextKind::kEgl ? "Egl" : "OsMesa";
                         });

}  // namespace
}  // namespace vellum
