# libFuzzer targets, one per loader of user input (docs/fuzzing.md). Built only with APO_BUILD_FUZZERS=ON
# and clang++, in the sanitizer build folder (scripts/configure.sh with APO_SANITIZE=1, build-asan): the
# top CMakeLists.txt then compiles every library with -fsanitize=fuzzer-no-link,address,undefined.
set(APO_FUZZ_TARGETS frames world demonstration program capture png mesh classify)
foreach(stem IN LISTS APO_FUZZ_TARGETS)
  add_executable(${stem}_fuzz ${stem}_fuzz.cpp)
  target_include_directories(${stem}_fuzz PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${stem}_fuzz PRIVATE APO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(${stem}_fuzz PRIVATE -fsanitize=fuzzer)
  apo_warnings(${stem}_fuzz)
endforeach()
target_link_libraries(frames_fuzz PRIVATE apo::frames)
target_link_libraries(world_fuzz PRIVATE apo::world)
target_link_libraries(demonstration_fuzz PRIVATE apo::planning)
target_link_libraries(program_fuzz PRIVATE apo::planning)
target_link_libraries(capture_fuzz PRIVATE apo::observation)
target_link_libraries(png_fuzz PRIVATE apo::observation)
target_link_libraries(mesh_fuzz PRIVATE apo::geometry)
# The command's plumbing (engine/cli/command.cpp, CLI11) and the knowledge base reader of parameters.yaml.
target_link_libraries(classify_fuzz PRIVATE apo_command)

# The seeds no shipped file provides (PNGs, a capture), written by the project's own writers.
add_executable(fuzz_make_seeds make_seeds.cpp)
target_include_directories(fuzz_make_seeds PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(fuzz_make_seeds PRIVATE APO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(fuzz_make_seeds PRIVATE apo::observation)
apo_warnings(fuzz_make_seeds)
