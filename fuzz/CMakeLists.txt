# libFuzzer targets for every reader, a project of its own (it needs clang):
#   cmake -S fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++
#   cmake --build build-fuzz -j2
#   build-fuzz/fuzz_medit -max_total_time=600 WORK_DIR fuzz/corpus/medit
# tests/scripts/fuzz_readers.sh builds and runs them all.
cmake_minimum_required(VERSION 3.20...3.25)
project(cvtmesh-fuzz LANGUAGES CXX)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzz targets need clang's libFuzzer: -DCMAKE_CXX_COMPILER=clang++")
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(ZLIB)
find_package(CGAL REQUIRED)  # the built-in volumes' profiles

set(src ${CMAKE_CURRENT_SOURCE_DIR}/..)
# The readers and what they build (a Domain, a Surface, a PolyMesh), compiled
# once with the sanitizers and the fuzzer's coverage instrumentation.
add_library(cvtmesh_readers STATIC
  ${src}/engine/src/parallel.cpp ${src}/engine/src/convex_cell.cpp ${src}/engine/src/box_tree.cpp
  ${src}/engine/src/domain.cpp ${src}/engine/src/builtin_domains.cpp ${src}/engine/src/revolution.cpp
  ${src}/engine/src/profile_mesh.cpp
  ${src}/io/src/domain_io.cpp ${src}/io/src/gmsh_reader.cpp ${src}/io/src/surface_io.cpp ${src}/io/src/vtk_io.cpp
  ${src}/io/src/vtk_binary.cpp ${src}/io/src/seeds_io.cpp ${src}/io/src/atomic_file.cpp ${src}/io/src/polymesh_io.cpp
  ${src}/postprocess/src/polymesh.cpp ${src}/postprocess/src/cell_geometry.cpp ${src}/postprocess/src/mesh_check.cpp)
target_include_directories(cvtmesh_readers PUBLIC ${src}/engine/include ${src}/io/include ${src}/postprocess/include)
target_compile_features(cvtmesh_readers PUBLIC cxx_std_17)
# The surface readers are fuzzed up to the surface, before any tetrahedralisation: no TetGen.
target_compile_definitions(cvtmesh_readers PRIVATE CGAL_DISABLE_ROUNDING_MATH_CHECK)
set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
target_compile_options(cvtmesh_readers PUBLIC -O1 -g ${sanitizers} -fsanitize=fuzzer-no-link)
target_link_options(cvtmesh_readers PUBLIC ${sanitizers})
target_link_libraries(cvtmesh_readers PUBLIC Eigen3::Eigen TBB::tbb CGAL::CGAL)
if(ZLIB_FOUND)
  target_compile_definitions(cvtmesh_readers PRIVATE CVTMESH_WITH_ZLIB)
  target_link_libraries(cvtmesh_readers PUBLIC ZLIB::ZLIB)
endif()

# One target per format: fuzz_<format>, corpus in corpus/<format>.
foreach(format medit tetgen gmsh vtu vtk stl off obj seeds polymesh_vtu polymesh_openfoam)
  add_executable(fuzz_${format} read_format.cpp)
  target_compile_definitions(fuzz_${format} PRIVATE CVTMESH_FUZZ_FORMAT="${format}")
  target_include_directories(fuzz_${format} PRIVATE ${src}/tests)  # support/fuzz_input.hpp
  target_link_libraries(fuzz_${format} PRIVATE cvtmesh_readers)
  target_link_options(fuzz_${format} PRIVATE -fsanitize=fuzzer)
endforeach()
