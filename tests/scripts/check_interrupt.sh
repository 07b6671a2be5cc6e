#!/usr/bin/env bash
# Nothing lost. SIGINT stops a run at its next iteration and writes the best
# result so far, with status "stopped"; SIGKILL while the VTU is being written
# leaves the previous file, byte for byte (written beside it, then renamed).
# usage: check_interrupt.sh CVTMESH_BINARY WORK_DIR
set -euo pipefail
bin=$1 work=$2
rm -rf "$work"
mkdir -p "$work"
cd "$work"

# SIGINT by both methods: a run far longer than the wait.
for method in exact hierarchical; do
  "$bin" run --method $method --seeds 10000 --field radial --p 4 --out "$method.vtu" --report "$method.json" \
    --quiet --no-memory-check &
  pid=$!
  sleep 2
  kill -INT $pid
  code=0
  wait $pid || code=$?
  [ $code -eq 0 ] || { echo "$method: exit code $code after SIGINT" >&2; exit 1; }
  grep -q '"status": "stopped"' "$method.json" || { echo "$method: the report does not say stopped" >&2; exit 1; }
  "$bin" check "$method.vtu" > /dev/null || { echo "$method: the mesh written after SIGINT is not valid" >&2; exit 1; }
done

# SIGKILL once the temporary VTU appears: the previous output stays whole.
echo "previous output" > killed.vtu
"$bin" run --seeds 10000 --max-iter 2 --lloyd-iter 2 --ascii --out killed.vtu --quiet &
pid=$!
for _ in $(seq 1 6000); do
  if compgen -G "killed.vtu.tmp*" > /dev/null; then break; fi
  sleep 0.01
done
compgen -G "killed.vtu.tmp*" > /dev/null || { echo "the run never started writing" >&2; exit 1; }
kill -KILL $pid
wait $pid || true
[ "$(cat killed.vtu)" = "previous output" ] || { echo "SIGKILL during the write changed the previous output" >&2; exit 1; }
echo "ok"
