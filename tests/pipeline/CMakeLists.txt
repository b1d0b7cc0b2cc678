# One test program per file of engine/pipeline.
foreach(stem model plan demonstration_writer)
  apo_test(pipeline_${stem}_test SOURCES ${stem}_test.cpp DEPS apo::pipeline)
endforeach()
target_link_libraries(pipeline_demonstration_writer_test PRIVATE yaml-cpp)  # reads what it wrote
