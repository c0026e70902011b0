vellum_test(vector_tests
    SOURCES
        transform_test.cpp
        path_builder_test.cpp
        bounds_test.cpp
        winding_test.cpp
        flatten_test.cpp
        stroke_test.cpp
        dash_test.cpp
        contains_test.cpp
    DEPS vellum::vector
    LABEL vector)
