# TetGen (AGPL-3) behind one adapter, in a library of its own: cvtmesh builds
# without it (CVTMESH_WITH_TETGEN=OFF), then without surface inputs.
cvtmesh_module_library(cvtmesh_tetgen tetgen src/tetrahedralize.cpp)
target_compile_definitions(cvtmesh_tetgen PRIVATE TETLIBRARY)
target_include_directories(cvtmesh_tetgen PRIVATE ${TETGEN_INCLUDE_DIR})
target_link_libraries(cvtmesh_tetgen PUBLIC cvtmesh_engine PRIVATE ${TETGEN_LIBRARY})
