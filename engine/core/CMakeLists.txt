# The core module: what every other module may use (the failure kinds, reading a user's file).
apo_module(core
  SOURCES
    input_error.cpp
    input_file.cpp
    demand.cpp)
