vellum_test(cairo_ref_tests
    SOURCES
        cairo_renderer_test.cpp
        cairo_mask_test.cpp
        cairo_degenerate_test.cpp
    DEPS vellum::cairo_ref vellum::image
    LABEL cairo_ref)

# Paints (issue #4): probes of the Cairo mapping and its premultiplied-stop emulation.
vellum_test(cairo_paint_tests
    SOURCES
        cairo_paint_test.cpp
    DEPS vellum::cairo_ref_internal vellum::image
    LABEL cairo_ref)

# Hatches and stipples (issue #4 item 4): Cairo's explicit-geometry rendering against the CPU
# reference of fill/hatch.h.
vellum_test(cairo_hatch_tests
    SOURCES
        cairo_hatch_test.cpp
    DEPS vellum::cairo_ref_internal vellum::image
    LABEL cairo_ref)
