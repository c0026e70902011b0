# Robustness against hostile and damaged input (issue #6): in-process mutation testing, and the
# CLI run over mutated documents under time and memory limits.
vellum_test(robustness_tests
    SOURCES
        mutation_test.cpp
    DEPS vellum::svg vellum::cairo_ref vellum::text
    LABEL robustness)

# The mutation engine as a program, so the CLI test mutates exactly as the in-process one.
add_executable(mutate_docs mutate_docs.cpp)
target_compile_definitions(mutate_docs PRIVATE
    VELLUM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    VELLUM_FIXTURES_DIR="${PROJECT_SOURCE_DIR}/fixtures")
vellum_target_defaults(mutate_docs)

find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
    add_test(NAME cli_mutation
        COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli_mutation.py
            --vellum $<TARGET_FILE:vellum>
            --mutate-docs $<TARGET_FILE:mutate_docs>
            --workdir ${PROJECT_BINARY_DIR}/test-out/cli_mutation
            --count 200)
    set_tests_properties(cli_mutation PROPERTIES LABELS robustness TIMEOUT 900)
endif()

# The hostile suite (issue #12, hostile/run_hostile.py): hand-made attacks under a time limit
# and a memory cap, each a clean error or a render.
if(Python3_Interpreter_FOUND)
    set(hostile_flags)
    if(VELLUM_SANITIZE)
        set(hostile_flags --sanitized)
    endif()
    add_test(NAME hostile
        COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/hostile/run_hostile.py
            --vellum $<TARGET_FILE:vellum>
            --workdir ${PROJECT_BINARY_DIR}/test-out/hostile
            ${hostile_flags})
    set_tests_properties(hostile PROPERTIES LABELS robustness TIMEOUT 900)
endif()

# The soak test (issue #12, "long runs"): one GL and one Cairo renderer through 10,000 varied
# frames with resident memory and live GL objects checked flat after the warm-up. Under the
# sanitizers each frame costs ~20× more, so CI's ASan step runs fewer.
if(VELLUM_WITH_GL)
    add_executable(soak_test soak_test.cpp)
    target_link_libraries(soak_test PRIVATE vellum::gl_backend vellum::cairo_ref vellum::svg
        vellum::text)
    target_compile_definitions(soak_test PRIVATE
        VELLUM_FIXTURES_DIR="${CMAKE_SOURCE_DIR}/fixtures")
    vellum_target_defaults(soak_test)
    if(VELLUM_SANITIZE)
        set(soak_frames 800)
    else()
        set(soak_frames 10000)
    endif()
    add_test(NAME soak COMMAND soak_test --frames ${soak_frames} --warmup 500)
    set_tests_properties(soak PROPERTIES LABELS robustness TIMEOUT 900)
endif()
