// Fuzzes the whole document path a user's file takes: parse_svg, then a render of the scene
// with the Cairo reference at a small size (the renderer walks everything the parser built,
// so scene invariants the parser breaks show up here too). No fonts: text is skipped with a
// diagnostic, which keeps FreeType's own parser out of this target's budget.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "vellum/cairo_ref/cairo_renderer.h"
#include "vellum/svg/svg.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    auto doc = vellum::parse_svg(text);
    if (!doc.ok()) return 0;
    const vellum::Scene& scene = doc.value().scene;
    // 48 px on the long side: big enough for every code path, small enough for many
    // executions a second.
    constexpr float kSide = 48.0f;
    const float longest = std::max(scene.width, scene.height);
    // The parser keeps sizes finite; a non-finite one is a parser bug worth a report.
    if (!std::isfinite(longest)) std::abort();
    const double scale = longest > 0.0f ? static_cast<double>(kSide / longest) : 1.0;
    vellum::RenderOptions options;
    options.width_px =
        std::clamp(static_cast<int>(static_cast<double>(scene.width) * scale), 1, 48);
    options.height_px =
        std::clamp(static_cast<int>(static_cast<double>(scene.height) * scale), 1, 48);
    options.view = vellum::Transform::scale(scale, scale);
    vellum::CairoRenderer renderer;
    (void)renderer.render(scene, options);
    return 0;
}
