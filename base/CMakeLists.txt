# Header-only vocabulary shared by every module: Result<T> and the error funnel, and the
# generated vellum/version.h.
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/version.h.in
               ${PROJECT_BINARY_DIR}/generated/include/vellum/version.h @ONLY)
add_library(vellum_base INTERFACE)
add_library(vellum::base ALIAS vellum_base)
set_target_properties(vellum_base PROPERTIES EXPORT_NAME base)
target_include_directories(vellum_base INTERFACE
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated/include>
    $<INSTALL_INTERFACE:include>)
target_compile_features(vellum_base INTERFACE cxx_std_20)
set_property(GLOBAL APPEND PROPERTY VELLUM_MODULES base)
