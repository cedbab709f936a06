# Tests of the volume I/O area: one executable, test_io.
#
# Real data comes from Debian packages (DATA.md): mricron-data (ch2.nii.gz, aal.nii.gz) and
# libcgal-demo (liver.inr.gz and skull_2.9.inr, inside /usr/share/doc/libcgal-dev/data.tar.gz,
# extracted here into ${CMAKE_BINARY_DIR}/data at configure time). The paths reach the test as
# compile definitions; a test whose file is missing fails with a message naming the package.

set(LENS4D_MRICRON_DIR "/usr/share/mricron/templates" CACHE PATH
  "Directory of ch2.nii.gz and aal.nii.gz (Debian package mricron-data)")
set(LENS4D_CGAL_DATA_ARCHIVE "/usr/share/doc/libcgal-dev/data.tar.gz" CACHE FILEPATH
  "CGAL's data archive (Debian package libcgal-demo)")

set(lens4d_cgal_members data/images/liver.inr.gz data/images/skull_2.9.inr)
set(lens4d_data_dir ${CMAKE_BINARY_DIR})
set(lens4d_missing_members "")
foreach(member ${lens4d_cgal_members})
  if(NOT EXISTS ${lens4d_data_dir}/${member})
    list(APPEND lens4d_missing_members ${member})
  endif()
endforeach()
if(lens4d_missing_members)
  if(EXISTS ${LENS4D_CGAL_DATA_ARCHIVE})
    execute_process(
      COMMAND ${CMAKE_COMMAND} -E tar xzf ${LENS4D_CGAL_DATA_ARCHIVE} ${lens4d_missing_members}
      WORKING_DIRECTORY ${lens4d_data_dir}
      RESULT_VARIABLE lens4d_tar_result)
    if(NOT lens4d_tar_result EQUAL 0)
      message(WARNING "test_io: cannot extract ${lens4d_missing_members} from "
        "${LENS4D_CGAL_DATA_ARCHIVE}; the INR data tests will fail")
    endif()
  else()
    message(WARNING "test_io: ${LENS4D_CGAL_DATA_ARCHIVE} is missing (apt-get install "
      "libcgal-demo); the INR data tests will fail")
  endif()
endif()

add_executable(test_io
  test_io_main.cpp
  test_volume_roundtrip.cpp
  test_volume_errors.cpp
  test_volume_real_data.cpp
  test_hostile_readers.cpp
  test_surface_readers.cpp)
target_link_libraries(test_io PRIVATE CGAL_Lens4D::CGAL_Lens4D Boost::unit_test_framework)
target_compile_definitions(test_io PRIVATE BOOST_TEST_DYN_LINK
  LENS4D_CH2_PATH="${LENS4D_MRICRON_DIR}/ch2.nii.gz"
  LENS4D_AAL_PATH="${LENS4D_MRICRON_DIR}/aal.nii.gz"
  LENS4D_LIVER_PATH="${lens4d_data_dir}/data/images/liver.inr.gz"
  LENS4D_SKULL_PATH="${lens4d_data_dir}/data/images/skull_2.9.inr"
  LENS4D_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output"
  LENS4D_IO_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_compile_options(test_io PRIVATE -Wall -Wextra)
# test_volume_errors.cpp makes bad NIfTI files with libnifti (found by src/io/CMakeLists.txt).
target_include_directories(test_io SYSTEM PRIVATE ${NIFTI2_INCLUDE_DIR} ${NIFTI2_INCLUDE_DIR}/nifti)
add_test(NAME io COMMAND test_io --report_level=short)
