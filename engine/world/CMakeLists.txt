apo_module(world
  SOURCES world.cpp model_cache.cpp world_file.cpp kb_models.cpp placed_environment.cpp
  DEPS apo::geometry apo::frames nlohmann_json::nlohmann_json Eigen3::Eigen)
# Only the world reader sees yaml-cpp.
target_link_libraries(apo_world PRIVATE yaml-cpp)
