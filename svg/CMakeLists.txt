# zlib: SVGZ images (image.cpp).
find_package(ZLIB REQUIRED)
# SVG subset → Scene, with diagnostics (issue #2 first subset; #6 the rest).
vellum_module(svg
    SOURCES
        src/color_parser.cpp
        src/css.cpp
        src/css_match.cpp
        src/hatch.cpp
        src/href_chain.cpp
        src/image.cpp
        src/markup_scan.cpp
        src/masking.cpp
        src/number_parser.cpp
        src/paint_server.cpp
        src/path_data.cpp
        src/style.cpp
        src/svg.cpp
        src/text.cpp
        src/xml.cpp
    # vellum::text is public: SvgOptions::fonts is a text::FontDatabase that callers build.
    PUBLIC_DEPS vellum::scene vellum::text
    PRIVATE_DEPS PkgConfig::LIBXML2 vellum::image ZLIB::ZLIB)

# Tests reach the private value parsers (colours, lengths, transforms) through this target
# (STYLE.md: internals through an internal interface target, not by making them public).
add_library(vellum_svg_internal INTERFACE)
add_library(vellum::svg_internal ALIAS vellum_svg_internal)
target_include_directories(vellum_svg_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(vellum_svg_internal INTERFACE vellum_svg)
