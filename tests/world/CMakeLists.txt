# One test program per file of engine/world.
apo_test(world_file_test SOURCES world_file_test.cpp DEPS apo::world)
apo_test(placed_environment_test SOURCES placed_environment_test.cpp DEPS apo::world)
