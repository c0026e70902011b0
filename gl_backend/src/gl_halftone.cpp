// The halftone screen as a GPU pass (gl_halftone.h). The fragment shader is a line-by-line
// transcription of image/src/halftone.cpp's threshold and apply_halftone: GLSL's uint wraps
// modulo 2^32 as C++'s uint32_t does, and RGBA8 texels come back as exact bytes
// (b / 255 · 255 + 0.5 truncates to b), so no float touches a decision. Only non-negative ints
// are converted to uint (GLSL's int → uint of a negative value is not spelled out everywhere):
// the signed steps arrive biased by kStepBias and are unbiased in uint arithmetic.
#include "gl_halftone.h"

#include <array>
#include <cstdint>
#include <string>

namespace vellum::gl {
namespace {

// One triangle over the whole target, from gl_VertexID alone: (−1, −1), (3, −1), (−1, 3).
constexpr const char* kHalftoneVertexShader = R"glsl(#version 330 core
void main() {
    vec2 p = vec2(float((gl_VertexID & 1) * 4 - 1), float((gl_VertexID & 2) * 2 - 1));
    gl_Position = vec4(p, 0.0, 1.0);
}
)glsl";

// image/halftone.h's definition; the constants are its fixed-point layout (2^23 half a cell,
// offsets >> 12 to 0..2048, squared offsets >> 10 index the table).
constexpr const char* kHalftoneFragmentShader = R"glsl(#version 330 core
uniform sampler2D u_source;  // unit 0: the finished frame, premultiplied RGBA8
uniform usampler2D u_table;  // unit 1: the threshold table, R16UI
uniform int u_step_cos;  // C + 2^22 (≥ 0: |C| ≤ 2^22 for cells ≥ 2 px)
uniform int u_step_sin;  // S + 2^22
uniform int u_phase_u;
uniform int u_phase_v;
uniform int u_origin_x;
uniform int u_origin_y;
uniform int u_gray;
layout(location = 0) out vec4 o_color;

uint fold(uint w) {
    int d = int(w & 0xFFFFFFu) - 8388608;
    return uint(abs(d)) >> 12u;
}

uint threshold(uint x, uint y) {
    uint c = uint(u_step_cos) - 4194304u;
    uint s = uint(u_step_sin) - 4194304u;
    uint x2 = x * 2u + 1u;
    uint y2 = y * 2u + 1u;
    uint ax = fold(x2 * c - y2 * s - uint(u_phase_u));
    uint ay = fold(x2 * s + y2 * c - uint(u_phase_v));
    // Selects rather than branches: llvmpipe would run both sides, two fetches for one.
    bool dot = ax + ay <= 2048u;
    uint qx = dot ? ax : 2048u - ax;
    uint qy = dot ? ay : 2048u - ay;
    uint t = texelFetch(u_table, ivec2(int((qx * qx + qy * qy) >> 10u), 0), 0).r;
    return dot ? t : 65535u - t;
}

float screen_ink(int ink, uint t) { return uint(ink) * 257u > t ? 0.0 : 1.0; }

void main() {
    ivec2 ip = ivec2(gl_FragCoord.xy);
    uvec4 p = uvec4(texelFetch(u_source, ip, 0) * 255.0 + 0.5);
    ivec3 ink = max(ivec3(p.aaa) - ivec3(p.rgb), ivec3(0));
    uint t = threshold(uint(u_origin_x) + uint(ip.x), uint(u_origin_y) + uint(ip.y));
    if (u_gray != 0) {
        ivec3 paper = 255 - ink;
        int luma = (2126 * paper.r + 7152 * paper.g + 722 * paper.b + 5000) / 10000;
        float v = screen_ink(255 - luma, t);
        o_color = vec4(v, v, v, 1.0);
    } else {
        o_color = vec4(screen_ink(ink.r, t), screen_ink(ink.g, t), screen_ink(ink.b, t), 1.0);
    }
}
)glsl";

// |C|, |S| ≤ 2^23 / 2 for cells ≥ 2 px, so the biased steps are ≥ 0 (and ≤ 2^23).
constexpr std::int32_t kStepBias = 1 << 22;

}  // namespace

