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
if(VELLUM_WITH_GL AND VELLUM_WITH_SVG)
    # Every Canvas call and hit testing, rendered by GL and Cairo and compared (issue #14).
    add_executable(canvas_tour canvas_tour.cpp)
    target_link_libraries(canvas_tour
        PRIVATE vellum::scene vellum::svg vellum::gl_backend vellum::cairo_ref vellum::image)
    vellum_target_defaults(canvas_tour)
endif()
