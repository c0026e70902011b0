# Fonts, shaping, outlines, glyph atlas and simple layout (docs/architecture.md §1). FreeType, HarfBuzz and
# fontconfig stay private: public headers use opaque handles.
vellum_module(text
    SOURCES
        src/font.cpp
        src/font_database.cpp
        src/utf8.cpp
        src/shape.cpp
        src/outline.cpp
        src/glyph_atlas.cpp
        src/layout.cpp
    PUBLIC_DEPS vellum::vector vellum::base
    PRIVATE_DEPS PkgConfig::FREETYPE PkgConfig::HARFBUZZ PkgConfig::FONTCONFIG)

# Tests reach the internals (font_impl.h, utf8.h) through this interface target (STYLE.md).
add_library(vellum_text_internal INTERFACE)
add_library(vellum::text_internal ALIAS vellum_text_internal)
target_include_directories(vellum_text_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(vellum_text_internal INTERFACE vellum::text PkgConfig::FREETYPE
                      PkgConfig::HARFBUZZ PkgConfig::FONTCONFIG)
