#!/usr/bin/env bash
# The Debian package from cpack: its dependencies are packages installed here,
# dpkg installs it (into a root of its own, not to disturb the system), and
# the example project builds against what it installed.
# usage: check_deb.sh CMAKE BUILD_DIR EXAMPLES_DIR WORK_DIR
set -euo pipefail
cmake=$1 build=$2 examples=$3 work=$4
for tool in dpkg dpkg-deb dpkg-shlibdeps; do
  command -v $tool > /dev/null || { echo "$tool is missing (apt-get install dpkg-dev)" >&2; exit 1; }
done
rm -rf "$work"
mkdir -p "$work"
cpack=$(dirname "$cmake")/cpack
"$cpack" -G DEB --config "$build/CPackConfig.cmake" -B "$work/package" > "$work/cpack.log" \
  || { cat "$work/cpack.log" >&2; exit 1; }
deb=$(ls "$work"/package/*.deb)
depends=$(dpkg-deb -f "$deb" Depends)
echo "$(basename "$deb"): $(du -h "$deb" | cut -f1); Depends: $depends"
echo "$depends" | grep -q libtbb || { echo "Depends lacks the run-time libraries: $depends" >&2; exit 1; }
# Each dependency (one alternative of each) is an installed package.
IFS=',' read -ra clauses <<< "$depends"
for clause in "${clauses[@]}"; do
  met=no
  IFS='|' read -ra alternatives <<< "$clause"
  for alternative in "${alternatives[@]}"; do
    name=$(echo "$alternative" | sed -e 's/(.*)//' -e 's/[[:space:]]//g')
    if dpkg-query -W -f='${Status}' "$name" 2> /dev/null | grep -q "install ok installed"; then met=yes; fi
  done
  [ $met = yes ] || { echo "dependency not installed here: $clause" >&2; exit 1; }
done
root=$work/root
mkdir -p "$root/var/lib/dpkg/info" "$root/var/lib/dpkg/updates"
touch "$root/var/lib/dpkg/status"
dpkg --force-not-root --force-depends --force-script-chrootless --root="$root" --log=/dev/null -i "$deb" > "$work/dpkg.log" \
  || { cat "$work/dpkg.log" >&2; exit 1; }
bash "$(dirname "$0")/build_example.sh" "$cmake" "$examples" "$root/usr" "$work/example"
echo "installed: $(du -sh "$root/usr" | cut -f1)"
