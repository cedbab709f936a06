# Tests of the segmentation area (object boundaries, skeletons, skeleton lenses, Mesh_3 meshes of
# labelled volumes): one executable, test_segmentation.
find_package(Boost REQUIRED COMPONENTS unit_test_framework)
set(LENS4D_MRICRON_DIR "/usr/share/mricron/templates" CACHE PATH
  "Directory of ch2.nii.gz and aal.nii.gz (Debian package mricron-data)")
set(LENS4D_CGAL_DATA_ARCHIVE "/usr/share/doc/libcgal-dev/data.tar.gz" CACHE FILEPATH
  "CGAL's data archive (Debian package libcgal-demo)")
# liver.inr.gz (also extracted by test/io; done here too so that this area stands alone)
if(NOT EXISTS ${CMAKE_BINARY_DIR}/data/images/liver.inr.gz AND EXISTS ${LENS4D_CGAL_DATA_ARCHIVE})
  execute_process(COMMAND ${CMAKE_COMMAND} -E tar xzf ${LENS4D_CGAL_DATA_ARCHIVE}
    data/images/liver.inr.gz WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
endif()
add_executable(test_segmentation test_segmentation_main.cpp test_skeleton_lens.cpp
  test_labeled_mesh.cpp test_object_lens.cpp test_object_lens_entry.cpp)
target_link_libraries(test_segmentation PRIVATE CGAL_Lens4D::CGAL_Lens4D Boost::unit_test_framework)
target_compile_definitions(test_segmentation PRIVATE BOOST_TEST_DYN_LINK
  LENS4D_MRICRON_DIR="${LENS4D_MRICRON_DIR}"
  LENS4D_LIVER_PATH="${CMAKE_BINARY_DIR}/data/images/liver.inr.gz")
target_compile_options(test_segmentation PRIVATE -Wall -Wextra)
add_test(NAME segmentation COMMAND test_segmentation --report_level=short --run_test=!object_lens)
# object lenses (issue 13): several pipeline runs each, their own entry to stay within a minute
add_test(NAME segmentation_object_lens COMMAND test_segmentation --report_level=short
  --run_test=object_lens)
# Determinism across processes (issue 4): the skeleton lens of the left hippocampus computed by
# two processes whose heaps are laid out differently must be bit-identical.
add_executable(skeleton_digest skeleton_digest.cpp)
target_link_libraries(skeleton_digest PRIVATE CGAL_Lens4D::CGAL_Lens4D)
target_compile_options(skeleton_digest PRIVATE -Wall -Wextra)
add_test(NAME segmentation_determinism COMMAND ${CMAKE_COMMAND}
  -DPROGRAM=$<TARGET_FILE:skeleton_digest> -DVOLUME=${LENS4D_MRICRON_DIR}/aal.nii.gz -DLABEL=37
  -DNOISE_A=0 -DNOISE_B=5 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_twice.cmake)
# ... and the Mesh_3 mesh of liver.inr.gz (Mesh_3's default sliver perturbation and exudation
# stopped on a wall-clock limit)
add_test(NAME segmentation_mesh_determinism COMMAND ${CMAKE_COMMAND}
  -DPROGRAM=$<TARGET_FILE:skeleton_digest> -DVOLUME=${CMAKE_BINARY_DIR}/data/images/liver.inr.gz
  -DLABEL=mesh -DNOISE_A=0 -DNOISE_B=5 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_twice.cmake)
