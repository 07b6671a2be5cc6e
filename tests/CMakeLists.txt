include(Catch)
add_library(cvtmesh_test_main OBJECT main.cpp)
target_link_libraries(cvtmesh_test_main PUBLIC Catch2::Catch2)
cvtmesh_compile_settings(cvtmesh_test_main)

# Labels (docs/testing.md): `unit` runs in under two minutes on two cores and
# covers every module; `integration` holds the Catch2 cases tagged
# [integration] (whole runs of the pipeline) and the scripted end-to-end
# checks; `external` the checks by OpenFOAM and Gmsh; `package`, `fuzz` and
# `asan` the install, the fuzzer and the sanitised readers.
function(cvtmesh_test name)
  add_executable(${name} ${ARGN} $<TARGET_OBJECTS:cvtmesh_test_main>)
  target_link_libraries(${name} PRIVATE Catch2::Catch2 ${CVTMESH_TEST_LIBS})
  cvtmesh_compile_settings(${name})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE CVTMESH_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
                                             CVTMESH_TEST_SCRIPTS="${CMAKE_CURRENT_SOURCE_DIR}/scripts"
                                             CVTMESH_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  catch_discover_tests(${name} TEST_SPEC "~[integration]" PROPERTIES TIMEOUT 600 LABELS unit)
  set(integration FALSE)
  foreach(source ${ARGN})
    file(READ ${source} text)
    if(text MATCHES "\\[integration\\]")
      set(integration TRUE)
    endif()
  endforeach()
  if(integration)
    catch_discover_tests(${name} TEST_SPEC "[integration]" PROPERTIES TIMEOUT 600 LABELS integration)
  endif()
endfunction()

# The engine's tests read their volumes through io/ as users do.
set(CVTMESH_TEST_LIBS cvtmesh_io)
cvtmesh_test(test_engine
  engine/test_convex_cell.cpp
  engine/test_cubature.cpp
  engine/test_domain.cpp
  engine/test_subdomain.cpp
  engine/test_rvd.cpp
  engine/test_nearest_cells.cpp
  engine/test_dual_cell.cpp
  engine/test_field.cpp
  engine/test_energy.cpp
  engine/test_levy_liu.cpp
  engine/test_ovt.cpp
  engine/test_solver.cpp
  engine/test_metric_lloyd.cpp)
# (the dual cell is tested beside ConvexCell, from the engine's sources)
target_include_directories(test_engine PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)

set(CVTMESH_TEST_LIBS cvtmesh_io)
cvtmesh_test(test_io io/test_readers.cpp io/test_polymesh_io.cpp)
if(CVTMESH_WITH_TETGEN)
  target_compile_definitions(test_io PRIVATE CVTMESH_WITH_TETGEN)
endif()
cvtmesh_test(test_postprocess postprocess/test_mesh.cpp postprocess/test_quality.cpp postprocess/test_boundary_merge.cpp
  postprocess/test_regions.cpp)

set(CVTMESH_TEST_LIBS cvtmesh_api)
cvtmesh_test(test_api api/test_regression.cpp api/test_degenerate.cpp api/test_ovt.cpp api/test_regions.cpp)

set(CVTMESH_TEST_LIBS "")
cvtmesh_test(test_cli cli/test_cli.cpp)
add_dependencies(test_cli cvtmesh)

# The CMake package as a user gets it: installed into a temporary prefix, the
# example project (examples/) built against it there and run; then the same
# from the Debian package that cpack makes.
add_test(NAME package_install
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_install.sh ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR}/examples ${CMAKE_CURRENT_BINARY_DIR}/package_install)
add_test(NAME package_deb
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_deb.sh ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR}/examples ${CMAKE_CURRENT_BINARY_DIR}/package_deb)
set_tests_properties(package_install package_deb PROPERTIES TIMEOUT 600 LABELS package)

set(CVTMESH_TEST_LIBS cvtmesh_kdtree)
cvtmesh_test(test_kdtree kdtree/test_kdtree.cpp)
set(CVTMESH_TEST_LIBS cvtmesh_api)
cvtmesh_test(test_merge merge/test_merge.cpp merge/test_hierarchy.cpp)

