find_package(GSL REQUIRED)
add_library(cvtmesh_kdtree src/vegas.cpp src/kdtree.cpp)
target_include_directories(cvtmesh_kdtree PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cvtmesh_kdtree PUBLIC cvtmesh_engine PRIVATE GSL::gsl)
