#!/usr/bin/env bash
# The benchmark suites' output, not their speed: tables12 and depths at tiny
# sizes write DIR/SUITE.json with the paper's columns, the gaps against the
# targets and every method's result; tables12 draws Fig. 6 where matplotlib is.
# usage: check_bench.sh CVTMESH_BENCH_BINARY WORK_DIR
set -euo pipefail
bench=$1 work=$2
rm -rf "$work"
mkdir -p "$work"
"$bench" tables12 --seeds 200 --out-dir "$work" > "$work/stdout.json"
"$bench" depths --seeds 400 --depths 1 4 --leaf-seeds 50 --match-iter 0 --no-thread-scaling --out-dir "$work" \
  > /dev/null
/usr/bin/python3 - "$work" <<'PY'
import json, math, os, sys
work = sys.argv[1]
t = json.load(open(os.path.join(work, "tables12.json")))
assert t == {k: v for k, v in json.load(open(os.path.join(work, "stdout.json"))).items()}, "stdout differs from the file"
for col in ("hierarchical_before", "hierarchical_after", "exact"):
    for src in (t, t["paper"]):
        c = src[col]
        assert c["energy"] > 0 and c["grad_norm"]["max"] >= c["grad_norm"]["min"] > 0, col
        assert c["shape_ratio"]["max"] >= c["shape_ratio"]["mean"] >= c["shape_ratio"]["min"] >= 1, col
    assert t[col]["valid"], col
gap = t["energy_gap_after_vs_exact"]
assert math.isclose(gap, t["hierarchical_after"]["energy"] / t["exact"]["energy"] - 1, rel_tol=1e-12)
assert t["targets"]["energy_met"] == (abs(gap) <= t["targets"]["energy_gap"])
assert t["junction_seeds"] > 0 and t["junction_over_interior"] > 0, "no junction found at the cut"
assert t["exact_status"] == "converged" and len(t["exact_history"]) > 0
assert all(a["seconds"] <= b["seconds"] for a, b in zip(t["exact_history"], t["exact_history"][1:]))
assert math.isclose(t["exact_history"][-1]["energy"], t["exact"]["energy"], rel_tol=1e-6)
if "drawn" in t.get("pictures", ""):
    assert os.path.getsize(os.path.join(work, "flatbox_energy.png")) > 0
d = json.load(open(os.path.join(work, "depths.json")))
assert [h["depth"] for h in d["hierarchical"]] == [1, 4]
assert d["hierarchical"][0]["leaves"] == 1 and d["hierarchical"][1]["leaves"] == 8, d["hierarchical"]
assert all(h["valid"] for h in d["hierarchical"]) and d["exact"]["valid"]
print("bench suites: tables12 gap %.3g, depths leaves %s" % (gap, [h["leaves"] for h in d["hierarchical"]]))
PY
