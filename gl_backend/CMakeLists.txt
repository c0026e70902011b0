# The OpenGL stencil-then-cover backend (issue #3): OSMesa by default, EGL on GPUs.
vellum_module(gl_backend
    SOURCES
        src/gl_renderer.cpp
    PUBLIC_DEPS vellum::scene
    PRIVATE_DEPS PkgConfig::OSMESA PkgConfig::EGL)
