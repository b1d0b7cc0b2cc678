# One test program per file of engine/planning. The generic demons (sum, kb-parameter) live with the
# command's registry, which the planner tests compile in.
set(APO_STANDARD_DEMONS ${PROJECT_SOURCE_DIR}/engine/cli/standard_demons.cpp)
apo_test(command_test SOURCES command_test.cpp DEPS apo::planning)
apo_test(program_test SOURCES program_test.cpp DEPS apo::planning)
apo_test(macro_expansion_test SOURCES macro_expansion_test.cpp DEPS apo::planning)
apo_test(macro_steps_test SOURCES macro_steps_test.cpp DEPS apo::planning)
apo_test(exporters_test SOURCES exporters_test.cpp DEPS apo::planning)
apo_test(planner_test SOURCES planner_test.cpp ${APO_STANDARD_DEMONS} DEPS apo::planning)
apo_test(replay_test SOURCES replay_test.cpp ${APO_STANDARD_DEMONS} DEPS apo::planning)
apo_test(demonstration_test SOURCES demonstration_test.cpp DEPS apo::planning)
