// The GL half of the stencil-then-cover renderer (docs/architecture.md §3): GL objects, state, the
// execution of a Plan (gl_plan.h) and readback. The approach follows NV_path_rendering and
// NanoVG's stencil-then-cover (ideas only); the analytic mask is described in gl_plan.cpp and
// gl_shaders.h.
#include "vellum/gl_backend/gl_renderer.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <deque>
#include <string>
#include <string_view>
#include <thread>
#include <utility>
#include <vector>

#include "gl_api.h"
#include "gl_context.h"
#include "gl_halftone.h"
#include "gl_objects.h"
#include "gl_plan.h"
#include "gl_shaders.h"
#include "vellum/image/png.h"
#include "vellum/scene/work_budget.h"

namespace vellum {
namespace {

using gl::Api;

using gl::make_framebuffer;
using gl::make_renderbuffer;
using gl::make_texture;
using gl::Object;

// A colour target (the output or a layer): single-sampled texture, or a multisampled
// renderbuffer plus a resolve texture; with a stencil in the stencil modes.
struct Target {
    Object fbo, color_ms, stencil, texture, resolve_fbo;
    int samples = 1;

    GLuint read_fbo() const { return samples > 1 ? resolve_fbo.id() : fbo.id(); }

    void resolve(const Api& api, int width, int height) const {
        if (samples <= 1) return;
        api.BindFramebuffer(GL_READ_FRAMEBUFFER, fbo.id());
        api.BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo.id());
        api.BlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT,
                            GL_NEAREST);
    }
};

Status check_framebuffer(const Api& api, const char* what) {
    const GLenum status = api.CheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        return make_error(ErrorCode::kGl, std::string("incomplete framebuffer for ") + what);
    }
    return Ok{};
}

Result<Target> make_target(const Api& api, int width, int height, int samples, bool with_stencil) {
    Target t;
    t.samples = samples;
    t.fbo = make_framebuffer(api);
    t.texture = make_texture(api, width, height, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE);
    api.BindFramebuffer(GL_FRAMEBUFFER, t.fbo.id());
    if (samples > 1) {
        t.color_ms = make_renderbuffer(api, width, height, samples, GL_RGBA8);
        api.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                    t.color_ms.id());
    } else {
        api.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D,
                                 t.texture.id(), 0);
    }
    if (with_stencil) {
        t.stencil = make_renderbuffer(api, width, height, samples, GL_DEPTH24_STENCIL8);
        api.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                                    t.stencil.id());
    }
    if (Status s = check_framebuffer(api, "a colour target"); !s) return s.error();
    if (samples > 1) {
        t.resolve_fbo = make_framebuffer(api);
        api.BindFramebuffer(GL_FRAMEBUFFER, t.resolve_fbo.id());
        api.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D,
                                 t.texture.id(), 0);
        if (Status s = check_framebuffer(api, "a resolve target"); !s) return s.error();
    }
    return t;
}

// Stencil settings, one row per use; every stencil state in the renderer comes from here.
struct StencilSetting {
    GLenum func;
    GLuint func_mask;
    GLenum front_pass;
    GLenum back_pass;
    GLuint write_mask;
};
enum class StencilUse : std::uint8_t { kOff, kNonZero, kEvenOdd, kCover };
constexpr StencilSetting kStencilSettings[] = {
    // kOff: unused (stencil test disabled).
    {GL_ALWAYS, 0x00, GL_KEEP, GL_KEEP, 0x00},
    // kNonZero: +1 on front faces, −1 on back faces, wrapping so draw order cannot saturate;
    // only the low 7 bits (bit 7 is the clip bit), so windings count modulo 128.
    {GL_ALWAYS, 0x00, GL_INCR_WRAP, GL_DECR_WRAP, 0x7F},
    // kEvenOdd: only parity matters, so each covering triangle flips bit 0.
    {GL_ALWAYS, 0x00, GL_INVERT, GL_INVERT, 0x01},
    // kCover: paint where the winding bits are ≠ 0 and zero them as it passes, leaving the
    // stencil clean for the next batch without a clear.
    {GL_NOTEQUAL, 0x7F, GL_ZERO, GL_ZERO, 0x7F},
};

// The modes drawn by composite steps (kPopLayer, kApplyMask), never inside a batch.
constexpr std::uint32_t kCompositeModes = (1u << static_cast<unsigned>(gl::Mode::kComposite)) |
                                          (1u << static_cast<unsigned>(gl::Mode::kMaskAlpha)) |
                                          (1u << static_cast<unsigned>(gl::Mode::kMaskLuminance));

