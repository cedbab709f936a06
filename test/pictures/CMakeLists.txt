# Tests of the pictures area: one executable, test_pictures.
#
# The real-data figures use ch2.nii.gz from the Debian package mricron-data; they are written to
# ${CMAKE_CURRENT_BINARY_DIR}/output for a human to look at.

find_package(Boost REQUIRED COMPONENTS unit_test_framework)

set(LENS4D_MRICRON_DIR "/usr/share/mricron/templates" CACHE PATH
  "Directory of ch2.nii.gz and aal.nii.gz (Debian package mricron-data)")

add_executable(test_pictures
  test_pictures_main.cpp
  test_pictures_render.cpp
  test_pictures_layout.cpp
  test_pictures_ch2.cpp
  test_pictures_sizes.cpp
  test_pictures_compare.cpp)
target_link_libraries(test_pictures PRIVATE CGAL_Lens4D::CGAL_Lens4D Boost::unit_test_framework)
target_compile_definitions(test_pictures PRIVATE BOOST_TEST_DYN_LINK
  LENS4D_CH2_PATH="${LENS4D_MRICRON_DIR}/ch2.nii.gz"
  # extracted from libcgal-demo's data.tar.gz by test/io/CMakeLists.txt at configure time
  LENS4D_SKULL_PATH="${CMAKE_BINARY_DIR}/data/images/skull_2.9.inr"
  LENS4D_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
target_compile_options(test_pictures PRIVATE -Wall -Wextra)
add_test(NAME pictures COMMAND test_pictures --report_level=short)
