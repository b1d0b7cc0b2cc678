# One test program per file of engine/geometry.
apo_test(relation_test SOURCES relation_test.cpp DEPS apo::geometry)
apo_test(sweep_test SOURCES sweep_test.cpp DEPS apo::geometry)
