# Tests of the observation module: one program per file of engine/observation.
foreach(stem png_io ray_caster capture sensor_artefacts sensor_simulator temporal_segmentation)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${stem}_test.cpp")
    apo_test(${stem}_test SOURCES ${stem}_test.cpp DEPS apo::observation)
  endif()
endforeach()
# Recognition and pose fit from range images (scenes from tests/observation/observation_scenes.hpp).
foreach(stem depth_noise point_cloud range_difference flying_pixels silhouette plane_segmentation pose_fit model_symmetry model_identification physical_support observer capture_observer)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${stem}_test.cpp")
    apo_test(${stem}_test SOURCES ${stem}_test.cpp DEPS apo::observation)
  endif()
endforeach()
target_link_libraries(png_io_test PRIVATE PNG::PNG)  # writes malformed PNGs with libpng itself
# The debug pictures, and one of them as headless Chromium shows it (tests/support/chromium.hpp).
apo_test(debug_images_test SOURCES debug_images_test.cpp DEPS apo::observation PNG::PNG)
