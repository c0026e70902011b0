# SVG subset → Scene, with diagnostics (issue #2 first subset; #6 the rest).
vellum_module(svg
    SOURCES
        src/path_data.cpp
        src/svg.cpp
    PUBLIC_DEPS vellum::scene
    PRIVATE_DEPS PkgConfig::LIBXML2)