// kMultiply: dst × src.a on every channel, how a clip or mask layer is applied (kMaskAlpha).
enum class Blend : std::uint8_t { kOff, kAdd, kPremul, kMultiply };

// A small state cache: only changes reach GL (each llvmpipe state change costs CPU time).
// Every field starts unknown (-1), so the first use of each always reaches GL.
class StateCache {
  public:
    explicit StateCache(const Api& api) : api_(api) {}

    /// Forgets everything, after GL state was changed behind the cache's back.
    void invalidate() {
        fbo_ = -1;
        blend_ = stencil_ = color_write_ = -1;
        textures_[0] = textures_[1] = textures_[2] = textures_[3] = -1;
    }

    void framebuffer(GLuint fbo) {
        if (fbo_ == static_cast<std::int64_t>(fbo)) return;
        api_.BindFramebuffer(GL_FRAMEBUFFER, fbo);
        fbo_ = fbo;
    }

    void blend(Blend b) {
        if (blend_ == static_cast<int>(b)) return;
        if (b == Blend::kOff) {
            api_.Disable(GL_BLEND);
        } else {
            api_.Enable(GL_BLEND);
            // Premultiplied source-over; kAdd sums signed areas in the float mask.
            if (b == Blend::kMultiply) {
                api_.BlendFunc(GL_ZERO, GL_SRC_ALPHA);
            } else {
                api_.BlendFunc(GL_ONE, b == Blend::kAdd ? GL_ONE : GL_ONE_MINUS_SRC_ALPHA);
            }
        }
        blend_ = static_cast<int>(b);
    }

    void stencil(StencilUse use) {
        if (stencil_ == static_cast<int>(use)) return;
        if (use == StencilUse::kOff) {
            api_.Disable(GL_STENCIL_TEST);
        } else {
            const StencilSetting& s = kStencilSettings[static_cast<int>(use)];
            api_.Enable(GL_STENCIL_TEST);
            api_.StencilFunc(s.func, 0, s.func_mask);
            api_.StencilOpSeparate(GL_FRONT, GL_KEEP, GL_KEEP, s.front_pass);
            api_.StencilOpSeparate(GL_BACK, GL_KEEP, GL_KEEP, s.back_pass);
            api_.StencilMask(s.write_mask);
        }
        stencil_ = static_cast<int>(use);
    }

    void color_write(bool on) {
        if (color_write_ == static_cast<int>(on)) return;
        const GLboolean v = on ? GL_TRUE : GL_FALSE;
        api_.ColorMask(v, v, v, v);
        color_write_ = static_cast<int>(on);
    }

    void texture(int unit, GLuint id) {
        std::int64_t& bound = textures_[unit];
        if (bound == static_cast<std::int64_t>(id)) return;
        api_.ActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
        api_.BindTexture(GL_TEXTURE_2D, id);
        bound = id;
    }

  private:
    const Api& api_;
    std::int64_t fbo_ = -1;
    int blend_ = -1;
    int stencil_ = -1;
    int color_write_ = -1;
    std::int64_t textures_[4] = {-1, -1, -1, -1};
};

}  // namespace

struct GlRenderer::Impl {
    std::unique_ptr<gl::Context> context;
    Api api;
    // A linked program per set of modes seen (gl_shaders.h); a process usually needs one.
    struct Program {
        std::uint32_t modes = 0;
        Object program;
        GLint size_location = -1;
    };
    Object vertex_shader;
    Object paint_vertex_shader;  // with the paint record copy (gl_paint_shader.h)
    // A deque: pointers to its programs stay valid as more are compiled mid-frame.
    std::deque<Program> programs;
    Object vao, vbo;
    int max_samples = 1;
    int max_size = 0;
    std::string description;

