# One benchmark program per concept of engine/geometry.
apo_benchmark(relation_bench SOURCES relation_bench.cpp DEPS apo::geometry)
