# What the tests of every module share (header-only), and its own test.
apo_test(support_scratch_folder_test SOURCES scratch_folder_test.cpp DEPS apo::core)
