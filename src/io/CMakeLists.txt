# Volume I/O area of CGAL_Lens4D: NIfTI-1/2 (libnifti2), INR (CGAL ImageIO), NRRD (Teem), raw.
# Added to the CGAL_Lens4D target by the top-level CMakeLists.txt when this file exists.
#
# The CMake package files of NIfTI and Teem shipped by Debian 12 are broken (DESIGN.md 4), so the
# libraries are found with find_library / find_path.

# CGAL_ImageIO (header-only in CGAL 5.5; a GLOBAL imported target, so a second find_package in
# this subdirectory only adds the ImageIO component to the CGAL found at the top level).
find_package(CGAL REQUIRED COMPONENTS ImageIO)
find_package(ZLIB REQUIRED)

find_path(NIFTI2_INCLUDE_DIR nifti/nifti2_io.h)
find_library(NIFTI2_LIB nifti2)
find_library(ZNZ_LIB znz)
find_path(TEEM_INCLUDE_DIR teem/nrrd.h)
find_library(TEEM_LIB teem)

foreach(var NIFTI2_INCLUDE_DIR NIFTI2_LIB ZNZ_LIB TEEM_INCLUDE_DIR TEEM_LIB)
  if(NOT ${var})
    message(FATAL_ERROR "CGAL_Lens4D volume I/O: ${var} not found. "
      "Install the Debian packages libnifti2-dev (NIfTI), libteem-dev (NRRD) and zlib1g-dev.")
  endif()
endforeach()
if(NOT TARGET CGAL::CGAL_ImageIO)
  message(FATAL_ERROR "CGAL_Lens4D volume I/O: CGAL::CGAL_ImageIO is missing (libcgal-dev).")
endif()

target_sources(CGAL_Lens4D PRIVATE volume_io.cpp volume_io_nifti.cpp volume_io_inr.cpp
  volume_io_nrrd.cpp volume_io_nrrd_scan.cpp volume_io_limits.cpp)
# The public header IO/volume_io.h includes none of these libraries: their headers stay private.
# nifti2_io.h includes "znzlib.h" and "nifti2.h" without the nifti/ prefix.
target_include_directories(CGAL_Lens4D SYSTEM PRIVATE ${NIFTI2_INCLUDE_DIR}
  ${NIFTI2_INCLUDE_DIR}/nifti ${TEEM_INCLUDE_DIR})
# libnifti2 is built with zlib (HAVE_ZLIB changes znzFile); match it.
# (A source property set here reaches the target made at the top level only with TARGET_DIRECTORY.)
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/volume_io_nifti.cpp TARGET_DIRECTORY CGAL_Lens4D
  APPEND PROPERTY COMPILE_DEFINITIONS HAVE_ZLIB)
# PUBLIC: CGAL_Lens4D is a static library, so its users link these too.
target_link_libraries(CGAL_Lens4D PUBLIC CGAL::CGAL_ImageIO ${NIFTI2_LIB} ${ZNZ_LIB} ${TEEM_LIB}
  ZLIB::ZLIB m)