    // Targets, kept between frames of the same size and mode.
    int width = 0, height = 0;
    Antialias aa = Antialias::kAnalytic;
    std::vector<Target> targets;  // [0] the output, [d] the layer at depth d
    Object mask_texture, mask_fbo;
    // CPU-accumulated coverage (gl::AtlasPage), R8: a ring of two, one per chunk in turn.
    struct AtlasTexture {
        Object texture;
        int width = 0, height = 0;
    };
    std::array<AtlasTexture, 2> atlas_ring;
    std::size_t atlas_next = 0;
    GLuint atlas_current = 0;  // the texture the current chunk's covers read
    // The glyph atlas page of atlas text (R8, unit 3), mirroring plan.glyphs (gl_text.h): both
    // live as long as this Impl, so the CPU page's "uploaded" state stays true of it.
    Object glyph_texture;
    // The frame in progress: layer depth and program, carried from chunk to chunk.
    int frame_depth = 0;
    const Program* frame_program = nullptr;
    gl::Plan plan;
    gl::PlanConfig plan_config;
    // Paint table and image textures (gl_paint.h); pattern tiles nest at most this deep.
    gl::PaintTextures paint_textures;
    // The --halftone screen's pass (gl_halftone.h), made on first use.
    gl::HalftonePass halftone_pass;
    static constexpr int kMaxPatternDepth = 4;
    int pattern_depth = 0;

    Status init() {
        if (Status s = context->make_current(); !s) return s;
        if (std::string missing = gl::load_api(context->get_proc(), api); !missing.empty()) {
            return make_error(ErrorCode::kGl, "GL entry point missing: " + missing);
        }
        const auto* renderer = reinterpret_cast<const char*>(api.GetString(GL_RENDERER));
        const auto* version = reinterpret_cast<const char*>(api.GetString(GL_VERSION));
        description = std::string(renderer != nullptr ? renderer : "?") + ", " +
                      (version != nullptr ? version : "?");
        api.GetIntegerv(GL_MAX_SAMPLES, &max_samples);
        // GPUs report up to 32; 16 is plenty for edges and bounds memory.
        max_samples = std::clamp(max_samples, 1, 16);
        GLint rb = 0, tex = 0;
        api.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &rb);
        api.GetIntegerv(GL_MAX_TEXTURE_SIZE, &tex);
        max_size = std::min(rb, tex);
        // On software GL every footprint vertex and fragment is CPU work: accumulating the
        // analytic mask on the CPU directly is several times cheaper there (render_bench).
        const bool software = description.find("llvmpipe") != std::string::npos ||
                              description.find("softpipe") != std::string::npos;
        plan_config.cpu_mask = software;
        // VELLUM_GL_MASK=gpu|cpu overrides the choice (tests cover both paths on one machine).
        if (const char* mask = std::getenv("VELLUM_GL_MASK")) {
            if (std::string_view(mask) == "gpu") plan_config.cpu_mask = false;
            if (std::string_view(mask) == "cpu") plan_config.cpu_mask = true;
        }
        // VELLUM_GL_GLYPH_PAGE=N shrinks the glyph atlas page (tests make it fill mid-frame).
        if (const char* page = std::getenv("VELLUM_GL_GLYPH_PAGE")) {
            plan_config.glyph_page_size = std::clamp(std::atoi(page), 16, gl::kGlyphPageSize);
        }
        // VELLUM_GL_TEXT_MERGE=0 gives each atlas text run its own coverage strip.
        if (const char* merge = std::getenv("VELLUM_GL_TEXT_MERGE")) {
            plan_config.merge_text_runs = std::string_view(merge) != "0";
        }

