# libFuzzer targets (issue #6): configure with clang and -DVELLUM_BUILD_FUZZERS=ON (the `fuzz`
# preset). Each target links the library built with the same sanitizers, so a crash anywhere
# in the parse or the render is caught. How to run them: fuzz/README.md.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "VELLUM_BUILD_FUZZERS needs clang (libFuzzer): "
                        "CC=clang CXX=clang++ cmake --preset fuzz")
endif()

function(vellum_fuzzer name)
    cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_DEPS})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
    vellum_target_defaults(${name})
endfunction()

vellum_fuzzer(svg_fuzzer SOURCES svg_fuzzer.cpp DEPS vellum::svg vellum::cairo_ref)
vellum_fuzzer(path_data_fuzzer SOURCES path_data_fuzzer.cpp DEPS vellum::svg)
