#!/bin/sh
# Skinning side by side with ozz-animation (issue 20's comparison), which is not a Debian
# package: give it a checkout of https://github.com/guillaumeblanc/ozz-animation.
#
#   scripts/ozz-side-by-side.sh /path/to/ozz-animation [runs]
#
# Builds ozz's runtime twice (at our Release flags, -O3, and at -O3 -march=native), our
# Release runtime, and bench/ozz/side_by_side.cpp against each, then runs each binary `runs`
# times (default 4) and prints every run: take the best of them, as the slow phases of a shared
# machine only ever make a run slower.
set -eu
ozz=$(cd "${1:?usage: $0 OZZ_CHECKOUT [runs]}" && pwd)
runs=${2:-4}
here=$(cd "$(dirname "$0")/.." && pwd)
work=${OZZ_WORK:-/tmp/avatara-ozz}
mkdir -p "$work"
cmake -S "$here" -B "$here/build-release" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$here/build-release" --target avatara_runtime
for flags in same native; do
  cxx="-O3 -DNDEBUG"
  [ "$flags" = native ] && cxx="$cxx -march=native"
  cmake -S "$ozz" -B "$work/ozz-$flags" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="$cxx" \
    -Dozz_build_tools=OFF -Dozz_build_fbx=OFF -Dozz_build_gltf=OFF -Dozz_build_samples=OFF \
    -Dozz_build_howtos=OFF -Dozz_build_tests=OFF -Dozz_build_postfix=OFF >/dev/null
  cmake --build "$work/ozz-$flags" --target ozz_geometry ozz_base >/dev/null
  g++ -std=c++20 $cxx -I"$here" -I"$ozz/include" "$here/bench/ozz/side_by_side.cpp" \
    "$here/build-release/runtime/libavatara_runtime.a" \
    "$work/ozz-$flags/src/geometry/runtime/libozz_geometry.a" "$work/ozz-$flags/src/base/libozz_base.a" \
    -lpthread -o "$work/side_by_side_$flags"
done
for flags in same native; do
  echo "== ozz built with $( [ "$flags" = same ] && echo 'our flags (-O3)' || echo '-O3 -march=native')"
  i=0
  while [ $i -lt "$runs" ]; do "$work/side_by_side_$flags"; echo; i=$((i + 1)); done
done