        // No program yet: each is compiled for the modes of the first frame that needs it.
        vao = gl::make_vertex_array(api);
        vbo = gl::make_buffer(api);
        api.BindVertexArray(vao.id());
        api.BindBuffer(GL_ARRAY_BUFFER, vbo.id());
        const auto stride = static_cast<GLsizei>(sizeof(gl::Vertex));
        const auto attrib = [&](GLuint index, GLint size, std::size_t offset) {
            api.EnableVertexAttribArray(index);
            api.VertexAttribPointer(index, size, GL_FLOAT, GL_FALSE, stride,
                                    reinterpret_cast<const void*>(offset));
        };
        attrib(0, 2, offsetof(gl::Vertex, x));
        attrib(1, 2, offsetof(gl::Vertex, ax));
        attrib(2, 2, offsetof(gl::Vertex, bx));
        attrib(3, 2, offsetof(gl::Vertex, cx));
        attrib(4, 4, offsetof(gl::Vertex, r));
        attrib(5, 1, offsetof(gl::Vertex, mode));
        if (std::string e = gl::check_errors(api, "init"); !e.empty()) {
            return make_error(ErrorCode::kGl, e);
        }
        return Ok{};
    }

    // The program for `modes`, compiled and linked on first use. Past kMaxPrograms (a
    // long-lived renderer meeting ever new combinations: the soak test linked 50 in 400
    // frames, ~1 MiB of JIT code each) a program for a superset is used, or else one for the
    // union of every set so far, so the cache grows by at most one per mode bit more.
    Result<const Program*> program_for(std::uint32_t modes) {
        static constexpr std::size_t kMaxPrograms = 8;
        for (const Program& p : programs) {
            if (p.modes == modes) return &p;
        }
        if (programs.size() >= kMaxPrograms) {
            for (const Program& p : programs) {
                if ((p.modes & modes) == modes) return &p;
            }
            for (const Program& p : programs) modes |= p.modes;
        }
        Object& vs = gl::uses_paint(modes) ? paint_vertex_shader : vertex_shader;
        if (vs.id() == 0) {
            const std::string vertex_source = gl::vertex_shader(modes);
            auto v = gl::make_shader(api, GL_VERTEX_SHADER, vertex_source.c_str(), "vertex");
            if (!v) return v.error();
            vs = std::move(*v);
        }
        const std::string source = gl::fragment_shader(modes);
        auto fs = gl::make_shader(api, GL_FRAGMENT_SHADER, source.c_str(), "fragment");
        if (!fs) return fs.error();
        auto linked = gl::link_program(api, {vs.id(), fs->id()}, "renderer");
        if (!linked) return linked.error();
        Program p;
        p.modes = modes;
        p.program = std::move(*linked);
        const GLuint id = p.program.id();
        api.UseProgram(id);
        p.size_location = api.GetUniformLocation(id, "u_size");
        // Samplers a specialised shader dropped have location −1, which GL ignores.
        api.Uniform1i(api.GetUniformLocation(id, "u_mask"), 0);
        api.Uniform1i(api.GetUniformLocation(id, "u_layer"), 1);
        api.Uniform1i(api.GetUniformLocation(id, "u_atlas"), 2);
        api.Uniform1i(api.GetUniformLocation(id, "u_glyphs"), 3);
        gl::set_paint_samplers(api, id);
        programs.push_back(std::move(p));
        return &programs.back();
    }

    int samples_for(Antialias mode) const { return mode == Antialias::kMsaa ? max_samples : 1; }

    void ensure_atlas(AtlasTexture& atlas, int w, int h) {
        if (w <= atlas.width && h <= atlas.height) return;
        atlas.width = std::max(w, atlas.width);
        atlas.height = std::max(h, atlas.height);
        // R8: the planner applied the fill rule and quantised (4× less upload than R32F).
        atlas.texture =
            make_texture(api, atlas.width, atlas.height, GL_R8, GL_RED, GL_UNSIGNED_BYTE);
    }

    Status ensure_targets(int w, int h, Antialias mode, int layers, bool need_mask) {
        if (w != width || h != height || mode != aa) {
            targets.clear();
            mask_texture.reset();
            mask_fbo.reset();
            width = w;
            height = h;
            aa = mode;
        }
        const bool stencil = mode != Antialias::kAnalytic;
        while (static_cast<int>(targets.size()) < layers + 1) {
            auto t = make_target(api, w, h, samples_for(mode), stencil);
            if (!t) return t.error();
            targets.push_back(std::move(t.value()));
        }
        if (need_mask && mask_fbo.id() == 0) {
            mask_texture = make_texture(api, w, h, GL_R32F, GL_RED, GL_FLOAT);
            mask_fbo = make_framebuffer(api);
            api.BindFramebuffer(GL_FRAMEBUFFER, mask_fbo.id());
            api.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D,
                                     mask_texture.id(), 0);
            if (Status s = check_framebuffer(api, "the coverage mask"); !s) return s;
            // Each mask path zeroes its own rectangle before accumulating (kMaskClear); this
            // clear only makes the rest defined.
            api.ClearColor(0, 0, 0, 0);
            api.Clear(GL_COLOR_BUFFER_BIT);
        }
        return Ok{};
    }

    void draw(const gl::Range& r) const {
        if (r.empty()) return;
        api.DrawArrays(GL_TRIANGLES, static_cast<GLint>(r.first), static_cast<GLsizei>(r.count));
    }

    // A composite or mask multiply quad with the program of its mode alone, then the frame's
    // program again.
    Status draw_composite(const gl::Plan& chunk, const gl::Range& r, int w, int h) {
        if (r.empty()) return Ok{};
        const auto mode = static_cast<unsigned>(chunk.vertices[r.first].mode);
        auto program = program_for(1u << mode);
        if (!program) return program.error();
        api.UseProgram((*program)->program.id());
        api.Uniform2f((*program)->size_location, static_cast<float>(w), static_cast<float>(h));
        draw(r);
        use_frame_program(w, h);
        return Ok{};
    }

    // The batches' program, when the frame has one yet (a chunk of composites alone needs
    // none).
    void use_frame_program(int w, int h) const {
        if (frame_program == nullptr) return;
        api.UseProgram(frame_program->program.id());
        api.Uniform2f(frame_program->size_location, static_cast<float>(w), static_cast<float>(h));
    }

    void clear_target(StateCache& state, const Target& t, const PremulColor& c) {
        state.framebuffer(t.fbo.id());
        state.color_write(true);
        // glClear obeys the stencil write mask: clear every bit.
        state.stencil(StencilUse::kOff);
        api.StencilMask(0xFF);
        api.ClearColor(c.r, c.g, c.b, c.a);
        api.ClearStencil(0);
        api.Clear(GL_COLOR_BUFFER_BIT | (aa != Antialias::kAnalytic ? GL_STENCIL_BUFFER_BIT : 0u));
        state.invalidate();  // the raw StencilMask call bypassed the cache
    }

    void run_batch(StateCache& state, const gl::Plan& chunk, const Target& target,
                   const gl::Batch& b) {
        if (b.glyph_upload >= 0) {
            // Only the glyph page's dirty rectangle (gl_text.h); the texture is made on the
            // first upload, which covers the whole (new, fully dirty) page.
            const gl::GlyphUpload& up =
                chunk.glyph_uploads[static_cast<std::size_t>(b.glyph_upload)];
            if (glyph_texture.id() == 0) {
                glyph_texture =
                    make_texture(api, plan.glyphs->page_width(), plan.glyphs->page_height(), GL_R8,
                                 GL_RED, GL_UNSIGNED_BYTE);
            }
            state.texture(3, glyph_texture.id());
            api.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
            api.TexSubImage2D(GL_TEXTURE_2D, 0, up.x, up.y, up.width, up.height, GL_RED,
                              GL_UNSIGNED_BYTE, up.pixels.data());
        }
        if (b.atlas_page >= 0) {
            // One upload for the whole segment's CPU masks, into the next texture of the ring
            // (the previous chunk may still be rasterising from the other).
            const gl::AtlasPage& page = chunk.pages[static_cast<std::size_t>(b.atlas_page)];
            AtlasTexture& atlas = atlas_ring[atlas_next];
            atlas_next = (atlas_next + 1) % atlas_ring.size();
            ensure_atlas(atlas, page.width, page.height);
            atlas_current = atlas.texture.id();
            state.texture(2, atlas_current);
            // Byte rows: alignment 1, so any page width uploads without padding.
            api.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
            api.TexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, page.width, page.height, GL_RED,
                              GL_UNSIGNED_BYTE,
                              chunk.atlas_buffers[static_cast<std::size_t>(b.atlas_page)].get());
        }
        if (!b.mask_area.empty()) {
            state.texture(0, 0);  // never sample the mask while drawing into it
            state.framebuffer(mask_fbo.id());
            state.stencil(StencilUse::kOff);
            state.color_write(true);
            state.blend(Blend::kOff);
            draw(b.mask_clear);
            state.blend(Blend::kAdd);
            draw(b.mask_area);
        }
        state.framebuffer(target.fbo.id());
        if (!b.stencil[0].empty() || !b.stencil[1].empty()) {
            state.color_write(false);
            state.blend(Blend::kOff);
            for (std::size_t rule = 0; rule < 2; ++rule) {
                if (b.stencil[rule].empty()) continue;
                state.stencil(rule == 0 ? StencilUse::kNonZero : StencilUse::kEvenOdd);
                draw(b.stencil[rule]);
            }
            state.color_write(true);
        }
        if (!b.cover_stencil.empty()) {
            state.stencil(StencilUse::kCover);
            state.blend(Blend::kPremul);
            draw(b.cover_stencil);
        }
        if (!b.cover.empty()) {
            state.stencil(StencilUse::kOff);
            state.color_write(true);
            state.blend(Blend::kPremul);
            if (mask_texture.id() != 0) state.texture(0, mask_texture.id());
            if (atlas_current != 0) state.texture(2, atlas_current);
            if (glyph_texture.id() != 0) state.texture(3, glyph_texture.id());
            draw(b.cover);
        }
    }

    // Draws one chunk of a frame's plan into the targets.
    Status run_chunk(const gl::Plan& chunk, const RenderOptions& options) {
        const int w = options.width_px;
        const int h = options.height_px;
        if (Status s =
                ensure_targets(w, h, options.antialias, chunk.max_layer_depth, chunk.uses_mask);
            !s) {
            return s;
        }
        // A program covering every batch mode so far: a later chunk with a new mode gets the
        // union, so a frame compiles at most a couple of programs. Composites and mask
        // multiplies are draws of their own, each with a program of its one mode: llvmpipe runs
        // every mode of a program on each fragment, so a layer's composite would pay for the
        // paints, and every cover for the layer fetch.
        const std::uint32_t batch_modes = chunk.modes & ~kCompositeModes;
        const std::uint32_t have = frame_program != nullptr ? frame_program->modes : 0u;
        if ((batch_modes & ~have) != 0) {
            auto program = program_for(have | batch_modes);
            if (!program) return program.error();
            frame_program = *program;
        }
        api.BindVertexArray(vao.id());
        api.BindBuffer(GL_ARRAY_BUFFER, vbo.id());
        // A new store each chunk (sizes differ), so the driver never waits for the last one.
        api.BufferData(GL_ARRAY_BUFFER,
                       static_cast<GLsizeiptr>(chunk.vertices.size() * sizeof(gl::Vertex)),
                       chunk.vertices.data(), GL_STREAM_DRAW);
        if (gl::uses_paint(chunk.modes)) {
            if (Status s = paint_textures.bind(api, chunk.paints, max_size); !s) return s;
        }
        use_frame_program(w, h);
        api.Viewport(0, 0, w, h);
        api.Disable(GL_DEPTH_TEST);
        api.Disable(GL_CULL_FACE);
        api.Disable(GL_SCISSOR_TEST);

        StateCache state(api);
        for (const gl::Step& step : chunk.steps) {
            switch (step.kind) {
                case gl::Step::Kind::kBatch:
                    run_batch(state, chunk, targets[static_cast<std::size_t>(frame_depth)],
                              step.batch);
                    break;
                case gl::Step::Kind::kPushLayer:
                    ++frame_depth;
                    clear_target(state, targets[static_cast<std::size_t>(frame_depth)],
                                 PremulColor{});
                    break;
                case gl::Step::Kind::kPopLayer: {
                    const Target& layer = targets[static_cast<std::size_t>(frame_depth)];
                    layer.resolve(api, w, h);
                    state.invalidate();  // resolve rebinds framebuffers
                    --frame_depth;
                    state.framebuffer(targets[static_cast<std::size_t>(frame_depth)].fbo.id());
                    state.stencil(StencilUse::kOff);
                    state.color_write(true);
                    state.blend(Blend::kPremul);
                    state.texture(1, layer.texture.id());
                    if (Status s = draw_composite(chunk, step.composite, w, h); !s) return s;
                    state.texture(1, 0);  // the layer is drawn into again later
                    break;
                }
                case gl::Step::Kind::kApplyMask: {
                    // The mask content's layer multiplies the layer below it in place.
                    const Target& mask = targets[static_cast<std::size_t>(frame_depth)];
                    mask.resolve(api, w, h);
                    state.invalidate();
                    --frame_depth;
                    state.framebuffer(targets[static_cast<std::size_t>(frame_depth)].fbo.id());
                    state.stencil(StencilUse::kOff);
                    state.color_write(true);
                    state.blend(Blend::kMultiply);
                    state.texture(1, mask.texture.id());
                    if (Status s = draw_composite(chunk, step.composite, w, h); !s) return s;
                    state.texture(1, 0);
                    break;
                }
            }
        }
        // Hands the binned chunk to llvmpipe's rasteriser threads without waiting for them.
        api.Flush();
        return Ok{};
    }

    // origin_x, origin_y: the device position of this frame's pixel (0, 0) when it is a tile
    // of a larger output (render_to_png), so the halftone screen stays in absolute pixels.
    Result<Pixmap> render(const Scene& scene, const RenderOptions& options, int origin_x = 0,
                          int origin_y = 0) {
        const int w = options.width_px;
        const int h = options.height_px;
        if (w <= 0 || h <= 0) {
            return make_error(ErrorCode::kInvalid, "render size must be at least 1×1 pixels");
        }
        if (Status s = validate_halftone(options.halftone); !s) return s.error();
        if (w > max_size || h > max_size) {
            return make_error(ErrorCode::kLimit,
                              "render size " + std::to_string(w) + "×" + std::to_string(h) +
                                  " exceeds the GL limit of " + std::to_string(max_size) +
                                  " px; use render_to_png, which tiles");
        }
        if (Status s = context->make_current(); !s) return s.error();
        // Pattern tiles first, each a frame of its own through this renderer (gl_paint.h):
        // nothing of this frame is in the targets yet.
        gl::PatternTiles tiles;
        if (pattern_depth < kMaxPatternDepth) {
            ++pattern_depth;
            const gl::TileRenderFn tile_render =
                [&](const Scene& s, const RenderOptions& o) -> std::shared_ptr<const Pixmap> {
                auto pixels = render(s, o);
                if (!pixels) return nullptr;
                return std::make_shared<const Pixmap>(std::move(pixels.value()));
            };
            gl::render_pattern_tiles(scene, options, tile_render, tiles);
            --pattern_depth;
        }
        paint_textures.begin_frame();
        // Targets for the frame's size (layers and the mask are added as chunks need them).
        if (Status s = ensure_targets(w, h, options.antialias, 0, false); !s) return s.error();
        StateCache clear_state(api);
        clear_target(clear_state, targets[0], options.background.premultiplied());
        frame_depth = 0;
        frame_program = nullptr;
        // The plan arrives in chunks (gl_plan.h, SegmentSink): each is drawn and flushed at
        // once, so llvmpipe's threads rasterise it while the planner works on the next.
        Status failure = Ok{};
        const gl::SegmentSink sink = [&](gl::Plan& chunk) {
            if (failure) failure = run_chunk(chunk, options);
        };
        plan_config.tiles = &tiles;
        gl::build_plan(scene, options, plan, plan_config, sink);
        plan_config.tiles = nullptr;
        if (!failure) {
            // Uploads may have been skipped: the glyph page and its texture start again.
            plan.glyphs.reset();
            glyph_texture.reset();
            return failure.error();
        }
        const Target& out = targets[0];
        out.resolve(api, w, h);
        GLuint read_fbo = out.read_fbo();
        // The screen applies to the output only: pattern tiles are frames too (depth > 0).
        if (options.halftone.enabled() && pattern_depth == 0) {
            auto screened = halftone_pass.run(api, out.texture.id(), w, h, options.halftone,
                                              origin_x, origin_y);
            if (!screened) return screened.error();
            read_fbo = *screened;
        }
        api.BindFramebuffer(GL_READ_FRAMEBUFFER, read_fbo);
        api.ReadBuffer(GL_COLOR_ATTACHMENT0);
        api.PixelStorei(GL_PACK_ALIGNMENT, 1);
        Pixmap pixmap(w, h);
        // Device row 0 was drawn into GL row 0 (see the vertex shader), so GL's bottom-up rows
        // are the pixmap's top-down rows: no flip.
        api.ReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, pixmap.data());
        api.BindFramebuffer(GL_FRAMEBUFFER, 0);
        if (std::string e = gl::check_errors(api, "render"); !e.empty()) {
            return make_error(ErrorCode::kGl, e);
        }
        return pixmap;
    }
};

