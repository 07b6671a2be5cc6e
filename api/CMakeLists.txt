add_library(cvtmesh_api src/pipeline.cpp src/memory_budget.cpp src/report_json.cpp)
target_include_directories(cvtmesh_api PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cvtmesh_api PUBLIC cvtmesh_postprocess cvtmesh_merge PRIVATE nlohmann_json::nlohmann_json)
