# One benchmark program per concept of engine/geometry.
apo_benchmark(relation_bench SOURCES relation_bench.cpp DEPS apo::geometry)
apo_benchmark(contact_bench SOURCES contact_bench.cpp DEPS apo::geometry apo::world fcl assimp::assimp)
