# The vocabulary shared by every module: Result<T> and the error funnel (header-only), the
# generated vellum/version.h, and the safe ways in: one bounded reader for every whole-input
# read and canonical-path checks (src/).
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/version.h.in
               ${PROJECT_BINARY_DIR}/generated/include/vellum/version.h @ONLY)
vellum_module(base
    SOURCES
        src/bounded_read.cpp
        src/path_policy.cpp)
target_include_directories(vellum_base PUBLIC
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated/include>)
