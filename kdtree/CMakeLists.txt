find_package(GSL REQUIRED)
cvtmesh_module_library(cvtmesh_kdtree kdtree src/vegas.cpp src/kdtree.cpp)
cvtmesh_public_headers(cvtmesh/kdtree/kdtree.hpp cvtmesh/kdtree/vegas.hpp)
target_link_libraries(cvtmesh_kdtree PUBLIC cvtmesh_engine PRIVATE GSL::gsl)
