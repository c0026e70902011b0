cmake_minimum_required(VERSION 3.22)
project(vellum VERSION 0.2.0 LANGUAGES C CXX
        DESCRIPTION "2D vector illustration engine: OpenGL stencil-then-cover and Cairo renderers"
        HOMEPAGE_URL "https://example.invalid/vellum")

# The language level is a property of the targets (cxx_std_20 on every public target, so a
# consumer's compiler is told too); these only keep Vellum's own sources strict.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

# Only a top-level build owns the cache and the output layout; as a subproject (FetchContent,
# add_subdirectory) Vellum leaves the parent's settings alone.
if(PROJECT_IS_TOP_LEVEL)
    set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
    if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
        set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
    endif()
    set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endif()

option(VELLUM_WERROR "Treat warnings as errors (CI)" OFF)
option(VELLUM_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(VELLUM_SANITIZE_THREADS "Build with ThreadSanitizer (the threaded tests in .ci/run)" OFF)
option(VELLUM_BUILD_TESTS "Build the GoogleTest suites" ${PROJECT_IS_TOP_LEVEL})
option(VELLUM_BUILD_BENCH "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(VELLUM_BUILD_EXAMPLES "Build the examples" ${PROJECT_IS_TOP_LEVEL})
option(VELLUM_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang only)" OFF)
option(VELLUM_WITH_GL "Build the OpenGL renderer (needs OSMesa's and EGL's headers)" ON)
option(VELLUM_WITH_SVG "Build the SVG reader and the vellum CLI (needs libxml2)" ON)
option(VELLUM_INSTALL "Generate install rules (headers, libraries, CLI, CMake package, vellum.pc)"
       ON)

include(cmake/vellum_warnings.cmake)

find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED)
find_package(PNG REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)
pkg_check_modules(HARFBUZZ REQUIRED IMPORTED_TARGET harfbuzz)
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig)
if(VELLUM_WITH_SVG)
    pkg_check_modules(LIBXML2 REQUIRED IMPORTED_TARGET libxml-2.0)
endif()
if(VELLUM_WITH_GL)
    pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
    pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
endif()

if(VELLUM_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                        -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()
if(VELLUM_SANITIZE_THREADS)
    add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
    add_link_options(-fsanitize=thread)
endif()
if(VELLUM_BUILD_FUZZERS)
    # Coverage instrumentation for everything, so libFuzzer sees edges inside the library.
    add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Modules, in dependency order (docs/architecture.md §1); each adds itself to
# VELLUM_MODULES (cmake/vellum_warnings.cmake's vellum_module).
add_subdirectory(base)
add_subdirectory(vector)
add_subdirectory(fill)
add_subdirectory(text)
add_subdirectory(image)
add_subdirectory(scene)
add_subdirectory(cairo_ref)
if(VELLUM_WITH_GL)
    add_subdirectory(gl_backend)
endif()
if(VELLUM_WITH_SVG)
    add_subdirectory(svg)
    add_subdirectory(cli)
endif()

# Vellum::vellum: every module that was built, for callers who want all of it.
add_library(vellum_all INTERFACE)
add_library(vellum::vellum ALIAS vellum_all)
set_target_properties(vellum_all PROPERTIES EXPORT_NAME vellum)
get_property(vellum_modules GLOBAL PROPERTY VELLUM_MODULES)
foreach(module IN LISTS vellum_modules)
    target_link_libraries(vellum_all INTERFACE vellum_${module})
endforeach()

if(VELLUM_INSTALL)
    include(cmake/vellum_install.cmake)
endif()

if(VELLUM_BUILD_EXAMPLES)
    add_subdirectory(examples)
endif()
if(VELLUM_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
if(VELLUM_BUILD_BENCH)
    find_package(benchmark REQUIRED)
    add_subdirectory(bench)
endif()
if(VELLUM_BUILD_FUZZERS)
    add_subdirectory(fuzz)
endif()
