apo_test(procedure_graph_test SOURCES procedure_graph_test.cpp DEPS apo::recognition)
apo_test(manipulated_object_test SOURCES manipulated_object_test.cpp DEPS apo::recognition)
apo_test(disassembly_path_test SOURCES disassembly_path_test.cpp DEPS apo::recognition)
apo_test(task_recognition_test SOURCES task_recognition_test.cpp DEPS apo::recognition apo::world)
