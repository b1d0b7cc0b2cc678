apo_module(geometry
  SOURCES relation.cpp sweep.cpp
    pose.cpp mesh.cpp broad_phase.cpp coarse_surface.cpp polyhedron.cpp penetration.cpp contact.cpp
    pose_correction.cpp
  DEPS apo::frames Eigen3::Eigen assimp::assimp fcl Boost::boost)
# Boost.Geometry's templates trip GCC 12's -Wmaybe-uninitialized (false positives inside boost/).
set_source_files_properties(polyhedron.cpp contact.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
