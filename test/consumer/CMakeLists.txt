# A separate project that uses an installed CGAL_Lens4D (run by scripts/test.sh).
cmake_minimum_required(VERSION 3.16)
project(CGAL_Lens4D_consumer LANGUAGES CXX)
find_package(CGAL_Lens4D REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE CGAL_Lens4D::CGAL_Lens4D)
