# Benchmarks of the observation module.
# Temporal segmentation (target: more than 1000 frames a second at 640x480) and simulator rendering.
apo_benchmark(segmentation_bench SOURCES segmentation_bench.cpp DEPS apo::observation)
apo_benchmark(render_bench SOURCES render_bench.cpp DEPS apo::observation)
# Recognition and pose fit from two 640x480 range images (target: one task under 100 ms).
apo_benchmark(pose_fit_bench SOURCES pose_fit_bench.cpp DEPS apo::observation)
# The noise sweep's comparison of observed and true world models (run by noise_sweep.sh, by hand).
add_executable(observed_world_errors observed_world_errors.cpp)
target_link_libraries(observed_world_errors PRIVATE apo::planning apo::geometry nlohmann_json::nlohmann_json)
apo_warnings(observed_world_errors)
# Development harness: observe a capture with settings given on the command line (by hand).
add_executable(observe_experiment observe_experiment.cpp)
target_link_libraries(observe_experiment PRIVATE apo::observation apo::planning apo::demons)
apo_warnings(observe_experiment)
# Captures from the second, independent renderer of tests/support (run by renderer_sweep.sh, by hand).
add_executable(zbuffer_capture zbuffer_capture.cpp)
target_link_libraries(zbuffer_capture PRIVATE apo::observation apo::pipeline)
target_include_directories(zbuffer_capture PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(zbuffer_capture PRIVATE APO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
apo_warnings(zbuffer_capture)
