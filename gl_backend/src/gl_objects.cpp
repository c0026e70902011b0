#include "gl_objects.h"

#include <atomic>
#include <string>

#include "gl_context.h"

namespace vellum::gl {
namespace {

// Relaxed: a statistic read between frames, never a synchronisation point.
std::atomic<std::size_t> live_objects{0};

}  // namespace

void Object::count(int delta) {
    if (delta > 0) {
        live_objects.fetch_add(1, std::memory_order_relaxed);
    } else {
        live_objects.fetch_sub(1, std::memory_order_relaxed);
    }
}

std::size_t Object::live() { return live_objects.load(std::memory_order_relaxed); }

void Object::reset() {
    if (id_ == 0 || api_ == nullptr) return;
    // At exit, after the contexts were released (gl_context.h), no GL call is allowed: the
    // object went with its context.
    count(-1);
    if (contexts_released()) {
        id_ = 0;
        return;
    }
    switch (kind_) {
        case Kind::kTexture:
            api_->DeleteTextures(1, &id_);
            break;
        case Kind::kRenderbuffer:
            api_->DeleteRenderbuffers(1, &id_);
            break;
        case Kind::kFramebuffer:
            api_->DeleteFramebuffers(1, &id_);
            break;
        case Kind::kBuffer:
            api_->DeleteBuffers(1, &id_);
            break;
        case Kind::kVertexArray:
            api_->DeleteVertexArrays(1, &id_);
            break;
        case Kind::kProgram:
            api_->DeleteProgram(id_);
            break;
        case Kind::kShader:
            api_->DeleteShader(id_);
            break;
        case Kind::kNone:
            break;
    }
    id_ = 0;
}

Object make_texture(const Api& api, int width, int height, GLint internal_format, GLenum format,
                    GLenum type, const void* data) {
    GLuint id = 0;
    api.GenTextures(1, &id);
    api.ActiveTexture(kScratchUnit);
    api.BindTexture(GL_TEXTURE_2D, id);
    api.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    api.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    api.TexImage2D(GL_TEXTURE_2D, 0, internal_format, width, height, 0, format, type, data);
    api.BindTexture(GL_TEXTURE_2D, 0);
    return Object(&api, Object::Kind::kTexture, id);
}

Object make_renderbuffer(const Api& api, int width, int height, int samples, GLenum format) {
    GLuint id = 0;
    api.GenRenderbuffers(1, &id);
    api.BindRenderbuffer(GL_RENDERBUFFER, id);
    if (samples > 1) {
        api.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, width, height);
    } else {
        api.RenderbufferStorage(GL_RENDERBUFFER, format, width, height);
    }
    api.BindRenderbuffer(GL_RENDERBUFFER, 0);
    return Object(&api, Object::Kind::kRenderbuffer, id);
}

Object make_framebuffer(const Api& api) {
    GLuint id = 0;
    api.GenFramebuffers(1, &id);
    return Object(&api, Object::Kind::kFramebuffer, id);
}

Object make_vertex_array(const Api& api) {
    GLuint id = 0;
    api.GenVertexArrays(1, &id);
    return Object(&api, Object::Kind::kVertexArray, id);
}

Object make_buffer(const Api& api) {
    GLuint id = 0;
    api.GenBuffers(1, &id);
    return Object(&api, Object::Kind::kBuffer, id);
}

Result<Object> make_shader(const Api& api, GLenum type, const char* source, const char* what) {
    Object shader(&api, Object::Kind::kShader, api.CreateShader(type));
    api.ShaderSource(shader.id(), 1, &source, nullptr);
    api.CompileShader(shader.id());
    GLint ok = 0;
    api.GetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
    if (ok == 0) {
        char log[2048] = {};
        api.GetShaderInfoLog(shader.id(), sizeof log, nullptr, log);
        return make_error(ErrorCode::kGl, std::string(what) + " shader: " + log);
    }
    return shader;
}

Result<Object> link_program(const Api& api, std::initializer_list<GLuint> shaders,
                            const char* what) {
    Object program(&api, Object::Kind::kProgram, api.CreateProgram());
    for (GLuint s : shaders) api.AttachShader(program.id(), s);
    api.LinkProgram(program.id());
    GLint ok = 0;
    api.GetProgramiv(program.id(), GL_LINK_STATUS, &ok);
    if (ok == 0) {
        char log[2048] = {};
        api.GetProgramInfoLog(program.id(), sizeof log, nullptr, log);
        return make_error(ErrorCode::kGl, std::string(what) + " program: " + log);
    }
    return program;
}

Result<Object> make_program(const Api& api, const char* vertex_source, const char* fragment_source,
                            const char* what) {
    auto vs = make_shader(api, GL_VERTEX_SHADER, vertex_source, what);
    if (!vs) return vs.error();
    auto fs = make_shader(api, GL_FRAGMENT_SHADER, fragment_source, what);
    if (!fs) return fs.error();
    // Attached shaders live on with the program: the two Objects delete them with it.
    return link_program(api, {vs->id(), fs->id()}, what);
}

}  // namespace vellum::gl
