# What the tests of every module share (header-only), and their own tests.
apo_test(support_scratch_folder_test SOURCES scratch_folder_test.cpp DEPS apo::core)
apo_test(support_svg_reader_test SOURCES svg_reader_test.cpp DEPS LibXml2::LibXml2 Eigen3::Eigen)
apo_test(support_chromium_test SOURCES chromium_test.cpp DEPS PNG::PNG)
# The second, independent renderer of captures (a z-buffer rasteriser), checked against the simulator's
# ray caster and, end to end, by `apo observe` on its captures.
apo_test(support_zbuffer_renderer_test SOURCES zbuffer_renderer_test.cpp
  DEPS apo::observation apo::pipeline nlohmann_json::nlohmann_json)
add_dependencies(support_zbuffer_renderer_test apo)
