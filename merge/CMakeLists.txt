add_library(cvtmesh_merge src/junction.cpp src/restricted_energy.cpp src/merge.cpp src/hierarchy.cpp)
target_include_directories(cvtmesh_merge PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cvtmesh_merge PUBLIC cvtmesh_kdtree cvtmesh_engine)
