#!/usr/bin/env bash
# A box whose surfaces carry Gmsh physical names: the OpenFOAM case (binary)
# has one patch per name, and checkMesh accepts it.
# usage: check_openfoam_patches.sh CVTMESH_BINARY WORK_DIR
set -euo pipefail
bin=$1
work=$2
here=$(cd "$(dirname "$0")" && pwd)
# shellcheck disable=SC1091
source "$here/require.sh"
require_program gmsh gmsh
rm -rf "$work"
mkdir -p "$work"
cat > "$work/box.geo" <<'GEO'
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
Physical Volume(1) = {1};
Physical Surface("inlet", 3) = {1};
Physical Surface("sides", 4) = {2, 3, 4, 5, 6};
Mesh.CharacteristicLengthMax = 0.5;
GEO
gmsh -3 "$work/box.geo" -format msh41 -o "$work/box.msh" > /dev/null
bash "$here/check_openfoam.sh" "$bin" "$work/case" --domain "$work/box.msh" --seeds 200 --max-iter 5 --openfoam-binary
boundary="$work/case/constant/polyMesh/boundary"
grep -q "^    inlet$" "$boundary" || { echo "no inlet patch" >&2; exit 1; }
grep -q "^    sides$" "$boundary" || { echo "no sides patch" >&2; exit 1; }
grep -q "^2$" "$boundary" || { echo "expected two patches" >&2; exit 1; }
