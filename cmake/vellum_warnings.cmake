# Strict warnings for every Vellum target (STYLE.md); -Werror only where CI asks for it.
function(vellum_target_defaults target)
    target_compile_options(${target} PRIVATE
        -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion
        -Wdouble-promotion -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual
        -Wimplicit-fallthrough
        # Geometry and paint maths must not move with FMA contraction (STYLE.md).
        -ffp-contract=off)
    if(VELLUM_WERROR)
        target_compile_options(${target} PRIVATE -Werror)
    endif()
endfunction()

# vellum_module(NAME SOURCES ... DEPS ...): a static library `vellum_NAME` with the alias
# `vellum::NAME`, public headers under NAME/include.
function(vellum_module name)
    cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
    add_library(vellum_${name} STATIC ${ARG_SOURCES})
    add_library(vellum::${name} ALIAS vellum_${name})
    target_include_directories(vellum_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                               PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
    target_link_libraries(vellum_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
    vellum_target_defaults(vellum_${name})
endfunction()
