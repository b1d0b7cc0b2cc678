# One test program per file of engine/planning. The planner and replay tests plan the shipped examples
# with the model of the shipped knowledge base (engine/pipeline: its demon registry among them).
apo_test(command_test SOURCES command_test.cpp DEPS apo::planning)
apo_test(program_test SOURCES program_test.cpp DEPS apo::planning)
apo_test(macro_expansion_test SOURCES macro_expansion_test.cpp DEPS apo::planning)
apo_test(macro_steps_test SOURCES macro_steps_test.cpp DEPS apo::planning)
apo_test(exporters_test SOURCES exporters_test.cpp DEPS apo::planning)
apo_test(planner_test SOURCES planner_test.cpp DEPS apo::planning apo::pipeline)
apo_test(replay_test SOURCES replay_test.cpp DEPS apo::planning apo::pipeline)
apo_test(demonstration_test SOURCES demonstration_test.cpp DEPS apo::planning)
