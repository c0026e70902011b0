#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "vellum/scene/renderer.h"

namespace vellum {

/// Which GL context the renderer runs on.
enum class GlContextKind : std::uint8_t {
    kOsMesa,  ///< Mesa's off-screen software GL; always there, no display. Default.
    kEgl,     ///< EGL on a GPU (device platform) or Mesa's surfaceless platform.
};

/// The OpenGL stencil-then-cover renderer (DESIGN.md §3).
class GlRenderer final : public Renderer {
public:
    /// Creates a context of `kind` and compiles the shaders. Errors: kGl with what failed.
    static Result<std::unique_ptr<GlRenderer>> create(GlContextKind kind = GlContextKind::kOsMesa);
    ~GlRenderer() override;

    Result<Pixmap> render(const Scene& scene, const RenderOptions& options) override;

    /// GL_RENDERER and GL_VERSION of the context, for reports.
    std::string description() const;

    struct Impl;

private:
    explicit GlRenderer(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace vellum
