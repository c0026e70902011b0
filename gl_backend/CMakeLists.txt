# The OpenGL stencil-then-cover backend (issue #3): OSMesa by default, EGL on GPUs. GL entry
# points are loaded at run time (src/gl_api.cpp), so nothing links libGL, and libOSMesa is
# opened at run time too (src/gl_context.cpp).
# Threads: render_to_png encodes one band on a worker thread while the next renders.
find_package(Threads REQUIRED)
vellum_module(gl_backend
    SOURCES
        src/gl_api.cpp
        src/gl_context.cpp
        src/gl_halftone.cpp
        src/gl_objects.cpp
        src/gl_paint.cpp
        src/gl_plan.cpp
        src/gl_renderer.cpp
        src/gl_text.cpp
    PUBLIC_DEPS vellum::scene
    PRIVATE_DEPS vellum::vector PkgConfig::EGL Threads::Threads ${CMAKE_DL_LIBS})
# OSMesa's header only: libOSMesa is opened at run time (gl_context.cpp), so nothing links it.
target_include_directories(vellum_gl_backend PRIVATE ${OSMESA_INCLUDE_DIRS})

# The private headers, for tests that reach the planner (STYLE.md: internals through an
# internal interface target, not by making them public).
add_library(vellum_gl_backend_internal INTERFACE)
add_library(vellum::gl_backend_internal ALIAS vellum_gl_backend_internal)
target_include_directories(vellum_gl_backend_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(vellum_gl_backend_internal INTERFACE vellum_gl_backend)
