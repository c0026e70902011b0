#pragma once

// The renderer's programs: one vertex shader, and a fragment shader generated for the set of
// modes (gl_plan.h's Mode) a frame uses, switched per primitive by the flat `mode` attribute, so
// no program changes happen inside a frame. Specialising is for llvmpipe, which appeared to pay
// per fragment for the untaken modes' code (a cubics2k frame fell from 413 to 177 ms with this
// and gl_plan.cpp's span-limited accumulation together, render_bench), and so that start-up
// compiles no mode a frame does not use.

#include <bit>
#include <cstdint>
#include <iterator>
#include <string>

#include "gl_paint_shader.h"
#include "gl_plan.h"

namespace vellum::gl {

inline constexpr const char* kVertexShader = R"glsl(#version 330 core
layout(location = 0) in vec2 a_pos;
layout(location = 1) in vec2 a_ta;
layout(location = 2) in vec2 a_tb;
layout(location = 3) in vec2 a_tc;
layout(location = 4) in vec4 a_color;
layout(location = 5) in float a_mode;
// Target size in pixels. Device (x, y) maps to window (x, y): device row 0 is GL row 0, so
// gl_FragCoord is the device position and glReadPixels returns rows top-down already.
uniform vec2 u_size;
flat out vec2 v_ta;
flat out vec2 v_tb;
flat out vec2 v_tc;
flat out vec4 v_color;
flat out int v_mode;
void main() {
    gl_Position = vec4(a_pos / u_size * 2.0 - 1.0, 0.0, 1.0);
    v_ta = a_ta;
    v_tb = a_tb;
    v_tc = a_tc;
    v_color = a_color;
    v_mode = int(a_mode + 0.5);
}
)glsl";

inline constexpr const char* kFragmentPrelude = R"glsl(#version 330 core
flat in vec2 v_ta;
flat in vec2 v_tb;
flat in vec2 v_tc;
flat in vec4 v_color;
flat in int v_mode;
uniform sampler2D u_mask;   // unit 0: accumulated signed area (R32F)
uniform sampler2D u_layer;  // unit 1: a finished layer (premultiplied RGBA8)
uniform sampler2D u_atlas;  // unit 2: CPU-accumulated coverage (R8), at pixel + v_ta
uniform sampler2D u_glyphs;  // unit 3: the glyph atlas page (R8), at pixel + v_ta
layout(location = 0) out vec4 o_color;

// Antiderivative of h(u) = clamp(1 - u, 0, 1): the share of a unit-wide pixel row lying to the
// right of x = u.
float H(float u) {
    return u <= 0.0 ? u : (u >= 1.0 ? 0.5 : u - 0.5 * u * u);
}

// Signed area of the part of the unit pixel [0,1]² right of edge a→b, within the edge's
// y-range (the per-pixel accumulation of font-rs / stb_truetype, in closed form). Summed over a
// closed polygon it is the integral of the winding number over the pixel.
float edge_area(vec2 a, vec2 b) {
    // One direction only, so the two uses of a shared fan edge cancel bit for bit.
    float s = 1.0;
    if (a.y > b.y) {
        vec2 t = a; a = b; b = t;
        s = -1.0;
    }
    float y0 = clamp(a.y, 0.0, 1.0);
    float y1 = clamp(b.y, 0.0, 1.0);
    float dy = y1 - y0;
    if (dy <= 0.0) return 0.0;
    float slope = (b.x - a.x) / (b.y - a.y);
    float x0 = a.x + (y0 - a.y) * slope;
    float x1 = a.x + (y1 - a.y) * slope;
    float mean;
    if (max(x0, x1) <= 0.0) {
        mean = 1.0;  // wholly left of the pixel: the full row counts
    } else if (min(x0, x1) >= 1.0) {
        mean = 0.0;  // wholly right of it
    } else if (abs(x1 - x0) < 1e-4) {
        mean = clamp(1.0 - 0.5 * (x0 + x1), 0.0, 1.0);  // near vertical: avoid 0/0
    } else {
        mean = (H(x1) - H(x0)) / (x1 - x0);
    }
    return s * dy * mean;
}

// Exact signed area of triangle (v_ta, v_tb, v_tc) ∩ pixel `px`.
float triangle_area(vec2 px) {
    vec2 a = v_ta - px;
    vec2 b = v_tb - px;
    vec2 c = v_tc - px;
    return edge_area(a, b) + edge_area(b, c) + edge_area(c, a);
}

