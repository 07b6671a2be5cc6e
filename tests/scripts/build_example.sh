#!/usr/bin/env bash
# Builds examples/ against the cvtmesh installed under PREFIX and runs it and
# the installed program: each must use PREFIX's libraries, not a build tree's.
# usage: build_example.sh CMAKE EXAMPLES_DIR PREFIX WORK_DIR
set -euo pipefail
cmake=$1 examples=$2 prefix=$3 work=$4
rm -rf "$work"
mkdir -p "$work"
"$cmake" -S "$examples" -B "$work/build" -DCMAKE_PREFIX_PATH="$prefix" > "$work/configure.log" \
  || { cat "$work/configure.log" >&2; exit 1; }
"$cmake" --build "$work/build" -j2 > "$work/build.log" || { cat "$work/build.log" >&2; exit 1; }
prefix_real=$(realpath "$prefix")
for program in "$work/build/embed" "$prefix/bin/cvtmesh"; do
  libs=$(ldd "$program" | grep libcvtmesh || true)
  [ -n "$libs" ] || { echo "$program does not link cvtmesh's libraries" >&2; exit 1; }
  if echo "$libs" | grep -v -q "$prefix_real"; then
    echo "$program does not use the libraries installed in $prefix:" >&2
    echo "$libs" >&2
    exit 1
  fi
done
"$work/build/embed" 300 "$work/torus.vtu"
"$prefix/bin/cvtmesh" run --seeds 200 --out "$work/box.vtu" --quiet
"$prefix/bin/cvtmesh" check "$work/box.vtu" > /dev/null