GlRenderer::GlRenderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
GlRenderer::~GlRenderer() {
    // GL objects are deleted with the context current, before the context goes.
    if (impl_ && impl_->context && impl_->context->make_current()) {
        impl_->targets.clear();
        impl_->mask_texture.reset();
        impl_->mask_fbo.reset();
        for (auto& atlas : impl_->atlas_ring) atlas.texture.reset();
        impl_->glyph_texture.reset();
        impl_->programs.clear();
        impl_->paint_textures.release();
        impl_->halftone_pass.release();
        impl_->vertex_shader.reset();
        impl_->paint_vertex_shader.reset();
        impl_->vao.reset();
        impl_->vbo.reset();
    }
}

Result<std::unique_ptr<GlRenderer>> GlRenderer::create(GlContextKind kind) {
    auto context = gl::create_context(kind);
    if (!context) return context.error();
    auto impl = std::make_unique<Impl>();
    impl->context = std::move(context.value());
    if (Status s = impl->init(); !s) return s.error();
    return std::unique_ptr<GlRenderer>(new GlRenderer(std::move(impl)));
}

Result<Pixmap> GlRenderer::render(const Scene& scene, const RenderOptions& options) {
    // The document-wide work budget (scene/work_budget.h), before any GL work.
    if (Status s = check_work_budget(scene, options); !s) return s.error();
    return impl_->render(scene, options);
}

