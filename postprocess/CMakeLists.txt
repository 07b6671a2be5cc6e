cvtmesh_module_library(cvtmesh_postprocess postprocess
  src/polymesh.cpp
  src/boundary_facets.cpp
  src/build_mesh.cpp
  src/mesh_check.cpp
  src/vtu_writer.cpp
  src/conformity.cpp
  src/cell_geometry.cpp
  src/clean_mesh.cpp
  src/quality.cpp
  src/ovt_quality.cpp
  src/polymesh_io.cpp
  src/openfoam_writer.cpp)
target_link_libraries(cvtmesh_postprocess PUBLIC cvtmesh_engine PRIVATE CGAL::CGAL)
if(ZLIB_FOUND)
  target_compile_definitions(cvtmesh_postprocess PRIVATE CVTMESH_WITH_ZLIB)
  target_link_libraries(cvtmesh_postprocess PRIVATE ZLIB::ZLIB)
endif()
