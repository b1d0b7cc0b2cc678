apo_module(frames
  SOURCES
    value.cpp
    diagnostic.cpp
    symbol_table.cpp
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
  DEPS apo::core yaml-cpp nlohmann_json::nlohmann_json)
