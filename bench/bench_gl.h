#pragma once

// The GL context the benchmarks draw with: OSMesa, the default GL, or with VELLUM_BENCH_GL=egl
// EGL (a GPU where the machine has one, else Mesa's surfaceless platform; gl_context.cpp), so
// the same programs time hardware GL the day a machine has it.

#include <cstdlib>
#include <string_view>

#include "vellum/gl_backend/gl_renderer.h"

namespace vellum::bench {

inline GlContextKind context_kind() {
    const char* kind = std::getenv("VELLUM_BENCH_GL");
    return kind != nullptr && std::string_view(kind) == "egl" ? GlContextKind::kEgl
                                                              : GlContextKind::kOsMesa;
}

}  // namespace vellum::bench
