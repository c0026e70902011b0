#pragma once

// The GL entry points the renderer uses, loaded at run time through the context's
// GetProcAddress (OSMesa or EGL) into one table, so nothing links libGL and no loader library
// (GLEW, glad) is needed. Only glcorearb.h's types and enums are used: no prototypes.
#include <GL/glcorearb.h>

#include <string>

#include "gl_proc.h"

namespace vellum::gl {

// X-macro list: (type, name). Adding a function here adds a member and its loader line.
#define VELLUM_GL_FUNCTIONS(X)                                                 \
    X(PFNGLGETSTRINGPROC, GetString)                                           \
    X(PFNGLGETINTEGERVPROC, GetIntegerv)                                       \
    X(PFNGLGETERRORPROC, GetError)                                             \
    X(PFNGLVIEWPORTPROC, Viewport)                                             \
    X(PFNGLENABLEPROC, Enable)                                                 \
    X(PFNGLDISABLEPROC, Disable)                                               \
    X(PFNGLBLENDFUNCPROC, BlendFunc)                                           \
    X(PFNGLSTENCILFUNCPROC, StencilFunc)                                       \
    X(PFNGLSTENCILOPSEPARATEPROC, StencilOpSeparate)                           \
    X(PFNGLSTENCILMASKPROC, StencilMask)                                       \
    X(PFNGLCOLORMASKPROC, ColorMask)                                           \
    X(PFNGLCLEARCOLORPROC, ClearColor)                                         \
    X(PFNGLCLEARSTENCILPROC, ClearStencil)                                     \
    X(PFNGLCLEARPROC, Clear)                                                   \
    X(PFNGLFINISHPROC, Finish)                                                 \
    X(PFNGLPIXELSTOREIPROC, PixelStorei)                                       \
    X(PFNGLREADPIXELSPROC, ReadPixels)                                         \
    X(PFNGLFLUSHPROC, Flush)                                                   \
    X(PFNGLREADBUFFERPROC, ReadBuffer)                                         \
    X(PFNGLDRAWBUFFERPROC, DrawBuffer)                                         \
    X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                               \
    X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                         \
    X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                               \
    X(PFNGLFRAMEBUFFERTEXTURE2DPROC, FramebufferTexture2D)                     \
    X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)               \
    X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)                 \
    X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer)                               \
    X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                             \
    X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)                       \
    X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                             \
    X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)                       \
    X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample) \
    X(PFNGLGENTEXTURESPROC, GenTextures)                                       \
    X(PFNGLDELETETEXTURESPROC, DeleteTextures)                                 \
    X(PFNGLBINDTEXTUREPROC, BindTexture)                                       \
    X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                                   \
    X(PFNGLTEXIMAGE2DPROC, TexImage2D)                                         \
    X(PFNGLTEXSUBIMAGE2DPROC, TexSubImage2D)                                   \
    X(PFNGLTEXIMAGE3DPROC, TexImage3D)                                         \
    X(PFNGLTEXSUBIMAGE3DPROC, TexSubImage3D)                                   \
    X(PFNGLTEXPARAMETERIPROC, TexParameteri)                                   \
    X(PFNGLGENERATEMIPMAPPROC, GenerateMipmap)                                 \
    X(PFNGLCREATESHADERPROC, CreateShader)                                     \
    X(PFNGLSHADERSOURCEPROC, ShaderSource)                                     \
    X(PFNGLCOMPILESHADERPROC, CompileShader)                                   \
    X(PFNGLGETSHADERIVPROC, GetShaderiv)                                       \
    X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                             \
    X(PFNGLDELETESHADERPROC, DeleteShader)                                     \
    X(PFNGLCREATEPROGRAMPROC, CreateProgram)                                   \
    X(PFNGLATTACHSHADERPROC, AttachShader)                                     \
    X(PFNGLBINDATTRIBLOCATIONPROC, BindAttribLocation)                         \
    X(PFNGLLINKPROGRAMPROC, LinkProgram)                                       \
    X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                                     \
    X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                           \
    X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                                   \
    X(PFNGLUSEPROGRAMPROC, UseProgram)                                         \
    X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                         \
    X(PFNGLUNIFORM1IPROC, Uniform1i)                                           \
    X(PFNGLUNIFORM2FPROC, Uniform2f)                                           \
    X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                               \
    X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                         \
    X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                               \
    X(PFNGLGENBUFFERSPROC, GenBuffers)                                         \
    X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                                   \
    X(PFNGLBINDBUFFERPROC, BindBuffer)                                         \
    X(PFNGLBUFFERDATAPROC, BufferData)                                         \
    X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)               \
    X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)                       \
    X(PFNGLDRAWARRAYSPROC, DrawArrays)

/// The loaded entry points: `api.DrawArrays(...)` calls glDrawArrays.
struct Api {
#define VELLUM_GL_MEMBER(type, name) type name = nullptr;
    VELLUM_GL_FUNCTIONS(VELLUM_GL_MEMBER)
#undef VELLUM_GL_MEMBER
};

/// Fills `api` through `get_proc`. Returns the name of the first missing entry point, or an
/// empty string when all were found.
std::string load_api(GetProcFn get_proc, Api& api);

/// The one place GL errors are checked (debug builds: NDEBUG unset). Drains glGetError and
/// returns a message naming `where` and the codes, or an empty string when there were none.
/// Release builds return "" without calling into GL, since glGetError stalls the pipeline.
std::string check_errors(const Api& api, const char* where);

}  // namespace vellum::gl
