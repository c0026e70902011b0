#pragma once

#include <cstddef>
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

/// The OpenGL stencil-then-cover renderer (docs/architecture.md §3).
///
/// Threads: one thread at a time per renderer (each call makes its own context current on the
/// calling thread); separate renderers, each with its own context, render on separate threads
/// at once (tests/gl_backend/threads_test.cpp).
class GlRenderer final : public Renderer {
  public:
    /// Creates a context of `kind` and compiles the shaders. Errors: kGl with what failed.
    static Result<std::unique_ptr<GlRenderer>> create(GlContextKind kind = GlContextKind::kOsMesa);
    ~GlRenderer() override;

    /// Renders into a new pixmap. Errors: kInvalid for a size below 1×1, kLimit above the GL
    /// framebuffer limit (GL_MAX_RENDERBUFFER_SIZE: 16384 on llvmpipe; use render_to_png),
    /// kGl when a GL call fails.
    Result<Pixmap> render(const Scene& scene, const RenderOptions& options) override;

    /// Renders tile by tile and streams the rows into a PNG at `path` ("-" for stdout), so
    /// outputs beyond the framebuffer limit or memory (a 40000 px poster) work in bounded
    /// memory: full-width row bands of at most 48 MiB, each rendered as tiles ≤ 8192 px wide.
    /// Each tile re-plans the scene (cost grows with the tile count). On error no partial file
    /// is left behind. options.progress, when set, hears the share of pixels rendered after
    /// each tile and 1 once the file is complete.
    Status render_to_png(const Scene& scene, const RenderOptions& options, const std::string& path);

    /// GL_RENDERER and GL_VERSION of the context, for reports.
    std::string description() const;

    /// The GL objects (textures, renderbuffers, framebuffers, buffers, vertex arrays, programs,
    /// shaders) the GL backend holds in this process now, every renderer together: an
    /// introspection for leak tests (tests/robustness/soak_test.cpp), counted by the backend's
    /// owning wrapper, so objects Mesa makes on its own are not included.
    static std::size_t live_objects();

    struct Impl;

  private:
    explicit GlRenderer(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace vellum
