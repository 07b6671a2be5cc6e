add_executable(cvtmesh main.cpp cases.cpp)
target_link_libraries(cvtmesh PRIVATE cvtmesh_api CLI11::CLI11)
