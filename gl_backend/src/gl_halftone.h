#pragma once

// The halftone output screen (RenderOptions::halftone, image/halftone.h) as a final
// full-target fragment pass: the finished frame's texture in, a screened copy out, read back
// instead of the frame. The shader evaluates image/halftone.h's integers (uint32 wrapping, the
// same threshold table as a texture), so its output is byte for byte apply_halftone's.

#include "gl_api.h"
#include "gl_objects.h"
#include "vellum/base/result.h"
#include "vellum/image/halftone.h"

namespace vellum::gl {

/// The pass's GL objects, made on first use and kept between frames of the same size. The
/// owner destroys the pass (or calls release) with its context current.
class HalftonePass {
  public:
    /// Screens `source`, a `width` × `height` premultiplied RGBA8 texture, into the pass's own
    /// target and returns that target's framebuffer, to read back. `origin_x`, `origin_y`: the
    /// device position of the source's pixel (0, 0) (bands and tiles), ≥ 0. `halftone` must be on
    /// and valid (validate_halftone). Leaves the framebuffer, program, vertex array and texture
    /// units 0 and 1 changed (the renderer's state cache starts unknown each frame) and unbinds
    /// its textures. Errors: kGl when the shader fails to build or the target is incomplete.
    Result<GLuint> run(const Api& api, GLuint source, int width, int height,
                       const Halftone& halftone, int origin_x, int origin_y);

    /// Deletes the GL objects; the context they were made in must be current. Idempotent.
    void release();

  private:
    Status build(const Api& api);
    Status ensure_target(int width, int height);

    const Api* api_ = nullptr;
    Object program_;
    Object table_;    // R16UI, kHalftoneTableSize × 1
    Object texture_;  // RGBA8 output
    Object fbo_;
    Object vao_;  // empty: the triangle comes from gl_VertexID
    int width_ = 0;
    int height_ = 0;
    GLint step_cos_location_ = -1;
    GLint step_sin_location_ = -1;
    GLint phase_u_location_ = -1;
    GLint phase_v_location_ = -1;
    GLint origin_x_location_ = -1;
    GLint origin_y_location_ = -1;
    GLint gray_location_ = -1;
};

}  // namespace vellum::gl
