# Header-only vocabulary shared by every module: Result<T> and the error funnel.
add_library(vellum_base INTERFACE)
add_library(vellum::base ALIAS vellum_base)
target_include_directories(vellum_base INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
