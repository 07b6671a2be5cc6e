# The examples are a project of their own, built against an installed cvtmesh:
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=<cvtmesh's prefix>
cmake_minimum_required(VERSION 3.20...3.25)
project(cvtmesh-examples LANGUAGES CXX)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(cvtmesh 0.1 CONFIG REQUIRED)

add_executable(embed embed.cpp)
target_link_libraries(embed PRIVATE cvtmesh::cvtmesh)
