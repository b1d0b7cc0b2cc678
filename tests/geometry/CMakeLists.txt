# One test program per file of engine/geometry. assimp and Boost are private to apo::geometry: the tests
# that use them directly link them.
apo_test(relation_test SOURCES relation_test.cpp DEPS apo::geometry)
apo_test(sweep_test SOURCES sweep_test.cpp DEPS apo::geometry)
apo_test(pose_test SOURCES pose_test.cpp DEPS apo::geometry)
apo_test(mesh_test SOURCES mesh_test.cpp DEPS apo::geometry assimp::assimp)
apo_test(broad_phase_test SOURCES broad_phase_test.cpp DEPS apo::geometry)
apo_test(coarse_surface_test SOURCES coarse_surface_test.cpp DEPS apo::geometry Boost::boost)
target_compile_options(coarse_surface_test PRIVATE -Wno-maybe-uninitialized)  # Boost.Geometry false positives
apo_test(polyhedron_test SOURCES polyhedron_test.cpp DEPS apo::geometry Boost::boost)
target_compile_options(polyhedron_test PRIVATE -Wno-maybe-uninitialized)  # Boost.Geometry false positives
apo_test(penetration_test SOURCES penetration_test.cpp DEPS apo::geometry)
apo_test(contact_test SOURCES contact_test.cpp DEPS apo::geometry)
apo_test(pose_correction_test SOURCES pose_correction_test.cpp DEPS apo::geometry)
apo_test(angle_test SOURCES angle_test.cpp DEPS apo::geometry)
apo_test(planar_face_test SOURCES planar_face_test.cpp DEPS apo::geometry)
apo_test(inscribed_circle_test SOURCES inscribed_circle_test.cpp DEPS apo::geometry Boost::boost)
target_compile_options(inscribed_circle_test PRIVATE -Wno-maybe-uninitialized)  # Boost.Geometry false positives
