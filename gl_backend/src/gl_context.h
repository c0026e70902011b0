#pragma once

#include <memory>
#include <string>

#include "gl_proc.h"
#include "vellum/base/result.h"
#include "vellum/gl_backend/gl_renderer.h"

namespace vellum::gl {

/// An off-screen GL 3.3+ core context with no default framebuffer worth drawing into: the
/// renderer draws into its own FBOs. OSMesa or EGL, chosen at run time; the renderer code is
/// the same on both.
class Context {
  public:
    virtual ~Context() = default;
    /// Makes this context current on the calling thread. Errors: kGl.
    virtual Status make_current() = 0;
    /// The loader for this context's entry points.
    virtual GetProcFn get_proc() const = 0;
};

/// Creates a context of `kind`. Errors: kGl when the platform, display, config or context
/// cannot be made (never a crash).
Result<std::unique_ptr<Context>> create_context(GlContextKind kind);

}  // namespace vellum::gl
