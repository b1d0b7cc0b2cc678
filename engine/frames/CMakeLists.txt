apo_module(frames
  SOURCES
    source_error.cpp
    value.cpp
    diagnostic.cpp
    frame.cpp
    yaml_tree.cpp
    frame_loader.cpp
    inheritance.cpp
    knowledge_base.cpp
    demon_registry.cpp
    working_state.cpp
    trace.cpp
    why.cpp
    query.cpp
    validation.cpp
    suggest.cpp
  DEPS yaml-cpp nlohmann_json::nlohmann_json)
