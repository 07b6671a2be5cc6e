#!/usr/bin/env bash
# The CMake package as a user gets it: cmake --install into a fresh prefix,
# the example project built against that prefix alone, both programs run.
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
bash "$(dirname "$0")/build_example.sh" "$cmake" "$examples" "$prefix" "$work/example"
echo "installed: $(du -sh "$prefix" | cut -f1)"
