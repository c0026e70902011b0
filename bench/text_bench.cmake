# Text: shaping throughput and glyph-atlas insertion/lookup (STYLE.md: one program per area).
vellum_bench(text_bench
    SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/text_bench.cpp
    DEPS vellum::text)
