# Every reader and writer of files, over one tokenizer (src/text_tokens.hpp).
cvtmesh_module_library(cvtmesh_io io
  src/atomic_file.cpp
  src/domain_io.cpp
  src/gmsh_reader.cpp
  src/surface_io.cpp
  src/vtk_binary.cpp
  src/vtk_io.cpp
  src/seeds_io.cpp
  src/polymesh_io.cpp
  src/vtu_writer.cpp
  src/openfoam_writer.cpp)
cvtmesh_public_headers(cvtmesh/io/domain_io.hpp cvtmesh/io/vtu_writer.hpp)
target_link_libraries(cvtmesh_io PUBLIC cvtmesh_postprocess cvtmesh_engine)
# zlib compresses binary VTU output and inflates compressed VTU input.
if(ZLIB_FOUND)
  target_compile_definitions(cvtmesh_io PRIVATE CVTMESH_WITH_ZLIB)
  target_link_libraries(cvtmesh_io PRIVATE ZLIB::ZLIB)
endif()
if(CVTMESH_WITH_TETGEN)
  target_compile_definitions(cvtmesh_io PRIVATE CVTMESH_WITH_TETGEN)
  target_link_libraries(cvtmesh_io PRIVATE cvtmesh_tetgen)
endif()
