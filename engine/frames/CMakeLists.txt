apo_module(frames
  SOURCES source_error.cpp
  DEPS yaml-cpp nlohmann_json::nlohmann_json)
