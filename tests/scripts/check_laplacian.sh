#!/usr/bin/env bash
# A finite-volume solver runs on a cvtmesh case: OpenFOAM's laplacianFoam on a
# Gmsh box labelled inlet (x = 0, T = 1), outlet (x = 1, T = 0) and sides
# (zero gradient), meshed by cvtmesh at its defaults. The steady solution is
# T = 1 - x. The Gauss linear / corrected scheme reproduces a linear field
# exactly but for skewness: a face value is interpolated at the point where
# the line between the two cell centres crosses the face, off the face centre
# by the skewness vector s, an error of |grad T| |s| = |s|. On a centroidal
# Voronoi mesh the faces bisect those lines nearly at their centres (the
# seeds are the centroids), so the error is a small fraction of the cell size
# h = (1/N)^(1/3) ~ 0.13: measured 1.1e-5 at most (RMS 1.8e-6) at N = 500.
# The test asks for 1e-3 at most and 2e-4 RMS: far above the solver's 1e-12
# tolerance, and far below what a wrong patch, orientation or connectivity
# gives (errors of the order of T itself).
# usage: check_laplacian.sh CVTMESH_BINARY WORK_DIR
set -euo pipefail
bin=$1
work=$2
here=$(cd "$(dirname "$0")" && pwd)
# shellcheck disable=SC1091
source "$here/require.sh"
require_program gmsh gmsh
require_openfoam
rm -rf "$work"
mkdir -p "$work"
cat > "$work/box.geo" <<'GEO'
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
Physical Volume(1) = {1};
Physical Surface("inlet", 1) = {1};
Physical Surface("outlet", 2) = {2};
Physical Surface("sides", 3) = {3, 4, 5, 6};
Mesh.CharacteristicLengthMax = 0.5;
GEO
gmsh -3 "$work/box.geo" -format msh41 -o "$work/box.msh" > /dev/null
case=$work/case
"$bin" run --quiet --domain "$work/box.msh" --seeds 500 --out "" --openfoam "$case"

mkdir -p "$case/0"
header() {  # class object
  printf 'FoamFile { version 2.0; format ascii; class %s; object %s; }\n' "$1" "$2"
}
{ header volScalarField T
  cat <<'DICT'
dimensions [0 0 0 1 0 0 0];
internalField uniform 0.5;
boundaryField {
  inlet { type fixedValue; value uniform 1; }
  outlet { type fixedValue; value uniform 0; }
  sides { type zeroGradient; }
}
DICT
} > "$case/0/T"
{ header dictionary transportProperties; echo 'DT DT [0 2 -1 0 0 0 0] 1;'; } > "$case/constant/transportProperties"
# Implicit Euler steps of 100 diffusion times: each damps the transient by
# 1 / (1 + 100 pi^2); five reach the steady state.
{ header dictionary controlDict
  cat <<'DICT'
application laplacianFoam;
startFrom startTime; startTime 0; stopAt endTime; endTime 500; deltaT 100;
writeControl timeStep; writeInterval 5; writeFormat ascii; writePrecision 12;
DICT
} > "$case/system/controlDict"
{ header dictionary fvSchemes
  cat <<'DICT'
ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes { default none; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
DICT
} > "$case/system/fvSchemes"
{ header dictionary fvSolution
  cat <<'DICT'
solvers { T { solver PCG; preconditioner DIC; tolerance 1e-12; relTol 0; } }
SIMPLE { nNonOrthogonalCorrectors 3; }
DICT
} > "$case/system/fvSolution"

laplacianFoam -case "$case" > "$work/laplacianFoam.log" 2>&1 || { tail -20 "$work/laplacianFoam.log"; exit 1; }
postProcess -case "$case" -func writeCellCentres -time 500 > "$work/centres.log" 2>&1 \
  || { tail -20 "$work/centres.log"; exit 1; }
/usr/bin/python3 - "$case/500" <<'PY'
import math, re, sys
def field(path):
    text = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<(\w+)>\s*(\d+)\s*\((.*?)\n\)\s*;", text, re.S)
    if not m:
        sys.exit(f"no nonuniform internalField in {path}")
    kind, n, body = m.group(1), int(m.group(2)), m.group(3)
    if kind == "scalar":
        values = [float(v) for v in body.split()]
    else:
        values = [tuple(map(float, t.split())) for t in re.findall(r"\(([^()]*)\)", body)]
    if len(values) != n:
        sys.exit(f"{path}: {len(values)} values, expected {n}")
    return values
T = field(sys.argv[1] + "/T")
C = field(sys.argv[1] + "/C")
errors = [t - (1 - c[0]) for t, c in zip(T, C)]
worst = max(abs(e) for e in errors)
rms = math.sqrt(sum(e * e for e in errors) / len(errors))
print(f"laplacianFoam on {len(T)} cells: max |T - (1 - x)| = {worst:.3e}, rms = {rms:.3e}")
if not (worst < 1e-3 and rms < 2e-4):
    sys.exit("the solution is farther from T = 1 - x than the mesh's skewness allows")
PY
