# Headers of engine/geometry/detail/ are internal: included by the module's own .cpp files and tests only.
# assimp, FCL and Boost are hidden behind the public headers, so they are PRIVATE (a module that uses
# one of them itself, as recognition and demons use FCL, links it on its own).
apo_module(geometry
  SOURCES relation.cpp sweep.cpp
    pose.cpp mesh.cpp broad_phase.cpp coarse_surface.cpp polyhedron.cpp penetration.cpp contact.cpp
    pose_correction.cpp planar_face.cpp inscribed_circle.cpp
  DEPS apo::frames Eigen3::Eigen)
target_link_libraries(apo_geometry PRIVATE assimp::assimp fcl Boost::boost)
# Boost.Geometry's templates trip GCC 12's -Wmaybe-uninitialized (false positives inside boost/).
set_source_files_properties(polyhedron.cpp contact.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
