apo_module(recognition
  SOURCES procedure_graph.cpp manipulated_object.cpp interpenetration.cpp disassembly_path.cpp
    task_recognition.cpp applicability.cpp task_model_choice.cpp parameters.cpp gripper.cpp
  DEPS apo::world apo::geometry apo::frames Eigen3::Eigen)
target_link_libraries(apo_recognition PRIVATE fcl)  # the interpenetration check's sweep, hidden
