cmake_minimum_required(VERSION 3.20...3.25)
project(cvtmesh VERSION 0.1.0 LANGUAGES CXX)

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(cvtmeshTarget)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Programs land in bin/ inside the build directory, whatever it is.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(CVTMESH_BUILD_TESTS "Build the Catch2 test suite" ON)
option(BUILD_SHARED_LIBS "Build cvtmesh's libraries as shared libraries" ON)
option(CVTMESH_WERROR "Treat compiler warnings as errors (CI turns it on)" OFF)
# Installed programs find the installed libraries beside them.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
option(CVTMESH_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
if(CVTMESH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# ThreadSanitizer: cvtmesh's parallel loops then run on std::thread, which it
# sees through (engine/src/parallel.cpp says why).
option(CVTMESH_TSAN "Build with ThreadSanitizer" OFF)
if(CVTMESH_TSAN)
  if(CVTMESH_SANITIZE)
    message(FATAL_ERROR "CVTMESH_TSAN and CVTMESH_SANITIZE exclude each other")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
  add_compile_definitions(CVTMESH_STD_THREADS)
endif()

# Eigen before CGAL: CGAL's own FindEigen3 would hide the Eigen3::Eigen target.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
# zlib compresses binary VTU output and lets the readers inflate compressed VTU.
find_package(ZLIB)
find_package(CGAL REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
# TetGen (AGPL-3) tetrahedralises users' closed surfaces (.stl, .off, .obj);
# without it cvtmesh reads tetrahedral meshes and builds its own volumes.
option(CVTMESH_WITH_TETGEN "Tetrahedralise surface inputs with TetGen (AGPL-3)" ON)
if(CVTMESH_WITH_TETGEN)
  find_path(TETGEN_INCLUDE_DIR tetgen.h REQUIRED)
  find_library(TETGEN_LIBRARY tet REQUIRED)
endif()

add_subdirectory(engine)
add_subdirectory(kdtree)
add_subdirectory(merge)
add_subdirectory(postprocess)
if(CVTMESH_WITH_TETGEN)
  add_subdirectory(tetgen)
endif()
add_subdirectory(io)
add_subdirectory(api)
add_subdirectory(cli)
add_subdirectory(bench)
if(CVTMESH_BUILD_TESTS)
  enable_testing()
  find_package(Catch2 REQUIRED)
  add_subdirectory(tests)
endif()

# The CMake package: find_package(cvtmesh CONFIG REQUIRED) and cvtmesh::cvtmesh.
include(CMakePackageConfigHelpers)
set(CVTMESH_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/cvtmesh)
install(EXPORT cvtmeshTargets NAMESPACE cvtmesh:: DESTINATION ${CVTMESH_CMAKE_DIR} COMPONENT development)
configure_package_config_file(cmake/cvtmeshConfig.cmake.in ${PROJECT_BINARY_DIR}/cvtmeshConfig.cmake
                              INSTALL_DESTINATION ${CVTMESH_CMAKE_DIR})
# 0.x: a minor version may change the API.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cvtmeshConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cvtmeshConfig.cmake ${PROJECT_BINARY_DIR}/cvtmeshConfigVersion.cmake
        DESTINATION ${CVTMESH_CMAKE_DIR} COMPONENT development)
install(DIRECTORY examples/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples COMPONENT development)

# cpack -G DEB: one package with the program, the libraries, the headers and the CMake package.
set(CPACK_PACKAGE_NAME cvtmesh)
set(CPACK_PACKAGE_VENDOR "cvtmesh")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Anisotropic centroidal Voronoi tessellations: conforming polyhedral meshes")
set(CPACK_PACKAGE_CONTACT "cvtmesh developers")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# Run-time libraries from the binaries' links; the headers need Eigen.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libeigen3-dev (>= 3.3)")
include(CPack)
