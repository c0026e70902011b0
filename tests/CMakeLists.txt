find_package(GTest REQUIRED)
include(GoogleTest)

# Where the read-only shared material (conformance corpus) lives; tests that need it skip
# cleanly when it is absent, as in a user's clone.
set(VELLUM_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "The shared/ folder")

# vellum_test(NAME SOURCES ... DEPS ... LABEL label): one GoogleTest binary per module.
function(vellum_test name)
    cmake_parse_arguments(ARG "" "LABEL" "SOURCES;DEPS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE
        VELLUM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
        VELLUM_FIXTURES_DIR="${CMAKE_SOURCE_DIR}/fixtures"
        VELLUM_TEST_OUT_DIR="${CMAKE_BINARY_DIR}/test-out")
    vellum_target_defaults(${name})
    gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST PROPERTIES LABELS ${ARG_LABEL})
endfunction()

foreach(suite vector fill text image scene cairo_ref svg gl_backend cli robustness conformance)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/CMakeLists.txt)
        add_subdirectory(${suite})
    endif()
endforeach()
