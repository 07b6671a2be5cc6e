add_executable(cvtmesh-bench main.cpp timings.cpp process.cpp core.cpp iso.cpp tables12.cpp depths.cpp tables.cpp scaling.cpp ovt.cpp)
target_compile_definitions(cvtmesh-bench PRIVATE CVTMESH_BENCH_SCRIPTS="${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(cvtmesh-bench cvtmesh)  # table3, table4 and quick run the program
target_link_libraries(cvtmesh-bench PRIVATE cvtmesh_api cvtmesh_cases CLI11::CLI11 nlohmann_json::nlohmann_json)
cvtmesh_compile_settings(cvtmesh-bench)
if(NOT CMAKE_BUILD_TYPE STREQUAL "Release")
  message(WARNING "cvtmesh-bench measures a ${CMAKE_BUILD_TYPE} build: configure with -DCMAKE_BUILD_TYPE=Release")
endif()
