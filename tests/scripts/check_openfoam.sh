#!/usr/bin/env bash
# Writes an OpenFOAM case with cvtmesh and runs OpenFOAM's own checkMesh on it:
# it must end with "Mesh OK." and report no failed check.
# usage: check_openfoam.sh CVTMESH_BINARY CASE_DIR [cvtmesh run options...]
set -euo pipefail
bin=$1
case_dir=$2
shift 2
rm -rf "$case_dir"
"$bin" run --quiet --out "" --openfoam "$case_dir" "$@"
# shellcheck disable=SC1091
source "$(dirname "$0")/require.sh"
require_openfoam
log=$(checkMesh -case "$case_dir" 2>&1)
echo "$log" | tail -n 25
echo "$log" | grep -q "Mesh OK." || { echo "checkMesh did not report Mesh OK." >&2; exit 1; }
if echo "$log" | grep -q -E "^\s*\*\*\*|Failed [1-9][0-9]* mesh checks"; then
  echo "checkMesh reported a failed check" >&2
  exit 1
fi
