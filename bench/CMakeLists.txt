# One Google Benchmark program per area (STYLE.md).
function(vellum_bench name)
    cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_DEPS} benchmark::benchmark)
    vellum_target_defaults(${name})
endfunction()

foreach(program vector_bench render_bench text_bench)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${program}.cmake)
        include(${CMAKE_CURRENT_SOURCE_DIR}/${program}.cmake)
    endif()
endforeach()
