# Observation: sensor model and simulator, capture format, temporal segmentation, range-image
# difference, region segmentation, object identification, pose fit.
apo_module(observation
  SOURCES
    png_io.cpp
    ray_caster.cpp
    capture.cpp
    sensor_simulator.cpp
    temporal_segmentation.cpp
  DEPS Eigen3::Eigen embree PNG::PNG yaml-cpp apo::frames)
