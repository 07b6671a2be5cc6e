// External programs the tests run (gmsh, Python's VTK): a missing one fails
// the test with the Debian package that provides it.
#pragma once
#include <catch2/catch.hpp>
#include <cstdlib>
#include <string>

namespace cvtmesh::test {

inline void require_program(const std::string& program, const std::string& package) {
  if (std::system(("command -v " + program + " > /dev/null 2>&1").c_str()) != 0)
    FAIL(program << " is not installed (apt-get install " << package << ")");
}

inline void require_python_vtk() {
  if (std::system("/usr/bin/python3 -c 'import vtk' > /dev/null 2>&1") != 0)
    FAIL("Python's VTK is not installed (apt-get install python3-vtk9)");
}

}  // namespace cvtmesh::test