Status HalftonePass::build(const Api& api) {
    api_ = &api;
    auto program = make_program(api, kHalftoneVertexShader, kHalftoneFragmentShader, "halftone");
    if (!program) return program.error();
    program_ = std::move(*program);
    api.UseProgram(program_.id());
    api.Uniform1i(api.GetUniformLocation(program_.id(), "u_source"), 0);
    api.Uniform1i(api.GetUniformLocation(program_.id(), "u_table"), 1);
    step_cos_location_ = api.GetUniformLocation(program_.id(), "u_step_cos");
    step_sin_location_ = api.GetUniformLocation(program_.id(), "u_step_sin");
    phase_u_location_ = api.GetUniformLocation(program_.id(), "u_phase_u");
    phase_v_location_ = api.GetUniformLocation(program_.id(), "u_phase_v");
    origin_x_location_ = api.GetUniformLocation(program_.id(), "u_origin_x");
    origin_y_location_ = api.GetUniformLocation(program_.id(), "u_origin_y");
    gray_location_ = api.GetUniformLocation(program_.id(), "u_gray");

    // The table both implementations read (halftone_table), uploaded once.
    // (Nearest: integer textures need it.)
    api.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    table_ = make_texture(api, kHalftoneTableSize, 1, GL_R16UI, GL_RED_INTEGER, GL_UNSIGNED_SHORT,
                          halftone_table().data());
    vao_ = make_vertex_array(api);
    fbo_ = make_framebuffer(api);
    return Ok{};
}

Status HalftonePass::ensure_target(int width, int height) {
    if (texture_.id() != 0 && width == width_ && height == height_) return Ok{};
    const Api& api = *api_;
    texture_ = make_texture(api, width, height, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE);
    width_ = width;
    height_ = height;
    api.BindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
    api.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_.id(), 0);
    if (api.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        return make_error(ErrorCode::kGl, "incomplete framebuffer for the halftone pass");
    }
    return Ok{};
}

Result<GLuint> HalftonePass::run(const Api& api, GLuint source, int width, int height,
                                 const Halftone& halftone, int origin_x, int origin_y) {
    if (program_.id() == 0) {
        if (Status s = build(api); !s) return s.error();
    }
    if (Status s = ensure_target(width, height); !s) return s.error();
    const HalftoneScreen screen = halftone_screen(halftone);
    api.BindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
    api.Viewport(0, 0, width, height);
    // Every fragment is written as computed: no blending, tests or masks in the way.
    api.Disable(GL_BLEND);
    api.Disable(GL_STENCIL_TEST);
    api.Disable(GL_DEPTH_TEST);
    api.Disable(GL_SCISSOR_TEST);
    api.Disable(GL_CULL_FACE);
    api.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    api.UseProgram(program_.id());
    api.Uniform1i(step_cos_location_, screen.step_cos + kStepBias);
    api.Uniform1i(step_sin_location_, screen.step_sin + kStepBias);
    api.Uniform1i(phase_u_location_, screen.phase_u);
    api.Uniform1i(phase_v_location_, screen.phase_v);
    api.Uniform1i(origin_x_location_, origin_x);
    api.Uniform1i(origin_y_location_, origin_y);
    api.Uniform1i(gray_location_, halftone.mode == Halftone::Mode::kGray ? 1 : 0);
    api.ActiveTexture(GL_TEXTURE0);
    api.BindTexture(GL_TEXTURE_2D, source);
    api.ActiveTexture(GL_TEXTURE0 + 1);
    api.BindTexture(GL_TEXTURE_2D, table_.id());
    api.BindVertexArray(vao_.id());
    api.DrawArrays(GL_TRIANGLES, 0, 3);
    // Unbound again so the next frame, which draws into `source`, never has it on a unit.
    api.BindTexture(GL_TEXTURE_2D, 0);
    api.ActiveTexture(GL_TEXTURE0);
    api.BindTexture(GL_TEXTURE_2D, 0);
    return fbo_.id();
}

void HalftonePass::release() {
    for (Object* o : {&program_, &table_, &texture_, &fbo_, &vao_}) o->reset();
    width_ = height_ = 0;
    api_ = nullptr;
}

}  // namespace vellum::gl
