vellum_test(gl_backend_tests
    SOURCES
        gl_backend_test.cpp
        gl_plan_test.cpp
    DEPS vellum::gl_backend vellum::gl_backend_internal vellum::cairo_ref vellum::image
         vellum::vector
    LABEL gl_backend)
