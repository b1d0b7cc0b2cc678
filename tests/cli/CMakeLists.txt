# End-to-end tests of the `apo` command: one *_command_test.cpp per subcommand file in engine/cli/.
file(GLOB APO_CLI_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
foreach(source IN LISTS APO_CLI_TESTS)
  get_filename_component(stem ${source} NAME_WE)
  apo_test(cli_${stem} SOURCES ${source} DEPS nlohmann_json::nlohmann_json Eigen3::Eigen LibXml2::LibXml2)
  target_include_directories(cli_${stem} PRIVATE ${PROJECT_SOURCE_DIR})
  add_dependencies(cli_${stem} apo)
endforeach()
# `apo view --out FILE.glb` is read back by assimp and compared with the mesh file as the project reads it.
target_link_libraries(cli_view_command_test PRIVATE apo::geometry assimp::assimp PNG::PNG)
# Progress shows on a pseudo-terminal only (tests/cli/run_apo_stderr.hpp: openpty).
target_link_libraries(cli_sense_command_test PRIVATE util)
target_link_libraries(cli_observe_command_test PRIVATE util PNG::PNG)  # reads --debug-images
