# The pipelines of the `apo` command over one loaded Model (knowledge base, demons, parameters, procedure
# graph, mesh cache): recognise a pair of worlds, plan a demonstration, observe a capture, write a
# demonstration. Each command of engine/cli parses its options, loads the Model and calls one of them.
apo_module(pipeline
  SOURCES model.cpp run.cpp recognize_pair.cpp plan.cpp observe.cpp demonstration_writer.cpp output_files.cpp
  DEPS apo::observation apo::planning apo::demons apo::recognition apo::world apo::frames apo::core)
target_link_libraries(apo_pipeline PRIVATE yaml-cpp)  # the demonstration writer's emitter
