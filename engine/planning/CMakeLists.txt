apo_module(planning
  SOURCES command.cpp program.cpp macro_steps.cpp macro_expansion.cpp demonstration.cpp planner.cpp
    exporters.cpp replay.cpp
  DEPS apo::demons apo::recognition apo::world apo::geometry apo::frames)
# The program and demonstration readers' YAML and JSON stay behind the headers.
target_link_libraries(apo_planning PRIVATE yaml-cpp nlohmann_json::nlohmann_json)
