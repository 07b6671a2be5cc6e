cvtmesh_module_library(cvtmesh_postprocess postprocess
  src/polymesh.cpp
  src/boundary_facets.cpp
  src/build_mesh.cpp
  src/cell_polygons.cpp
  src/skewed_faces.cpp
  src/interface_faces.cpp
  src/mesh_check.cpp
  src/conformity.cpp
  src/cell_geometry.cpp
  src/clean_mesh.cpp
  src/quality.cpp
  src/ovt_quality.cpp)
cvtmesh_public_headers(
  cvtmesh/postprocess/build_mesh.hpp
  cvtmesh/postprocess/cell_array.hpp
  cvtmesh/postprocess/clean_mesh.hpp
  cvtmesh/postprocess/ovt_quality.hpp
  cvtmesh/postprocess/polymesh.hpp
  cvtmesh/postprocess/quality.hpp)
target_link_libraries(cvtmesh_postprocess PUBLIC cvtmesh_engine PRIVATE CGAL::CGAL)
