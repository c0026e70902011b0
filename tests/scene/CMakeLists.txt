vellum_test(scene_tests
    SOURCES
        canvas_test.cpp
    DEPS vellum::scene
    LABEL scene)
