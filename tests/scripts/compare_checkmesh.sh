#!/usr/bin/env bash
# The quality report against OpenFOAM's own checkMesh on the same mesh: the
# largest skewness and the largest non-orthogonality (cell centres) must agree
# to 1e-3. (checkMesh's "average" is the angle of the mean cosine, not the mean
# angle the report gives, so it is not compared.)
# usage: compare_checkmesh.sh CVTMESH_BINARY WORK_DIR [cvtmesh run options...]
set -euo pipefail
bin=$1
work=$2
shift 2
rm -rf "$work"
mkdir -p "$work"
"$bin" run --quiet --out "" --openfoam "$work/case" --report "$work/report.json" "$@"
# shellcheck disable=SC1091
source "$(dirname "$0")/require.sh"
require_openfoam
checkMesh -case "$work/case" > "$work/checkMesh.log" 2>&1 || true
/usr/bin/python3 - "$work/report.json" "$work/checkMesh.log" <<'PY'
import json, re, sys
q = json.load(open(sys.argv[1]))["quality"]
log = open(sys.argv[2]).read()
skew = float(re.search(r"Max skewness = ([0-9.eE+-]+)", log).group(1))
m = re.search(r"Mesh non-orthogonality Max: ([0-9.eE+-]+)", log)
pairs = [("skewness max", skew, q["skewness"]["max"]),
         ("non-orthogonality max", float(m.group(1)), q["non_orthogonality_centres"]["max"])]
bad = False
for name, foam, ours in pairs:
    ok = abs(foam - ours) <= 1e-3 * max(1.0, abs(foam))
    print(f"{name}: checkMesh {foam}, report {ours}{'' if ok else '  MISMATCH'}")
    bad = bad or not ok
sys.exit(1 if bad else 0)
PY
