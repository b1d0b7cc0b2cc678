# Tests of the observation module: one program per file of engine/observation.
apo_test(png_io_test SOURCES png_io_test.cpp DEPS apo::observation)
