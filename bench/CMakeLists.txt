# One Google Benchmark program per area (STYLE.md).
function(vellum_bench name)
    cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_DEPS} benchmark::benchmark)
    vellum_target_defaults(${name})
endfunction()

include(${CMAKE_CURRENT_SOURCE_DIR}/vector_bench.cmake)
# The renderer benchmarks time GL beside Cairo.
if(VELLUM_WITH_GL)
    include(${CMAKE_CURRENT_SOURCE_DIR}/render_bench.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/text_bench.cmake)
endif()
