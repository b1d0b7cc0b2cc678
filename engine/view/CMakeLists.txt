# Pictures of apo's results as SVG text: the Gaussian sphere of a relation (Fig. 8 of the paper) and the
# procedure graph laid out by Graphviz's library (Fig. 10). Writing the files is the caller's (the
# command writes them atomically through engine/pipeline/output_files.hpp).
find_package(PkgConfig REQUIRED)
pkg_check_modules(GVC REQUIRED IMPORTED_TARGET libgvc)
apo_module(view
  SOURCES sphere_projection.cpp gaussian_sphere.cpp procedure_graph_svg.cpp svg_text.cpp
  DEPS apo::recognition apo::geometry apo::core Eigen3::Eigen)
target_link_libraries(apo_view PRIVATE PkgConfig::GVC)  # Graphviz stays behind procedure_graph_svg.hpp
