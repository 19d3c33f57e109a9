#!/usr/bin/env bash
# Builds Debian's own oneTBB source with -fsanitize=thread into PREFIX, for `make test-tsan`.
#   tools/build_tsan_onetbb.sh PREFIX
#
# Why: the system libtbb.so is not instrumented, so ThreadSanitizer cannot see the synchronisation
# that happens inside it (task spawning, stealing, waiting). Against it, a 20-line program with one
# parallel_for, parallel_reduce, task_group and flow-graph node gives 56 race reports, one of them in
# the program's own read after parallel_for returned; suppressing them would hide real races in the
# same stacks. Built with TSan, the same library gives none, and a real race is still reported.
# So tpn's TSan build links this library and needs no suppressions.
#
# The source is the .orig tarball of the libtbb-dev Debian 12 installs (2021.8.0, checked by its
# SHA-256); Debian's patches to it touch only tests, warning flags and ittnotify, not the library.
# Takes about 30 s on 2 cores; does nothing when PREFIX already holds the library.
set -euo pipefail
prefix=$1
version=2021.8.0
sha256=7e9111b8bb59c8800bf6d0b06afe7b0891937443d2dae1ee1101c8e2ede6a7ef
url="http://deb.debian.org/debian/pool/main/o/onetbb/onetbb_${version}.orig.tar.xz"

[ -f "$prefix/lib/libtbb.so.12" ] && [ -f "$prefix/lib/cmake/TBB/TBBConfig.cmake" ] && exit 0

installed=$(dpkg-query -W -f='${Version}' libtbb-dev 2>/dev/null || true)
case "$installed" in
  "$version"-*) ;;
  *)
    echo "tpn: build_tsan_onetbb.sh: libtbb-dev is '${installed:-not installed}'; this script builds" \
      "oneTBB $version (Debian 12's) and its headers must match the installed ones" >&2
    exit 1
    ;;
esac

work="$prefix/src"
mkdir -p "$work"
tarball="$work/onetbb_${version}.orig.tar.xz"
if ! echo "$sha256  $tarball" | sha256sum --check --status 2>/dev/null; then
  echo "tpn: downloading oneTBB $version source from deb.debian.org"
  curl --fail --silent --show-error --location --retry 3 -o "$tarball.part" "$url"
  mv "$tarball.part" "$tarball"
  echo "$sha256  $tarball" | sha256sum --check --status || {
    echo "tpn: build_tsan_onetbb.sh: $tarball does not have the expected SHA-256 $sha256" >&2
    rm -f "$tarball"
    exit 1
  }
fi
rm -rf "$work/oneTBB-$version" "$work/build"
tar -xf "$tarball" -C "$work"

echo "tpn: building oneTBB $version with -fsanitize=thread into $prefix"
cmake -S "$work/oneTBB-$version" -B "$work/build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DTBB_SANITIZE=thread -DTBB_TEST=OFF -DTBB_EXAMPLES=OFF -DTBBMALLOC_BUILD=OFF -DTBB_STRICT=OFF \
  -DCMAKE_INSTALL_PREFIX="$prefix" -DCMAKE_INSTALL_LIBDIR=lib >"$work/configure.log" 2>&1 ||
  { tail -n 30 "$work/configure.log" >&2; exit 1; }
cmake --build "$work/build" -j "$(nproc)" >"$work/build.log" 2>&1 ||
  { tail -n 30 "$work/build.log" >&2; exit 1; }
cmake --install "$work/build" >/dev/null
