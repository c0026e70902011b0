#pragma once

// Owned GL objects, deleted through the loaded table (gl_api.h), and the ways the backend
// makes them: the renderer (gl_renderer.cpp), the halftone pass (gl_halftone.cpp) and the
// paint textures (gl_paint.cpp) share them.

#include <cstddef>
#include <initializer_list>
#include <utility>

#include "gl_api.h"
#include "vellum/base/result.h"

namespace vellum::gl {

/// The texture unit no shader samples. Textures are made and updated on it, so doing so never
/// unbinds one that queued draws read (the paint units, gl_paint.h).
inline constexpr GLenum kScratchUnit = GL_TEXTURE0 + 15;

/// One owned GL object of any kind (RAII, move-only). It must be destroyed, or reset, with the
/// context it was made in current.
class Object {
  public:
    enum class Kind : std::uint8_t {
        kNone,
        kTexture,
        kRenderbuffer,
        kFramebuffer,
        kBuffer,
        kVertexArray,
        kProgram,
        kShader
    };
    Object() = default;
    Object(const Api* api, Kind kind, GLuint id) : api_(api), kind_(kind), id_(id) {
        if (id_ != 0) count(+1);
    }
    Object(Object&& o) noexcept : api_(o.api_), kind_(o.kind_), id_(std::exchange(o.id_, 0)) {}
    Object& operator=(Object&& o) noexcept {
        if (this != &o) {
            reset();
            api_ = o.api_;
            kind_ = o.kind_;
            id_ = std::exchange(o.id_, 0);
        }
        return *this;
    }
    Object(const Object&) = delete;
    Object& operator=(const Object&) = delete;
    ~Object() { reset(); }

    /// The GL name; 0 when empty.
    GLuint id() const { return id_; }
    /// Deletes the object; nothing when empty.
    void reset();

    /// Objects holding a GL name in this process now, all kinds and renderers together
    /// (GlRenderer::live_objects).
    static std::size_t live();

  private:
    static void count(int delta);

    const Api* api_ = nullptr;
    Kind kind_ = Kind::kNone;
    GLuint id_ = 0;
};

/// A `width` × `height` 2D texture, nearest-filtered (read with texelFetch; complete without
/// mips), holding `data` (`format`, `type`; undefined contents when null), made on kScratchUnit
/// and left unbound there.
Object make_texture(const Api& api, int width, int height, GLint internal_format, GLenum format,
                    GLenum type, const void* data = nullptr);
/// A renderbuffer of `format`, multisampled when `samples` > 1.
Object make_renderbuffer(const Api& api, int width, int height, int samples, GLenum format);
Object make_framebuffer(const Api& api);
Object make_vertex_array(const Api& api);
Object make_buffer(const Api& api);

/// Compiles a shader of `type`. Errors: kGl, "`what` shader: " and the compile log.
Result<Object> make_shader(const Api& api, GLenum type, const char* source, const char* what);
/// Links a program of the compiled `shaders` (they may be deleted after). Errors: kGl,
/// "`what` program: " and the link log.
Result<Object> link_program(const Api& api, std::initializer_list<GLuint> shaders,
                            const char* what);
/// make_shader for both stages, then link_program.
Result<Object> make_program(const Api& api, const char* vertex_source, const char* fragment_source,
                            const char* what);

}  // namespace vellum::gl
