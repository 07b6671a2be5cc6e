cvtmesh_module_library(cvtmesh_engine engine
  src/parallel.cpp
  src/convex_cell.cpp
  src/cubature.cpp
  src/box_tree.cpp
  src/domain.cpp
  src/subdomain.cpp
  src/profile_mesh.cpp
  src/revolution.cpp
  src/builtin_domains.cpp
  src/induced_norm.cpp
  src/vector_math.cpp
  src/field.cpp
  src/builtin_fields.cpp
  src/delaunay.cpp
  src/regular.cpp
  src/seed_index.cpp
  src/dual_cell.cpp
  src/rvd.cpp
  src/vertex_faces.cpp
  src/energy.cpp
  src/fan_tetrahedron.cpp
  src/levy_liu.cpp
  src/convex_function.cpp
  src/ovt.cpp
  src/evaluation.cpp
  src/sampling.cpp
  src/spatial_order.cpp
  src/descent.cpp
  src/metric_lloyd.cpp
  src/solver.cpp)
cvtmesh_public_headers(
  cvtmesh/engine/box_tree.hpp
  cvtmesh/engine/cell_energy.hpp
  cvtmesh/engine/convex_cell.hpp
  cvtmesh/engine/convex_function.hpp
  cvtmesh/engine/delaunay.hpp
  cvtmesh/engine/domain.hpp
  cvtmesh/engine/error.hpp
  cvtmesh/engine/field.hpp
  cvtmesh/engine/geometry.hpp
  cvtmesh/engine/region.hpp
  cvtmesh/engine/solver.hpp
  cvtmesh/engine/subdomain.hpp)
target_link_libraries(cvtmesh_engine PUBLIC Eigen3::Eigen PRIVATE TBB::tbb)
# CGAL only where the Delaunay and regular triangulations and the profiles of
# the built-in volumes of revolution are built, and for its Hilbert sort.
set_source_files_properties(src/delaunay.cpp src/regular.cpp src/profile_mesh.cpp src/spatial_order.cpp
                            PROPERTIES COMPILE_DEFINITIONS "CGAL_DISABLE_ROUNDING_MATH_CHECK")
target_link_libraries(cvtmesh_engine PRIVATE CGAL::CGAL)
# CGAL's parallel insertion (delaunay.cpp and regular.cpp only).
set_property(SOURCE src/delaunay.cpp src/regular.cpp APPEND PROPERTY COMPILE_DEFINITIONS CGAL_LINKED_WITH_TBB NOMINMAX)
target_link_libraries(cvtmesh_engine PRIVATE TBB::tbbmalloc)
# Array sin, cos and exp through glibc's libmvec (vector_math.hpp): the loops
# vectorise under -fopenmp-simd, and -fno-math-errno lets them.
find_library(CVTMESH_MVEC_LIBRARY mvec)
if(CVTMESH_MVEC_LIBRARY AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_property(SOURCE src/vector_math.cpp APPEND PROPERTY COMPILE_DEFINITIONS CVTMESH_LIBMVEC)
  set_property(SOURCE src/vector_math.cpp APPEND PROPERTY COMPILE_OPTIONS -fopenmp-simd -fno-math-errno)
  target_link_libraries(cvtmesh_engine PRIVATE mvec)
endif()
