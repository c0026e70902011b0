# The five performance workloads of ../shared/perf/gen_scenes.py, built in C++ with fixed seeds
# and rendered through GL analytic, GL msaa and Cairo in one run. Not part of ctest.
vellum_bench(render_bench
    SOURCES render_bench.cpp
    DEPS vellum::gl_backend vellum::cairo_ref vellum::scene vellum::vector)
