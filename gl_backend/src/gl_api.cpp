#include "gl_api.h"

#include <cstdio>

namespace vellum::gl {

std::string load_api(GetProcFn get_proc, Api& api) {
#define VELLUM_GL_LOAD(type, name)                           \
    api.name = reinterpret_cast<type>(get_proc("gl" #name)); \
    if (api.name == nullptr) return "gl" #name;
    VELLUM_GL_FUNCTIONS(VELLUM_GL_LOAD)
#undef VELLUM_GL_LOAD
    return {};
}

std::string check_errors([[maybe_unused]] const Api& api, [[maybe_unused]] const char* where) {
#ifdef NDEBUG
    return {};
#else
    std::string message;
    // Bounded: a lost context can report errors forever.
    for (int i = 0; i < 16; ++i) {
        const GLenum code = api.GetError();
        if (code == GL_NO_ERROR) break;
        char buffer[32];
        std::snprintf(buffer, sizeof buffer, " 0x%04x", code);
        message += buffer;
    }
    if (message.empty()) return {};
    return std::string("GL error after ") + where + ":" + message;
#endif
}

}  // namespace vellum::gl
