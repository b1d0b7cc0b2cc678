apo_module(demons
  SOURCES pose_value.cpp grasp.cpp finger_check.cpp task_environment.cpp assembly_demons.cpp
    instantiation.cpp
  DEPS apo::recognition apo::world apo::geometry apo::frames Eigen3::Eigen fcl nlohmann_json::nlohmann_json)
