# Runs the built vellum executable (docs/architecture.md §6 contract).
vellum_test(cli_tests
    SOURCES
        cli_test.cpp
    DEPS vellum::image
    LABEL cli)
target_compile_definitions(cli_tests PRIVATE VELLUM_CLI_PATH="$<TARGET_FILE:vellum>")
add_dependencies(cli_tests vellum)
