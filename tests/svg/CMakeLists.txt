vellum_test(svg_tests
    SOURCES
        path_data_test.cpp
        structure_test.cpp
        svg_test.cpp
        text_test.cpp
    DEPS vellum::svg_internal
    LABEL svg)
