# Geometry benchmarks: flattening segment counts and throughput, stroking throughput.
vellum_bench(vector_bench SOURCES vector_bench.cpp DEPS vellum::vector)
