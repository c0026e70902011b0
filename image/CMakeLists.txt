# Pixels, PNG I/O and image comparison.
vellum_module(image
    SOURCES
        src/pixmap.cpp
        src/png.cpp
        src/diff.cpp
    PUBLIC_DEPS vellum::base
    PRIVATE_DEPS PNG::PNG)
