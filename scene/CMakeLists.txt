# The document model, the Canvas recording API and the Renderer interface.
vellum_module(scene
    SOURCES
        src/canvas.cpp
    PUBLIC_DEPS vellum::vector vellum::fill vellum::image)
