// OSMesa and EGL contexts. This file includes the platform headers (which pull in GL/gl.h);
// gl_api.h's glcorearb.h must stay out of it, as the two headers clash.
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "gl_context.h"

namespace vellum::gl {
namespace {

// libOSMesa, opened on first use rather than linked: it pulls in libLLVM (~120 MB), which a
// process drawing through EGL alone never needs, so such a process starts (and its binaries
// travel) without Mesa's software stack. Its four entry points come from dlsym, the rest of
// GL through OSMesaGetProcAddress as before. Never closed: contexts may live until exit.
struct OsMesaLibrary {
    decltype(&OSMesaCreateContextAttribs) create_context_attribs = nullptr;
    decltype(&OSMesaMakeCurrent) make_current = nullptr;
    decltype(&OSMesaDestroyContext) destroy_context = nullptr;
    decltype(&OSMesaGetProcAddress) get_proc_address = nullptr;
    std::string error;  // why it could not be opened; empty when it was
};

template <typename Fn>
bool load_symbol(void* handle, const char* name, Fn& out) {
    out = reinterpret_cast<Fn>(dlsym(handle, name));
    return out != nullptr;
}

const OsMesaLibrary& osmesa() {
    static const OsMesaLibrary library = [] {
        OsMesaLibrary lib;
        void* handle = nullptr;
        // The runtime's soname first (Debian's libosmesa6), then the unversioned -dev name.
        for (const char* name : {"libOSMesa.so.8", "libOSMesa.so"}) {
            handle = dlopen(name, RTLD_NOW | RTLD_LOCAL);
            if (handle != nullptr) break;
        }
        if (handle == nullptr) {
            const char* why = dlerror();
            lib.error = std::string("cannot open libOSMesa: ") + (why != nullptr ? why : "?");
            return lib;
        }
        if (!load_symbol(handle, "OSMesaCreateContextAttribs", lib.create_context_attribs) ||
            !load_symbol(handle, "OSMesaMakeCurrent", lib.make_current) ||
            !load_symbol(handle, "OSMesaDestroyContext", lib.destroy_context) ||
            !load_symbol(handle, "OSMesaGetProcAddress", lib.get_proc_address)) {
            lib = OsMesaLibrary{};
            lib.error = "libOSMesa lacks OSMesaCreateContextAttribs (Mesa 11.2 or later needed)";
        }
        return lib;
    }();
    return library;
}

// The live contexts of each kind, released at exit before the library's own exit handlers
// run (gl_context.h). Never destroyed: renderers in statics unregister after every
// destructor of this file's statics could have run.
class LiveContexts {
  public:
    using ReleaseFn = void (*)(void* context);

    static LiveContexts& get() {
        static LiveContexts* const live = new LiveContexts;  // intentionally never freed
        return *live;
    }

    // Records a context just made; the first of `kind` registers the exit handler, after the
    // library registered its own while making it.
    void add(GlContextKind kind, void* context, ReleaseFn release) {
        const std::lock_guard<std::mutex> lock(mutex_);
        Kind& k = kinds_[index(kind)];
        k.live.push_back({context, release});
        if (!k.handler_registered) {
            k.handler_registered = true;
            std::atexit(kind == GlContextKind::kEgl ? &release_egl : &release_osmesa);
        }
    }

    // Forgets a context destroyed by its owner; false when the exit handler released it
    // already (the owner must then not touch it).
    bool remove(GlContextKind kind, void* context) {
        const std::lock_guard<std::mutex> lock(mutex_);
        std::vector<Entry>& live = kinds_[index(kind)].live;
        const auto it = std::find_if(live.begin(), live.end(),
                                     [&](const Entry& e) { return e.context == context; });
        if (it == live.end()) return false;
        live.erase(it);
        return true;
    }

    bool released() const { return released_.load(std::memory_order_acquire); }

  private:
    struct Entry {
        void* context;
        ReleaseFn release;
    };
    struct Kind {
        std::vector<Entry> live;
        bool handler_registered = false;
    };

    static std::size_t index(GlContextKind kind) { return kind == GlContextKind::kEgl ? 1 : 0; }

