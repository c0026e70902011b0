find_package(GTest REQUIRED)
include(GoogleTest)

# Where the read-only shared material (conformance corpus) lives; tests that need it skip
# cleanly when it is absent, as in a user's clone.
set(VELLUM_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The shared/ folder")

# vellum_test(NAME SOURCES ... DEPS ... LABEL label): one GoogleTest binary per module.
function(vellum_test name)
    cmake_parse_arguments(ARG "" "LABEL" "SOURCES;DEPS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE
        VELLUM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        VELLUM_FIXTURES_DIR="${PROJECT_SOURCE_DIR}/fixtures"
        VELLUM_TEST_OUT_DIR="${PROJECT_BINARY_DIR}/test-out")
    vellum_target_defaults(${name})
    gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST PROPERTIES LABELS ${ARG_LABEL})
endfunction()

set(suites base vector fill text image scene cairo_ref)
if(VELLUM_WITH_SVG)
    list(APPEND suites svg cli robustness conformance)
endif()
if(VELLUM_WITH_GL)
    list(APPEND suites gl_backend)
endif()
foreach(suite IN LISTS suites)
    add_subdirectory(${suite})
endforeach()
