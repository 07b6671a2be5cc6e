#!/usr/bin/env bash
# A Gmsh model of two physical volumes (a ball inside a box, a curved
# interface) meshed region by region: checkMesh accepts the case, which has a
# cellZone per region, and `cvtmesh check` the VTU and the case.
# usage: check_openfoam_regions.sh CVTMESH_BINARY WORK_DIR
set -euo pipefail
bin=$1
work=$2
here=$(cd "$(dirname "$0")" && pwd)
# shellcheck disable=SC1091
source "$here/require.sh"
require_program gmsh gmsh
rm -rf "$work"
mkdir -p "$work"
cat > "$work/ball.geo" <<'GEO'
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
Sphere(2) = {0.5, 0.5, 0.5, 0.3};
v() = BooleanFragments{ Volume{1}; Delete; }{ Volume{2}; Delete; };
Physical Volume(1) = {v(0)};
Physical Volume(2) = {v(1)};
Mesh.CharacteristicLengthMax = 0.12;
GEO
gmsh -3 "$work/ball.geo" -format msh41 -o "$work/ball.msh" > /dev/null
args=(--domain "$work/ball.msh" --field radial --p 4 --seeds-per-region 200 --max-iter 10 --lloyd-iter 10)
bash "$here/check_openfoam.sh" "$bin" "$work/case" "${args[@]}"
zones="$work/case/constant/polyMesh/cellZones"
grep -q "^region1$" "$zones" || { echo "no cellZone region1" >&2; exit 1; }
grep -q "^region2$" "$zones" || { echo "no cellZone region2" >&2; exit 1; }
"$bin" run --quiet --out "$work/ball.vtu" "${args[@]}"
"$bin" check "$work/ball.vtu" --volume 1 | tail -n 1 | grep -q "^valid$" || { echo "cvtmesh check: not valid" >&2; exit 1; }
# The case reads back with its cellZones as regions: the interface faces merged
# across the ball's bends are checked as interfaces, not as inner faces.
"$bin" check "$work/case" --volume 1 | tail -n 1 | grep -q "^valid$" || { echo "cvtmesh check of the case: not valid" >&2; exit 1; }
