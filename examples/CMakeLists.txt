add_executable(illustration illustration.cpp)
target_link_libraries(illustration PRIVATE vellum::scene vellum::cairo_ref vellum::image)
vellum_target_defaults(illustration)
if(VELLUM_WITH_GL)
    # Stipples through the C++ API, rendered by GL (default) or Cairo (issue #4 item 4).
    add_executable(stipples stipples.cpp)
    target_link_libraries(stipples
        PRIVATE vellum::scene vellum::gl_backend vellum::cairo_ref vellum::image)
    vellum_target_defaults(stipples)
endif()
