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

# vellum_module(NAME SOURCES ... PUBLIC_DEPS ... PRIVATE_DEPS ...): the library `vellum_NAME`
# (static by default, shared with BUILD_SHARED_LIBS=ON; position-independent either way, so a
# static Vellum links into a caller's shared library), with the alias `vellum::NAME`, exported
# as `Vellum::NAME`, public headers under NAME/include (installed under include/vellum/NAME/).
function(vellum_module name)
    cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
    add_library(vellum_${name} ${ARG_SOURCES})
    add_library(vellum::${name} ALIAS vellum_${name})
    set_target_properties(vellum_${name} PROPERTIES
        EXPORT_NAME ${name}
        POSITION_INDEPENDENT_CODE ON
        VERSION ${PROJECT_VERSION}
        SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
    target_include_directories(vellum_${name}
        PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
    # The public headers use C++20 (std::span, designated initialisers): say so to callers.
    target_compile_features(vellum_${name} PUBLIC cxx_std_20)
    target_link_libraries(vellum_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
    vellum_target_defaults(vellum_${name})
    set_property(GLOBAL APPEND PROPERTY VELLUM_MODULES ${name})
endfunction()
