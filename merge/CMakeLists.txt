cvtmesh_module_library(cvtmesh_merge merge
  src/density_falloff.cpp
  src/junction.cpp
  src/restricted_energy.cpp
  src/merge.cpp
  src/hierarchy.cpp
  src/boundary_polish.cpp
  src/voi_reach.cpp)
cvtmesh_public_headers(cvtmesh/merge/hierarchy.hpp cvtmesh/merge/merge.hpp)
target_link_libraries(cvtmesh_merge PUBLIC cvtmesh_kdtree cvtmesh_engine PRIVATE CGAL::CGAL)
