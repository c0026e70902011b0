vellum_test(image_tests
    SOURCES
        png_test.cpp
        diff_test.cpp
        jpeg_test.cpp
        halftone_test.cpp
        output_path_test.cpp
    DEPS vellum::image PNG::PNG
    LABEL image)