// Zero-coverage fragments are discarded: most of a cover rectangle is often empty, and a
// discarded fragment skips blending (the cost that dominates on llvmpipe).
vec4 covered(float coverage) {
    if (coverage <= 0.0) discard;
    return v_color * coverage;
}

float even_odd(float w) {
    return clamp(1.0 - abs(1.0 - mod(abs(w), 2.0)), 0.0, 1.0);
}

)glsl";

/// The statement computing o_color for each Mode, by its value.
inline constexpr const char* kModeBodies[] = {
    // kCoverNonZero
    "o_color = covered(min(abs(texelFetch(u_mask, ip, 0).r), 1.0));",
    // kCoverEvenOdd: triangle wave
    "o_color = covered(even_odd(texelFetch(u_mask, ip, 0).r));",
    // kDirectTriangle
    "o_color = covered(min(abs(triangle_area(px)), 1.0));",
    // kSolid (stencil cover)
    "o_color = v_color;",
    // kComposite
    "o_color = texelFetch(u_layer, ip, 0) * v_color.a;",
    // kMaskArea
    "o_color = vec4(triangle_area(px), 0.0, 0.0, 0.0);",
    // kMaskClear
    "o_color = vec4(0.0);",
    // kAtlasCoverage: the fill rule is already applied
    "o_color = covered(texelFetch(u_atlas, ip + ivec2(v_ta), 0).r);",
    // kMaskAlpha: the target is multiplied by this alpha (blend kMultiply)
    "o_color = vec4(0.0, 0.0, 0.0, texelFetch(u_layer, ip, 0).a);",
    // kMaskLuminance: premultiplied channels, so the weighted sum is luminance × alpha
    "o_color = vec4(0.0, 0.0, 0.0, dot(texelFetch(u_layer, ip, 0).rgb, "
    "vec3(0.2125, 0.7154, 0.0721)));",
    // kGlyph: atlas text (gl_text.h): pixel-aligned quads, the raster moved down by v_tb.x
    // (text on whole-pixel baselines, v_tb.x = 0, skips the second fetch: one per quad, flat)
    "float g = texelFetch(u_glyphs, ip + ivec2(v_ta), 0).r; "
    "if (v_tb.x > 0.0) g = mix(g, texelFetch(u_glyphs, ip + ivec2(v_ta) - ivec2(0, 1), 0).r, "
    "v_tb.x); o_color = covered(g);",
};
inline constexpr int kModeCount = static_cast<int>(std::size(kModeBodies));

/// The vertex shader for the modes in `modes`: kVertexShader, plus the paint record copy when a
/// painted mode is present (gl_paint_shader.h).
inline std::string vertex_shader(std::uint32_t modes) {
    return uses_paint(modes) ? painted_vertex_shader(kVertexShader) : kVertexShader;
}

/// The fragment shader for the modes in bit set `modes` (bit k: Mode k). A single mode is
/// written without any branch; otherwise a chain over the present modes, the most frequent
/// first. An empty set gives a shader writing zero.
inline std::string fragment_shader(std::uint32_t modes) {
    std::string src = kFragmentPrelude;
    // Painted modes (gl_paint.h): the paint evaluation, only for frames that use it.
    if (uses_paint(modes)) src += paint_prelude(modes);
    const auto mode_body = [](int k) -> std::string {
        return k >= kPaintedModeOffset ? painted_mode_body(k) : kModeBodies[k];
    };
    src += "void main() {\n    vec2 px = floor(gl_FragCoord.xy);\n    ivec2 ip = ivec2(px);\n";
    if (std::popcount(modes) <= 1) {
        const int k = modes == 0 ? static_cast<int>(Mode::kMaskClear) : std::countr_zero(modes);
        src += "    " + mode_body(k) + "\n}\n";
        return src;
    }
    // Most frequent first: atlas covers, direct triangles, then the rest by value.
    // Painted modes (k + 16) after their solid twins.
    constexpr int kOrder[] = {7, 10, 2, 0, 1, 3, 4, 5, 6, 8, 9, 23, 18, 16, 17, 19};
    bool first = true;
    for (int k : kOrder) {
        if ((modes & (1u << k)) == 0) continue;
        src += first ? "    if (v_mode == " : "    else if (v_mode == ";
        src += std::to_string(k) + ") { " + mode_body(k) + " }\n";
        first = false;
    }
    src += "    else { o_color = vec4(0.0); }\n}\n";
    return src;
}

}  // namespace vellum::gl
