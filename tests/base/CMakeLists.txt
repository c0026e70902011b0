# The bounded reader and the path policy (base/src).
vellum_test(base_tests
    SOURCES
        bounded_read_test.cpp
        path_policy_test.cpp
    DEPS vellum::base
    LABEL base)
