# cvtmesh::cvtmesh: the whole library, for users.
cvtmesh_module_library(cvtmesh_api cvtmesh src/pipeline.cpp src/hierarchical_seeds.cpp src/method_names.cpp src/memory_budget.cpp src/report_json.cpp src/ovt_refinement.cpp)
cvtmesh_public_headers(cvtmesh/cvtmesh.hpp)
target_link_libraries(cvtmesh_api PUBLIC cvtmesh_io cvtmesh_postprocess cvtmesh_merge PRIVATE nlohmann_json::nlohmann_json)
