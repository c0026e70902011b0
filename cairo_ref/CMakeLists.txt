# The Cairo reference renderer.
vellum_module(cairo_ref
    SOURCES
        src/cairo_renderer.cpp
    PUBLIC_DEPS vellum::scene
    PRIVATE_DEPS PkgConfig::CAIRO)
