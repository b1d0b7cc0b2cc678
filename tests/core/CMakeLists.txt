# Tests of the core module: one program per file of engine/core that they test.
foreach(stem input_file demand utf8 number_text)
  apo_test(core_${stem}_test SOURCES ${stem}_test.cpp DEPS apo::core)
endforeach()
