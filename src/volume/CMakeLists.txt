# The lens on volumes: volume meshes, deformations, resampling (needs the io area).
target_sources(CGAL_Lens4D PRIVATE volume_mesh.cpp deformation.cpp deformation_binary.cpp
  resampling.cpp deformed_views.cpp grid_transfer.cpp volume_lens.cpp)
# resampling.cpp (the rasterizer's and sampler's loops) without -frounding-math, which CGAL's
# interval arithmetic needs: this file does none, and its object defines no weak CGAL or Eigen
# symbol another file could take (nm); GCC then folds and hoists the loops' constant
# floating-point terms: the same results bit for bit (round to nearest is the mode it runs in),
# about 4% less time. bench_volume's baseline copy is compiled the same way (bench/). (CMake
# 3.18 for TARGET_DIRECTORY: the library target is made in the top directory.)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang" AND NOT CMAKE_VERSION VERSION_LESS 3.18)
  set_source_files_properties(resampling.cpp TARGET_DIRECTORY CGAL_Lens4D PROPERTIES
    COMPILE_OPTIONS "-fno-rounding-math")
endif()
