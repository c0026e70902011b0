# Paints: colours, gradients (the ramp maths both renderers share and a CPU reference
# evaluation), image and scene patterns.
add_library(vellum_fill INTERFACE)
add_library(vellum::fill ALIAS vellum_fill)
target_include_directories(vellum_fill INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vellum_fill INTERFACE vellum::vector vellum::image)