    static void release_osmesa() { get().release_all(GlContextKind::kOsMesa); }
    static void release_egl() { get().release_all(GlContextKind::kEgl); }

    void release_all(GlContextKind kind) {
        const std::lock_guard<std::mutex> lock(mutex_);
        released_.store(true, std::memory_order_release);
        for (const Entry& e : kinds_[index(kind)].live) e.release(e.context);
        kinds_[index(kind)].live.clear();
    }

    std::mutex mutex_;
    Kind kinds_[2];
    std::atomic<bool> released_{false};
};

ProcAddress osmesa_proc(const char* name) {
    return reinterpret_cast<ProcAddress>(osmesa().get_proc_address(name));
}

ProcAddress egl_proc(const char* name) {
    return reinterpret_cast<ProcAddress>(eglGetProcAddress(name));
}

class OsMesaContext final : public Context {
  public:
    ~OsMesaContext() override {
        if (context_ == nullptr) return;
        if (LiveContexts::get().remove(GlContextKind::kOsMesa, this)) release(this);
    }

    Status init() {
        if (!osmesa().error.empty()) return make_error(ErrorCode::kGl, osmesa().error);
        // Core profile 3.3 or later; Mesa returns the highest version it has (4.5 on
        // llvmpipe). No depth or stencil here: they live in the renderer's FBOs.
        const int attribs[] = {OSMESA_FORMAT,
                               OSMESA_RGBA,
                               OSMESA_DEPTH_BITS,
                               0,
                               OSMESA_STENCIL_BITS,
                               0,
                               OSMESA_ACCUM_BITS,
                               0,
                               OSMESA_PROFILE,
                               OSMESA_CORE_PROFILE,
                               OSMESA_CONTEXT_MAJOR_VERSION,
                               3,
                               OSMESA_CONTEXT_MINOR_VERSION,
                               3,
                               0};
        context_ = osmesa().create_context_attribs(attribs, nullptr);
        if (context_ == nullptr) {
            return make_error(ErrorCode::kGl,
                              "OSMesaCreateContextAttribs failed (no GL 3.3 core profile)");
        }
        LiveContexts::get().add(GlContextKind::kOsMesa, this, &release);
        return make_current();
    }

    Status make_current() override {
        if (context_ == nullptr) return make_error(ErrorCode::kGl, "the OSMesa context is gone");
        // OSMesa needs a colour buffer to make a context current; a 1×1 one suffices since
        // every draw goes into an FBO.
        if (!osmesa().make_current(context_, dummy_, GL_UNSIGNED_BYTE, 1, 1)) {
            return make_error(ErrorCode::kGl, "OSMesaMakeCurrent failed");
        }
        return Ok{};
    }

    GetProcFn get_proc() const override { return &osmesa_proc; }

  private:
    static void release(void* self) {
        auto* c = static_cast<OsMesaContext*>(self);
        osmesa().destroy_context(c->context_);
        c->context_ = nullptr;
    }

    OSMesaContext context_ = nullptr;
    unsigned char dummy_[4] = {};
};

bool has_extension(const char* list, std::string_view name) {
    if (list == nullptr) return false;
    std::string_view rest(list);
    while (!rest.empty()) {
        const std::size_t space = rest.find(' ');
        if (rest.substr(0, space) == name) return true;
        if (space == std::string_view::npos) break;
        rest.remove_prefix(space + 1);
    }
    return false;
}

class EglContext final : public Context {
  public:
    ~EglContext() override {
        if (context_ == EGL_NO_CONTEXT) return;
        if (LiveContexts::get().remove(GlContextKind::kEgl, this)) release(this);
    }

