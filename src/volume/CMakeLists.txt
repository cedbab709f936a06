# The lens on volumes: volume meshes, deformations, resampling (needs the io area).
target_sources(CGAL_Lens4D PRIVATE volume_mesh.cpp deformation.cpp deformation_binary.cpp
  resampling.cpp deformed_views.cpp grid_transfer.cpp volume_lens.cpp)
