# libFuzzer harnesses of the file readers (issue 14). Configured only with
# -DCGAL_LENS4D_BUILD_FUZZERS=ON and clang (scripts/sanitize.sh does it in build-asan/).
#
# The harnesses link a small library of the reader sources only (not all of CGAL_Lens4D, whose
# CGAL-heavy files would take most of the sanitized build time), instrumented for coverage with
# -fsanitize=fuzzer-no-link. The format libraries (libnifti2, Teem, CGAL ImageIO's C code is
# header-only and so instrumented, OpenMesh) are Debian's builds: not instrumented.
#
# Each harness gets a ctest entry that runs it over its seed corpus for a bounded number of
# inputs (LENS4D_FUZZ_RUNS, default 20000); the seeds are made by make_seeds.sh at configure
# time from small real files and text written by the script.

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "CGAL_LENS4D_BUILD_FUZZERS needs clang (libFuzzer): "
    "configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

set(LENS4D_FUZZ_RUNS 20000 CACHE STRING "inputs per fuzzer in the bounded ctest runs")
set(LENS4D_FUZZ_SECONDS 120 CACHE STRING "seconds per fuzzer at most in the bounded ctest runs")
# ON (scripts/sanitize.sh): the whole build is compiled with -fsanitize=fuzzer-no-link, and the
# harnesses link the library itself instead of compiling the readers a second time.
option(CGAL_LENS4D_FUZZ_WITH_LIBRARY "fuzzers link CGAL_Lens4D (built with fuzzer-no-link)" OFF)
if(CGAL_LENS4D_FUZZ_WITH_LIBRARY)
  add_library(lens4d_fuzz_readers INTERFACE)
  target_link_libraries(lens4d_fuzz_readers INTERFACE CGAL_Lens4D::CGAL_Lens4D)
else() # the readers' sources only, instrumented here
find_package(ZLIB REQUIRED)
set(src ${PROJECT_SOURCE_DIR}/src)
add_library(lens4d_fuzz_readers STATIC
  ${src}/io/volume_io.cpp ${src}/io/volume_io_nifti.cpp ${src}/io/volume_io_inr.cpp
  ${src}/io/volume_io_nrrd.cpp ${src}/io/volume_io_nrrd_scan.cpp ${src}/io/volume_io_limits.cpp
  ${src}/mesh_io/mesh_io.cpp ${src}/volume/deformation.cpp ${src}/volume/deformation_binary.cpp
  ${src}/surface/surface_io.cpp ${src}/surface/surface_scan.cpp
  ${src}/mesh.cpp)
target_compile_options(lens4d_fuzz_readers PRIVATE -fsanitize=fuzzer-no-link,address,undefined
  -fno-sanitize-recover=all -g -O1)
target_compile_definitions(lens4d_fuzz_readers PRIVATE HAVE_ZLIB)
target_include_directories(lens4d_fuzz_readers PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_include_directories(lens4d_fuzz_readers SYSTEM PRIVATE ${NIFTI2_INCLUDE_DIR}
  ${NIFTI2_INCLUDE_DIR}/nifti ${TEEM_INCLUDE_DIR})
target_link_libraries(lens4d_fuzz_readers PUBLIC CGAL::CGAL CGAL::CGAL_ImageIO Eigen3::Eigen
  OpenMeshCore ${NIFTI2_LIB} ${ZNZ_LIB} ${TEEM_LIB} ZLIB::ZLIB m)
target_compile_features(lens4d_fuzz_readers PUBLIC cxx_std_17)
endif()

set(seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds)
execute_process(COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/make_seeds.sh ${seeds}
  RESULT_VARIABLE seeds_status)
if(NOT seeds_status EQUAL 0)
  message(WARNING "test/fuzz/make_seeds.sh failed: the fuzzers start from empty corpora")
endif()

function(lens4d_fuzzer name source definition)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE lens4d_fuzz_readers)
  target_compile_definitions(${name} PRIVATE "${definition}")
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined
    -fno-sanitize-recover=all -g -O1)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  file(MAKE_DIRECTORY ${seeds}/${name})
  # CGAL 5.5's readInrimageHeader() leaks its list of '#' lines on a header it refuses: a
  # library leak, not ours (read_inr now checks the header first, so that CGAL should not see
  # such a header), so fuzz_inr runs without LeakSanitizer.
  set(leaks "")
  if(name STREQUAL "fuzz_inr")
    set(leaks -detect_leaks=0)
  endif()
  add_test(NAME ${name} COMMAND ${name} -runs=${LENS4D_FUZZ_RUNS}
    -max_total_time=${LENS4D_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048 -max_len=65536 ${leaks}
    ${seeds}/${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 300 LABELS fuzz)
  if(name STREQUAL "fuzz_inr") # LeakSanitizer's check at exit too (libFuzzer's flag is per input)
    set_tests_properties(${name} PROPERTIES ENVIRONMENT
      "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:strict_string_checks=1")
  endif()
endfunction()

lens4d_fuzzer(fuzz_nifti fuzz_volume.cpp "LENS4D_FUZZ_EXTENSION=\".nii\"")
lens4d_fuzzer(fuzz_inr fuzz_volume.cpp "LENS4D_FUZZ_EXTENSION=\".inr\"")
lens4d_fuzzer(fuzz_nrrd fuzz_volume.cpp "LENS4D_FUZZ_EXTENSION=\".nrrd\"")
lens4d_fuzzer(fuzz_nhdr fuzz_volume.cpp "LENS4D_FUZZ_EXTENSION=\".nhdr\"")
lens4d_fuzzer(fuzz_deformation fuzz_text_readers.cpp LENS4D_FUZZ_READER=1)
lens4d_fuzzer(fuzz_medit fuzz_text_readers.cpp LENS4D_FUZZ_READER=2)
lens4d_fuzzer(fuzz_deformation_binary fuzz_text_readers.cpp LENS4D_FUZZ_READER=5)
foreach(format off obj ply stl)
  lens4d_fuzzer(fuzz_surface_${format} fuzz_text_readers.cpp
    "LENS4D_FUZZ_READER=4;LENS4D_FUZZ_EXTENSION=\".${format}\"")
endforeach()
