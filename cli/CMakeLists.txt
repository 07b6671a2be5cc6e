# The paper cases belong to the programs: linked in, not installed.
add_library(cvtmesh_cases STATIC cases.cpp region_seeds.cpp)
target_include_directories(cvtmesh_cases PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cvtmesh_cases PUBLIC cvtmesh_engine)
cvtmesh_compile_settings(cvtmesh_cases)

add_executable(cvtmesh main.cpp run_command.cpp energy_command.cpp check_command.cpp field_options.cpp
  output_files.cpp progress.cpp)
target_link_libraries(cvtmesh PRIVATE cvtmesh_api cvtmesh_cases CLI11::CLI11 nlohmann_json::nlohmann_json)
cvtmesh_compile_settings(cvtmesh)
install(TARGETS cvtmesh RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
