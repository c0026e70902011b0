# The vellum executable (docs/architecture.md §6).
add_executable(vellum
    args.cpp
    batch.cpp
    compare.cpp
    fonts.cpp
    main.cpp
    progress.cpp
    render_document.cpp)
target_link_libraries(vellum PRIVATE vellum::svg vellum::cairo_ref vellum::gl_backend vellum::image)
target_compile_definitions(vellum PRIVATE VELLUM_VERSION="${PROJECT_VERSION}")
vellum_target_defaults(vellum)
