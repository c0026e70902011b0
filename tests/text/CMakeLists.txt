vellum_test(text_tests
    SOURCES
        font_test.cpp
        database_test.cpp
        shape_test.cpp
        outline_test.cpp
        atlas_test.cpp
        layout_test.cpp
    DEPS vellum::text vellum::text_internal
    LABEL text)
# The resvg corpus fonts, when ../shared exists; tests that need them skip otherwise.
target_compile_definitions(text_tests PRIVATE VELLUM_SHARED_FONTS_DIR="${VELLUM_SHARED_DIR}/conformance/resvg/fonts")