    Status init() {
        display_ = open_display();
        if (display_ == EGL_NO_DISPLAY) {
            return make_error(ErrorCode::kGl, "no EGL display (device or surfaceless platform)");
        }
        if (!eglBindAPI(EGL_OPENGL_API)) {
            return make_error(ErrorCode::kGl, "eglBindAPI(EGL_OPENGL_API) failed");
        }
        // No surface at all: the renderer draws into FBOs. EGL_KHR_no_config_context (Mesa,
        // NVIDIA) lets the context be made without a config; otherwise any GL config will do.
        EGLConfig config = EGL_NO_CONFIG_KHR;
        const char* extensions = eglQueryString(display_, EGL_EXTENSIONS);
        if (!has_extension(extensions, "EGL_KHR_no_config_context")) {
            const EGLint config_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE,
                                             EGL_PBUFFER_BIT, EGL_NONE};
            EGLint count = 0;
            if (!eglChooseConfig(display_, config_attribs, &config, 1, &count) || count < 1) {
                return make_error(ErrorCode::kGl, "no EGL config with desktop GL");
            }
        }
        const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                          3,
                                          EGL_CONTEXT_MINOR_VERSION,
                                          3,
                                          EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                          EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                          EGL_NONE};
        context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, context_attribs);
        if (context_ == EGL_NO_CONTEXT) {
            return make_error(ErrorCode::kGl, "eglCreateContext (GL 3.3 core) failed");
        }
        LiveContexts::get().add(GlContextKind::kEgl, this, &release);
        return make_current();
    }

    Status make_current() override {
        if (context_ == EGL_NO_CONTEXT)
            return make_error(ErrorCode::kGl, "the EGL context is gone");
        if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
            return make_error(ErrorCode::kGl, "eglMakeCurrent without a surface failed");
        }
        return Ok{};
    }

    GetProcFn get_proc() const override { return &egl_proc; }

  private:
    // No eglTerminate: the display is shared by every EGL renderer in the process
    // (eglGetPlatformDisplay returns the same handle), so terminating it would pull it from
    // under the others; EGL's own exit handler terminates it, after this ran.
    static void release(void* self) {
        auto* c = static_cast<EglContext*>(self);
        eglMakeCurrent(c->display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(c->display_, c->context_);
        c->context_ = EGL_NO_CONTEXT;
    }

    static EGLDisplay initialize(EGLDisplay display) {
        if (display == EGL_NO_DISPLAY) return EGL_NO_DISPLAY;
        EGLint major = 0;
        EGLint minor = 0;
        if (!eglInitialize(display, &major, &minor)) return EGL_NO_DISPLAY;
        return display;
    }

    // A hardware device first (EGL_EXT_device_enumeration + EGL_EXT_platform_device), skipping
    // Mesa's software device; then Mesa's surfaceless platform (llvmpipe here).
    static EGLDisplay open_display() {
        const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
        auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
            eglGetProcAddress("eglGetPlatformDisplayEXT"));
        if (get_platform_display == nullptr) return EGL_NO_DISPLAY;
        if (has_extension(client, "EGL_EXT_platform_device")) {
            auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(
                eglGetProcAddress("eglQueryDevicesEXT"));
            auto query_device_string = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
                eglGetProcAddress("eglQueryDeviceStringEXT"));
            EGLint count = 0;
            if (query_devices != nullptr && query_devices(0, nullptr, &count) && count > 0) {
                std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
                query_devices(count, devices.data(), &count);
                for (EGLDeviceEXT device : devices) {
                    const char* device_ext = query_device_string != nullptr
                                                 ? query_device_string(device, EGL_EXTENSIONS)
                                                 : nullptr;
                    if (has_extension(device_ext, "EGL_MESA_device_software")) continue;
                    EGLDisplay display =
                        initialize(get_platform_display(EGL_PLATFORM_DEVICE_EXT, device, nullptr));
                    if (display != EGL_NO_DISPLAY) return display;
                }
            }
        }
        if (has_extension(client, "EGL_MESA_platform_surfaceless")) {
            return initialize(
                get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr));
        }
        return EGL_NO_DISPLAY;
    }

    EGLDisplay display_ = EGL_NO_DISPLAY;
    EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

bool contexts_released() { return LiveContexts::get().released(); }

Result<std::unique_ptr<Context>> create_context(GlContextKind kind) {
    if (kind == GlContextKind::kEgl) {
        auto context = std::make_unique<EglContext>();
        if (Status s = context->init(); !s) return s.error();
        return std::unique_ptr<Context>(std::move(context));
    }
    auto context = std::make_unique<OsMesaContext>();
    if (Status s = context->init(); !s) return s.error();
    return std::unique_ptr<Context>(std::move(context));
}

}  // namespace vellum::gl
