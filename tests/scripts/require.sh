# Sourced by the test scripts: an external tool that is missing fails the test
# with the Debian package that provides it.
require_program() {  # program package
  command -v "$1" > /dev/null 2>&1 || { echo "$1 is not installed (apt-get install $2)" >&2; exit 1; }
}
require_openfoam() {
  [ -f /usr/share/openfoam/etc/bashrc ] || { echo "OpenFOAM is not installed (apt-get install openfoam)" >&2; exit 1; }
  set +eu
  # shellcheck disable=SC1091
  source /usr/share/openfoam/etc/bashrc
  set -eu
  require_program checkMesh openfoam
}
require_python_vtk() {
  /usr/bin/python3 -c 'import vtk' > /dev/null 2>&1 \
    || { echo "Python's VTK is not installed (apt-get install python3-vtk9)" >&2; exit 1; }
}
