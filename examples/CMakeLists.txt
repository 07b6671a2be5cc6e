add_executable(cvtmesh-example-embed embed.cpp)
target_link_libraries(cvtmesh-example-embed PRIVATE cvtmesh_api)
