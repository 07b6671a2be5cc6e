add_library(cvtmesh_cases cases.cpp)
target_include_directories(cvtmesh_cases PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cvtmesh_cases PUBLIC cvtmesh_engine)

add_executable(cvtmesh main.cpp)
target_link_libraries(cvtmesh PRIVATE cvtmesh_api cvtmesh_cases CLI11::CLI11 nlohmann_json::nlohmann_json)