# OpenFOAM's checkMesh on a box, a cube grid, a torus and the drilled sphere
# for each method, at the defaults of an OpenFOAM case (skewed boundary faces
# merged on the curved VOIs).
foreach(method exact hierarchical)
  foreach(domain box cube20 torus sphere-hole)
    add_test(NAME checkMesh_${method}_${domain}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_openfoam.sh $<TARGET_FILE:cvtmesh>
                     ${CMAKE_CURRENT_BINARY_DIR}/foam_${method}_${domain} --method ${method} --domain ${domain}
                     --field radial --p 4 --seeds 400 --leaf-seeds 100 --depth 2 --max-iter 10 --lloyd-iter 10)
    set_tests_properties(checkMesh_${method}_${domain} PROPERTIES TIMEOUT 600 LABELS external)
  endforeach()
endforeach()

# laplacianFoam on a labelled cvtmesh case converges to the analytic solution.
add_test(NAME laplacianFoam_box
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_laplacian.sh $<TARGET_FILE:cvtmesh>
                 ${CMAKE_CURRENT_BINARY_DIR}/laplacian_box)
set_tests_properties(laplacianFoam_box PROPERTIES TIMEOUT 300 LABELS external)

# SIGINT stops a run and writes what it has; SIGKILL mid-write leaves the previous file.
add_test(NAME interrupt_and_kill
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_interrupt.sh $<TARGET_FILE:cvtmesh>
                 ${CMAKE_CURRENT_BINARY_DIR}/interrupt)
set_tests_properties(interrupt_and_kill PROPERTIES TIMEOUT 600 LABELS integration)

# The quality report agrees with checkMesh's skewness and non-orthogonality,
# on the torus (where both are far from zero), with and without welding, on
# planar faces (checkMesh's centres of warped faces differ from the report's).
add_test(NAME quality_matches_checkMesh
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/compare_checkmesh.sh $<TARGET_FILE:cvtmesh>
                 ${CMAKE_CURRENT_BINARY_DIR}/quality_torus --domain torus --field radial --p 4 --seeds 400
                 --max-iter 10 --lloyd-iter 10 --boundary-skewness 0)
add_test(NAME quality_matches_checkMesh_welded
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/compare_checkmesh.sh $<TARGET_FILE:cvtmesh>
                 ${CMAKE_CURRENT_BINARY_DIR}/quality_torus_welded --domain torus --field radial --p 4 --seeds 400
                 --max-iter 10 --lloyd-iter 10 --sliver-face 0.005 --tiny-edge 0.02)
set_tests_properties(quality_matches_checkMesh quality_matches_checkMesh_welded PROPERTIES TIMEOUT 300 LABELS external)

# Test 3: the strata meshed region by region pass checkMesh (conforming
# interfaces, one cellZone per region).
add_test(NAME checkMesh_test3_strata
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_openfoam.sh $<TARGET_FILE:cvtmesh>
                 ${CMAKE_CURRENT_BINARY_DIR}/foam_test3 --case test3 --domain strata:3 --seeds-per-region 200
                 --max-iter 10 --lloyd-iter 10)
set_tests_properties(checkMesh_test3_strata PROPERTIES TIMEOUT 600 LABELS external)
# ... and a Gmsh model of a ball inside a box, two physical volumes.
add_test(NAME checkMesh_regions_gmsh
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_openfoam_regions.sh $<TARGET_FILE:cvtmesh>
                 ${CMAKE_CURRENT_BINARY_DIR}/foam_regions)
set_tests_properties(checkMesh_regions_gmsh PROPERTIES TIMEOUT 600 LABELS external)

# Named Gmsh surfaces become OpenFOAM patches; the binary case passes checkMesh.
add_test(NAME checkMesh_patches_binary
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_openfoam_patches.sh $<TARGET_FILE:cvtmesh>
                 ${CMAKE_CURRENT_BINARY_DIR}/foam_patches)
set_tests_properties(checkMesh_patches_binary PROPERTIES TIMEOUT 300 LABELS external)

