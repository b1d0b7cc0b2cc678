# One test program per file of engine/demons.
apo_test(pose_value_test SOURCES pose_value_test.cpp DEPS apo::demons)
apo_test(grasp_test SOURCES grasp_test.cpp DEPS apo::demons)
apo_test(finger_check_test SOURCES finger_check_test.cpp DEPS apo::demons)
apo_test(assembly_demons_test SOURCES assembly_demons_test.cpp DEPS apo::demons apo::planning apo::pipeline)
apo_test(suction_test SOURCES suction_test.cpp DEPS apo::demons apo::planning apo::pipeline)
apo_test(instantiation_test SOURCES instantiation_test.cpp DEPS apo::demons apo::planning apo::pipeline)
apo_test(free_path_test SOURCES free_path_test.cpp DEPS apo::demons apo::planning apo::pipeline)
