# Per-target build settings shared by cvtmesh's libraries and programs.
include_guard(GLOBAL)

# C++17 without extensions, the project's warnings (errors with CVTMESH_WERROR).
# Libraries pass the language standard on to whoever links them.
function(cvtmesh_compile_settings target)
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "EXECUTABLE")
    target_compile_features(${target} PRIVATE cxx_std_17)
  else()
    target_compile_features(${target} PUBLIC cxx_std_17)
  endif()
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF)
  target_compile_options(${target} PRIVATE -Wall -Wextra $<$<BOOL:${CVTMESH_WERROR}>:-Werror>)
endfunction()

# A library of one module: its headers under <module>/include, exported as
# cvtmesh::<export_name>. Only the headers named by cvtmesh_public_headers are
# installed; the others are internal to the build.
function(cvtmesh_module_library target export_name)
  add_library(${target} ${ARGN})
  add_library(cvtmesh::${export_name} ALIAS ${target})
  cvtmesh_compile_settings(${target})
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name}
                        VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
  if(BUILD_SHARED_LIBS AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    # A shared library's own calls stay inlinable (nobody interposes them), and
    # its thread-local scratch buffers (a few hundred bytes, used per clip) are
    # reached without a call to __tls_get_addr, which took 10% of an
    # evaluation. (Initial-exec TLS needs the library loaded at start-up or
    # dlopened early, as linking it does.)
    target_compile_options(${target} PRIVATE -fno-semantic-interposition -ftls-model=initial-exec)
  endif()
  install(TARGETS ${target} EXPORT cvtmeshTargets
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development)
endfunction()

# The installed headers of the module in the current directory, given by
# their paths under include/: the API (cvtmesh/cvtmesh.hpp) and what it
# includes, nothing else (tests/scripts/check_install.sh checks both ways).
function(cvtmesh_public_headers)
  foreach(header ${ARGN})
    get_filename_component(dir ${header} DIRECTORY)
    install(FILES include/${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/${dir} COMPONENT development)
  endforeach()
endfunction()
