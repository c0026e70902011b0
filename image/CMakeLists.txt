# Pixels, PNG and JPEG I/O and image comparison.
find_package(JPEG REQUIRED)
vellum_module(image
    SOURCES
        src/pixmap.cpp
        src/png.cpp
        src/output_file.cpp
        src/jpeg.cpp
        src/diff.cpp
        src/halftone.cpp
    PUBLIC_DEPS vellum::base
    PRIVATE_DEPS PNG::PNG JPEG::JPEG)
