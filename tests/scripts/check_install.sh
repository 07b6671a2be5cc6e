#!/usr/bin/env bash
# The CMake package as a user gets it: cmake --install into a fresh prefix,
# the example project built against that prefix alone, both programs run.
# The installed headers are the API and what it includes: each compiles on its
# own, and none is installed that cvtmesh/cvtmesh.hpp does not reach.
# usage: check_install.sh CMAKE BUILD_DIR EXAMPLES_DIR WORK_DIR
set -euo pipefail
cmake=$1 build=$2 examples=$3 work=$4
rm -rf "$work"
mkdir -p "$work"
prefix=$work/prefix
"$cmake" --install "$build" --prefix "$prefix" > "$work/install.log"
config=$(find "$prefix" -name cvtmeshConfig.cmake)
[ -n "$config" ] || { echo "no cvtmeshConfig.cmake under $prefix" >&2; exit 1; }
[ -f "$(dirname "$config")/cvtmeshConfigVersion.cmake" ] || { echo "no version file beside $config" >&2; exit 1; }
include=$prefix/include
[ -f "$include/cvtmesh/cvtmesh.hpp" ] || { echo "cvtmesh/cvtmesh.hpp is not installed" >&2; exit 1; }
cxx=${CXX:-c++}
flags=(-std=c++17 -fsyntax-only -I"$include" -I/usr/include/eigen3)
(cd "$include" && find cvtmesh -name '*.hpp' | sort) > "$work/installed.txt"
while read -r header; do
  echo "#include <$header>" | "$cxx" "${flags[@]}" -x c++ - \
    || { echo "installed header $header does not compile on its own" >&2; exit 1; }
done < "$work/installed.txt"
echo '#include <cvtmesh/cvtmesh.hpp>' | "$cxx" "${flags[@]/-fsyntax-only/-MM}" -x c++ - \
  | tr ' \\' '\n\n' | sed -n "s|^$include/||p" | sort -u > "$work/reached.txt"
if ! diff "$work/reached.txt" "$work/installed.txt" > "$work/headers.diff"; then
  echo "installed headers differ from those cvtmesh/cvtmesh.hpp includes (< reached only, > installed only):" >&2
  cat "$work/headers.diff" >&2
  exit 1
fi
echo "headers: $(wc -l < "$work/installed.txt") installed"
bash "$(dirname "$0")/build_example.sh" "$cmake" "$examples" "$prefix" "$work/example"
echo "installed: $(du -sh "$prefix" | cut -f1)"
