# The core module: what every other module may use (the failure kinds, reading a user's file, UTF-8).
apo_module(core
  SOURCES
    input_error.cpp
    input_file.cpp
    utf8.cpp
    demand.cpp
    number_text.cpp)