# The benchmark suites write their JSON (and Fig. 6) in --out-dir.
add_test(NAME bench_suites
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_bench.sh $<TARGET_FILE:cvtmesh-bench>
                 ${CMAKE_CURRENT_BINARY_DIR}/bench_suites)
set_tests_properties(bench_suites PROPERTIES TIMEOUT 600 LABELS integration)

# Every reader fuzzed for 30 s by libFuzzer, from the committed corpus (fuzz/).
add_test(NAME fuzz_readers
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/fuzz_readers.sh 30 ${CMAKE_CURRENT_BINARY_DIR}/fuzz)
set_tests_properties(fuzz_readers PROPERTIES TIMEOUT 900 COST 1000 LABELS fuzz)  # started first: about 4.5 minutes

# The readers' tests again, with the readers compiled under AddressSanitizer
# and UBSan: no malformed file may make them read out of bounds.
option(CVTMESH_ASAN_READERS "Build and run the reader tests under AddressSanitizer" ON)
if(CVTMESH_ASAN_READERS AND NOT CVTMESH_SANITIZE AND NOT CVTMESH_TSAN)
  set(src ${PROJECT_SOURCE_DIR})
  add_executable(test_readers_asan
    ${src}/engine/src/parallel.cpp ${src}/engine/src/convex_cell.cpp ${src}/engine/src/box_tree.cpp
    ${src}/engine/src/domain.cpp ${src}/engine/src/builtin_domains.cpp ${src}/engine/src/revolution.cpp
    ${src}/engine/src/profile_mesh.cpp
    ${src}/io/src/domain_io.cpp ${src}/io/src/gmsh_reader.cpp ${src}/io/src/surface_io.cpp ${src}/io/src/vtk_io.cpp
    ${src}/io/src/vtk_binary.cpp ${src}/io/src/polymesh_io.cpp ${src}/io/src/openfoam_writer.cpp
    ${src}/io/src/atomic_file.cpp
    ${src}/postprocess/src/polymesh.cpp ${src}/postprocess/src/cell_geometry.cpp ${src}/postprocess/src/mesh_check.cpp
    engine/test_domain.cpp io/test_readers.cpp io/test_polymesh_io.cpp main.cpp)
  target_include_directories(test_readers_asan PRIVATE ${src}/engine/include ${src}/io/include
                             ${src}/postprocess/include ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(test_readers_asan PRIVATE CVTMESH_TEST_SCRIPTS="${CMAKE_CURRENT_SOURCE_DIR}/scripts"
                             CVTMESH_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data" CGAL_DISABLE_ROUNDING_MATH_CHECK)
  # (-Wno-maybe-uninitialized: GCC 12 misreports std::function inside <regex> at -O1.)
  target_compile_options(test_readers_asan PRIVATE -O1 -g -fsanitize=address,undefined -fno-omit-frame-pointer
                         -Wno-maybe-uninitialized
                         -fno-sanitize-recover=all)
  target_link_options(test_readers_asan PRIVATE -fsanitize=address,undefined)
  cvtmesh_compile_settings(test_readers_asan)
  target_link_libraries(test_readers_asan PRIVATE Catch2::Catch2 Eigen3::Eigen TBB::tbb CGAL::CGAL)
  if(CVTMESH_WITH_TETGEN)
    target_sources(test_readers_asan PRIVATE ${src}/tetgen/src/tetrahedralize.cpp)
    target_include_directories(test_readers_asan PRIVATE ${src}/tetgen/include)
    target_compile_definitions(test_readers_asan PRIVATE CVTMESH_WITH_TETGEN TETLIBRARY)
    target_link_libraries(test_readers_asan PRIVATE ${TETGEN_LIBRARY})
  endif()
  if(ZLIB_FOUND)
    target_compile_definitions(test_readers_asan PRIVATE CVTMESH_WITH_ZLIB)
    target_link_libraries(test_readers_asan PRIVATE ZLIB::ZLIB)
  endif()
  catch_discover_tests(test_readers_asan TEST_PREFIX "asan: " PROPERTIES TIMEOUT 600 LABELS asan)
endif()
