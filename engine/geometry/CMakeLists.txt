apo_module(geometry
  SOURCES relation.cpp sweep.cpp
  DEPS apo::frames Eigen3::Eigen)
