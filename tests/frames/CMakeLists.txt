# Tests of the frame engine: one program per file of engine/frames that they test.
foreach(stem value symbol_table chunked_vector yaml_tree frame_loader inheritance knowledge_base demon_registry generic_demons working_state trace why query validation suggest)
  apo_test(frames_${stem}_test SOURCES ${stem}_test.cpp DEPS apo::frames)
endforeach()
