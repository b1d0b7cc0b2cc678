apo_module(demons
  SOURCES pose_value.cpp grasp.cpp finger_check.cpp suction.cpp task_environment.cpp free_path.cpp
    assembly_demons.cpp instantiation.cpp
  DEPS apo::recognition apo::world apo::geometry apo::frames Eigen3::Eigen)
# The finger check's FCL, the free path's OMPL and the trace details' JSON stay behind the headers. OMPL's
# headers are system ones: their warnings are not ours.
target_link_libraries(apo_demons PRIVATE fcl nlohmann_json::nlohmann_json ${APO_OMPL_LIBRARY})
target_include_directories(apo_demons SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
