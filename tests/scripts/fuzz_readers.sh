#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ with clang and runs each for SECONDS
# (two at a time), from the committed corpus. Fails, naming the target and the
# input it saved, on any crash, hang, leak or sanitizer report. libFuzzer's
# random seed is 1 (FUZZ_SEED=N for another), so that a run can be repeated.
# usage: fuzz_readers.sh SECONDS BUILD_DIR [TARGET...]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
source "$here/require.sh"
seconds="$1"
build="$2"
shift 2
source_dir="$here/../../fuzz"
require_program clang++ "clang libclang-rt-14-dev"
cmake -S "$source_dir" -B "$build" -DCMAKE_CXX_COMPILER=clang++ > "$build.configure.log" 2>&1 \
  || { cat "$build.configure.log"; exit 1; }
cmake --build "$build" -j2 > "$build.build.log" 2>&1 || { tail -40 "$build.build.log"; exit 1; }
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(medit tetgen gmsh vtu vtk stl off obj seeds polymesh_vtu polymesh_openfoam)

run() {  # target: fuzzes from a copy of its corpus; new inputs stay in the build directory
  local t="$1" work="$build/work/$1"
  rm -rf "$work" && mkdir -p "$work/corpus" "$work/artifacts"
  if "$build/fuzz_$t" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2048 -print_final_stats=1 \
       -seed="${FUZZ_SEED:-1}" -artifact_prefix="$work/artifacts/" "$work/corpus" "$source_dir/corpus/$t" > "$work/log" 2>&1; then
    echo "$t: $(sed -n 's/^stat::number_of_executed_units: *//p' "$work/log") executions in $seconds s, no finding"
  else
    echo "$t: FAILED, input saved in $work/artifacts:"
    grep -m3 -E 'ERROR|SUMMARY|runtime error' "$work/log" || tail -5 "$work/log"
    return 1
  fi
}
export -f run
export build seconds source_dir
printf '%s\n' "${targets[@]}" | xargs -P 2 -I{} bash -c 'run {}'
