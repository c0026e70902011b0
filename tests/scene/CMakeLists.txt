vellum_test(scene_tests
    SOURCES
        canvas_test.cpp
        group_transform_test.cpp
        hit_test_test.cpp
    DEPS vellum::scene vellum::text_internal
    LABEL scene)
# DejaVu through tests/text/text_test_util.h (the corpus fonts are not used here).
target_compile_definitions(scene_tests PRIVATE
    VELLUM_SHARED_FONTS_DIR="${VELLUM_SHARED_DIR}/conformance/resvg/fonts")

if(VELLUM_WITH_SVG)
    # The work budget (scene/work_budget.h), checked on parsed documents too: the fixtures, the
    # perf scenes and the resvg corpus of ../shared (skipped when absent).
    vellum_test(work_budget_tests
        SOURCES
            work_budget_test.cpp
        DEPS vellum::scene vellum::svg vellum::text
        LABEL scene)
    target_compile_definitions(work_budget_tests PRIVATE VELLUM_SHARED_DIR="${VELLUM_SHARED_DIR}")
endif()
