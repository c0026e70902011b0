vellum_test(cairo_ref_tests
    SOURCES
        cairo_renderer_test.cpp
    DEPS vellum::cairo_ref vellum::image
    LABEL cairo_ref)
