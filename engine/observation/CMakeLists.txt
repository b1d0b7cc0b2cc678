# Observation: sensor model and simulator, capture format, temporal segmentation, range-image
# difference, region segmentation, object identification, pose fit.
apo_module(observation
  SOURCES
    png_io.cpp
    ray_caster.cpp
    capture.cpp
    sensor_artefacts.cpp
    sensor_simulator.cpp
    temporal_segmentation.cpp
  DEPS Eigen3::Eigen embree apo::frames apo::geometry)

# Object recognition and pose fit from range images (range difference, planes, identification, ICP).
target_sources(apo_observation PRIVATE
  depth_noise.cpp point_cloud.cpp range_difference.cpp flying_pixels.cpp silhouette.cpp
  plane_segmentation.cpp pose_fit.cpp
  model_symmetry.cpp model_identification.cpp physical_support.cpp observer.cpp capture_observer.cpp
  debug_images.cpp)
target_link_libraries(apo_observation PUBLIC apo::world apo::demons)
# Embree is in ray_caster.hpp's interface; PNG, the capture's YAML, nanoflann (detail/kd_tree.hpp) and
# NLopt stay behind the headers.
target_link_libraries(apo_observation PRIVATE PNG::PNG yaml-cpp nanoflann::nanoflann NLopt::nlopt)
