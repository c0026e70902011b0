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
///
/// Exit safety (issue #12): OSMesa and EGL free their global state in exit handlers of their
/// own (OSMesa's st_manager, EGL's displays), so a context destroyed after those ran (a
/// renderer in a static, or in a container made before the first context) touches freed
/// memory: a SIGSEGV at exit, now and then. So the first context of each kind registers an
/// exit handler after the library has registered its own; it runs first (exit handlers run
/// in reverse order), releases every live context of that kind while the library still
/// stands, and from then on make_current fails, destroying a context does nothing and GL
/// objects are forgotten instead of deleted (contexts_released()).
Result<std::unique_ptr<Context>> create_context(GlContextKind kind);

/// True once the process is exiting and the contexts have been released (create_context):
/// GL calls are no longer allowed, so Object::reset forgets its name instead of deleting it.
bool contexts_released();

}  // namespace vellum::gl
