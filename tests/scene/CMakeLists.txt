vellum_test(scene_tests
    SOURCES
        canvas_test.cpp
        group_transform_test.cpp
    DEPS vellum::scene
    LABEL scene)

# The work budget (scene/work_budget.h), checked on parsed documents too: the fixtures, the
# perf scenes and the resvg corpus of ../shared (skipped when absent).
vellum_test(work_budget_tests
    SOURCES
        work_budget_test.cpp
    DEPS vellum::scene vellum::svg vellum::text
    LABEL scene)
target_compile_definitions(work_budget_tests PRIVATE VELLUM_SHARED_DIR="${VELLUM_SHARED_DIR}")
