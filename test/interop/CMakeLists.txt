# Tests of the interop adapters (include/CGAL_Lens4D/interop/): C3T3, CGAL FaceGraphs
# (Surface_mesh, Polyhedron_3, OpenMesh), Eigen V/T. One executable; the C3T3 and face-graph
# cases are in their own translation units (CGAL's triangulation and OpenMesh headers compile
# once each).
find_package(Boost REQUIRED COMPONENTS unit_test_framework)
add_executable(test_interop test_interop_main.cpp test_interop_c3t3.cpp
  test_interop_face_graph.cpp test_interop_eigen.cpp)
target_link_libraries(test_interop PRIVATE CGAL_Lens4D::CGAL_Lens4D Boost::unit_test_framework)
target_compile_definitions(test_interop PRIVATE BOOST_TEST_DYN_LINK)
target_compile_options(test_interop PRIVATE -Wall -Wextra)
add_test(NAME interop COMMAND test_interop --report_level=short)
# OpenMesh's VectorT leaves its coordinates uninitialised by design (PropertyT::push_back
# copies one): GCC's -Wmaybe-uninitialized fires inside OpenMesh's headers.
set_source_files_properties(test_interop_face_graph.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
