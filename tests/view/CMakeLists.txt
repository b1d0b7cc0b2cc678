# One test program per file of engine/view. They parse the SVGs with libxml2 and read the browser's
# screenshots with libpng (tests/support/svg_reader.hpp, chromium.hpp).
foreach(stem sphere_projection gaussian_sphere procedure_graph_svg svg_text scene_html demonstration_html
        program_motion)
  apo_test(view_${stem}_test SOURCES ${stem}_test.cpp DEPS apo::view LibXml2::LibXml2 PNG::PNG)
endforeach()
target_link_libraries(view_scene_html_test PRIVATE nlohmann_json::nlohmann_json)  # reads the page's scene
target_link_libraries(view_demonstration_html_test PRIVATE nlohmann_json::nlohmann_json)
target_link_libraries(view_program_motion_test PRIVATE nlohmann_json::nlohmann_json)
# The .glb is read back by assimp, independent of the tinygltf that writes it (tests/support/glb_reader.hpp).
apo_test(view_gltf_export_test SOURCES gltf_export_test.cpp DEPS apo::view assimp::assimp)
target_link_libraries(view_program_motion_test PRIVATE apo::pipeline)  # the shipped knowledge base's model
