cmake_minimum_required(VERSION 3.16)
project(CGAL_Lens4D VERSION 0.1.0 LANGUAGES CXX)

# ---------------------------------------------------------------------------------------------
# CGAL_Lens4D: the 4D geometry lens (Li, Zhao & Qin) for volumes and solid textured models.
# ---------------------------------------------------------------------------------------------
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CGAL_LENS4D_BUILD_TESTS "Build the Boost.Test suites" ON)
option(CGAL_LENS4D_BUILD_EXAMPLES "Build the examples and the lens4d program" ON)
option(CGAL_LENS4D_BUILD_BENCHMARKS "Build the benchmark programs" ON)
option(CGAL_LENS4D_BUILD_FUZZERS "Build the libFuzzer harnesses of the readers (clang; test/fuzz)" OFF)
# TetGen 1.5 is AGPL-3+: a program linked with it must be distributed under the AGPL (README).
option(CGAL_LENS4D_WITH_TETGEN "Mesh closed surfaces with TetGen (AGPL-3+, libtet1.5-dev)" ON)

# Order matters (DESIGN.md 4): Eigen and OpenMesh before CGAL, which prepends its Find modules.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# OpenMesh: surface file IO (src/surface) and the interop adapters (interop/face_graph.h, through
# CGAL's graph traits); CONFIG mode (targets OpenMeshCore, OpenMeshTools, no namespace).
find_package(OpenMesh REQUIRED CONFIG)
find_package(CGAL REQUIRED)

include(GNUInstallDirs)

add_library(CGAL_Lens4D STATIC
  src/mesh.cpp
  src/lens.cpp
  src/options.cpp
  src/weights.cpp
  src/sparse_solver.cpp
  src/dirichlet.cpp
  src/transfer.cpp
  src/flatten.cpp
  src/distortion.cpp
  src/magnify.cpp
  src/refinement.cpp
  src/cell_locator.cpp
  src/comparison_lenses.cpp
)
add_library(CGAL_Lens4D::CGAL_Lens4D ALIAS CGAL_Lens4D)
target_include_directories(CGAL_Lens4D PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(CGAL_Lens4D PUBLIC CGAL::CGAL Eigen3::Eigen OpenMeshCore)
target_compile_features(CGAL_Lens4D PUBLIC cxx_std_17)
target_compile_options(CGAL_Lens4D PRIVATE -Wall -Wextra)
set_target_properties(CGAL_Lens4D PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME CGAL_Lens4D)

# Further areas add their sources, dependencies and link libraries to CGAL_Lens4D themselves.
foreach(area io mesh_io pictures volume segmentation surface solid ${CGAL_LENS4D_EXTRA_AREAS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/${area}/CMakeLists.txt AND NOT area IN_LIST CGAL_LENS4D_SKIP_AREAS)
    add_subdirectory(src/${area})
  endif()
endforeach()

# ---- install + package config ----------------------------------------------------------------
include(CMakePackageConfigHelpers)
install(TARGETS CGAL_Lens4D EXPORT CGAL_Lens4DTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/CGAL_Lens4D DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT CGAL_Lens4DTargets NAMESPACE CGAL_Lens4D::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/CGAL_Lens4D)
configure_package_config_file(cmake/CGAL_Lens4DConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/CGAL_Lens4DConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/CGAL_Lens4D)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/CGAL_Lens4DConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/CGAL_Lens4DConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/CGAL_Lens4DConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/CGAL_Lens4D)

# ---- programs --------------------------------------------------------------------------------
function(lens4d_program name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE CGAL_Lens4D::CGAL_Lens4D)
  target_compile_options(${name} PRIVATE -Wall -Wextra)
endfunction()

if(CGAL_LENS4D_BUILD_TESTS)
  enable_testing()
endif()
if(CGAL_LENS4D_BUILD_EXAMPLES)
  add_subdirectory(examples)
  add_subdirectory(tools)
endif()
if(CGAL_LENS4D_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(CGAL_LENS4D_BUILD_TESTS)
  add_subdirectory(test)
endif()
if(CGAL_LENS4D_BUILD_FUZZERS)
  enable_testing()
  add_subdirectory(test/fuzz)
endif()

# ---- reference manual (doxygen): target `doc`, ctest doc_build ----------------------------
include(cmake/Lens4DDoc.cmake)
