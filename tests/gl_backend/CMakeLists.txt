vellum_test(gl_backend_tests
    SOURCES
        gl_backend_test.cpp
        gl_degenerate_test.cpp
        gl_exit_test.cpp
        gl_plan_test.cpp
    DEPS vellum::gl_backend vellum::gl_backend_internal vellum::cairo_ref vellum::image
         vellum::vector
    LABEL gl_backend)

# Paints (issue #4): gradients, images and pattern tiles against CPU references.
vellum_test(gl_paint_tests
    SOURCES
        gl_paint_test.cpp
    DEPS vellum::gl_backend vellum::gl_backend_internal vellum::cairo_ref vellum::image
         vellum::vector
    LABEL gl_backend)

# Atlas and outline text against cairo_show_glyphs / cairo_glyph_path (issue #5).
vellum_test(gl_text_tests
    SOURCES
        gl_text_test.cpp
    DEPS vellum::gl_backend vellum::gl_backend_internal vellum::cairo_ref vellum::image
         vellum::text
    LABEL gl_backend)

# Clips and masks (issue #6) against Cairo, sharing tests/cairo_ref/mask_scenes.h.
vellum_test(gl_mask_tests
    SOURCES
        gl_mask_test.cpp
    DEPS vellum::gl_backend vellum::cairo_ref vellum::image vellum::vector
    LABEL gl_backend)

# Hatches and stipples (issue #4 items 4 and 7) against fill/hatch.h's CPU reference and Cairo.
vellum_test(gl_hatch_tests
    SOURCES
        gl_hatch_test.cpp
    DEPS vellum::gl_backend vellum::gl_backend_internal vellum::cairo_ref vellum::image
         vellum::vector
    LABEL gl_backend)

# The --halftone screen (issue #4 item 5): GL's GPU pass and the Cairo path against
# apply_halftone, byte for byte.
vellum_test(gl_halftone_tests
    SOURCES
        gl_halftone_test.cpp
    DEPS vellum::gl_backend vellum::cairo_ref vellum::image vellum::vector
    LABEL gl_backend)

# Threads (issue #14 item 5): several threads, each with its own GL and Cairo renderer, give
# the bytes of one thread; .ci/run builds and runs it under ThreadSanitizer too.
if(VELLUM_WITH_SVG)
    vellum_test(thread_tests
        SOURCES
            threads_test.cpp
        DEPS vellum::gl_backend vellum::cairo_ref vellum::svg vellum::text vellum::image
        LABEL threads)
endif()

# Canvas (issue #14 item 3): every drawing call against Cairo, with probes of what each means;
# draw_scene is shown with a parsed SVG document.
if(VELLUM_WITH_SVG)
    vellum_test(gl_canvas_tests
        SOURCES
            gl_canvas_test.cpp
        DEPS vellum::gl_backend vellum::cairo_ref vellum::image vellum::scene vellum::svg
             vellum::text
        LABEL gl_backend)
endif()