Status GlRenderer::render_to_png(const Scene& scene, const RenderOptions& options,
                                 const std::string& path) {
    const int w = options.width_px;
    const int h = options.height_px;
    if (w <= 0 || h <= 0) {
        return make_error(ErrorCode::kInvalid, "render size must be at least 1×1 pixels");
    }
    // The work budget of the whole output, once: the bands below skip it (Impl::render).
    if (Status s = check_work_budget(scene, options); !s) return s;
    // Band rows: the full-width band pixmap stays under 48 MiB; tiles under 8192 px wide keep
    // the GL targets (colour, mask, stencil: ~9 bytes a pixel) near 100 MiB at most.
    constexpr std::int64_t kBandBytes = std::int64_t{48} << 20;
    const int limit = std::max(impl_->max_size, 1);
    const int tile_w = std::min({w, limit, 8192});
    const auto rows_in_budget = static_cast<int>(kBandBytes / (std::int64_t{4} * w));
    const int band_h = std::max(1, std::min({h, limit, std::max(16, rows_in_budget)}));
    PngStreamWriter writer;
    if (Status s = writer.open(path, w, h); !s) return s;
    // Deflate costs about as much as rendering a frame, and runs on one core. When one tile
    // spans the width, render in at least four bands and encode each on a worker thread while
    // the next renders (the planner skips paths outside a band before flattening them).
    constexpr int kMinPipelineRows = 256;
    const bool pipelined = tile_w == w && h >= 2 * kMinPipelineRows;
    const int rows = pipelined ? std::min(band_h, std::max(kMinPipelineRows, (h + 3) / 4)) : band_h;
    std::thread encoder;
    Status encoded = Ok{};
    Pixmap encoding;
    const auto join_encoder = [&] {
        if (encoder.joinable()) encoder.join();
    };
    // RenderOptions::progress: the share of output pixels rendered, after each tile; 1 only
    // once the file is complete. Below 1 until then, so the last call always means done.
    const double total_px = static_cast<double>(w) * h;
    const auto report = [&](double done_px) {
        if (options.progress) options.progress(std::min(done_px / total_px, 0.999));
    };
    for (int y0 = 0; y0 < h; y0 += rows) {
        const int bh = std::min(rows, h - y0);
        if (tile_w == w) {
            // One tile spans the band: stream its pixmap as is (no band to allocate, zero and
            // copy into).
            RenderOptions tile = options;
            tile.height_px = bh;
            tile.view = Transform::translate(0, -y0) * options.view;
            auto pixels = impl_->render(scene, tile, 0, y0);
            join_encoder();
            if (!pixels) return pixels.error();
            if (!encoded) return encoded;
            encoding = std::move(*pixels);
            // The writer is used by one thread at a time: this one joins before touching it.
            encoder = std::thread([&] { encoded = writer.write_rows(encoding); });
            report(static_cast<double>(y0 + bh) * w);
            continue;
        }
        Pixmap band(w, bh);
        for (int x0 = 0; x0 < w; x0 += tile_w) {
            const int tw = std::min(tile_w, w - x0);
            RenderOptions tile = options;
            tile.width_px = tw;
            tile.height_px = bh;
            // The tile sees the output shifted so its corner is at the origin.
            tile.view = Transform::translate(-x0, -y0) * options.view;
            auto pixels = impl_->render(scene, tile, x0, y0);
            if (!pixels) return pixels.error();
            for (int y = 0; y < bh; ++y) {
                const auto src = pixels->row(y);
                std::copy(src.begin(), src.end(), band.row(y).begin() + x0);
            }
            report(static_cast<double>(y0) * w + static_cast<double>(x0 + tw) * bh);
        }
        if (Status s = writer.write_rows(band); !s) return s;
    }
    join_encoder();
    if (!encoded) return encoded;
    if (Status s = writer.finish(); !s) return s;
    if (options.progress) options.progress(1.0);
    return Ok{};
}

std::string GlRenderer::description() const { return impl_->description; }

std::size_t GlRenderer::live_objects() { return gl::Object::live(); }

}  // namespace vellum
