apo_module(demons
  SOURCES pose_value.cpp grasp.cpp finger_check.cpp suction.cpp task_environment.cpp assembly_demons.cpp
    instantiation.cpp
  DEPS apo::recognition apo::world apo::geometry apo::frames Eigen3::Eigen)
# The finger check's FCL and the trace details' JSON stay behind the headers.
target_link_libraries(apo_demons PRIVATE fcl nlohmann_json::nlohmann_json)
