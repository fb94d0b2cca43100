#!/usr/bin/env bash
# Builds the SUNDIALS that Debian packages, from Debian's own source package, with -O2 into
# .deps/sundials/ inside the checkout (git-ignored), once. Debian 12's libsundials
# libraries are compiled without optimisation, and CVODE's per-step work is most of a
# flight's time; CMake prefers this build when it is there (CMakeLists.txt).
# Needs root (or sudo) the first time, for a deb-src entry and apt-get update. On any
# failure it says so and leaves the system package in use: nothing else depends on it.
set -uo pipefail
cd "$(dirname "$0")/.."
root="$PWD"
prefix="$root/.deps/sundials"
stamp="$prefix/.rocketsim-build"
version="$(dpkg-query -W -f='${Version}' libsundials-dev 2>/dev/null)"
source_pkg="$(dpkg-query -W -f='${source:Package}' libsundials-dev 2>/dev/null)"
if [ -z "$version" ] || [ -z "$source_pkg" ]; then
  echo "build_sundials: libsundials-dev is not installed; nothing to rebuild" >&2
  exit 0
fi
if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$source_pkg $version -O2" ]; then
  exit 0
fi
fail() {
  echo "build_sundials: $* -- CMake will use the system SUNDIALS (unoptimised, slower)" >&2
  exit 0
}
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive

# A deb-src entry for every deb entry of the machine's Debian sources, if there is none.
have_src() {
  grep -rqsE '^(Types:.*deb-src|deb-src )' /etc/apt/sources.list /etc/apt/sources.list.d/ 2>/dev/null
}
if ! have_src; then
  list=/etc/apt/sources.list.d/rocketsim-deb-src
  if ls /etc/apt/sources.list.d/*.sources > /dev/null 2>&1; then
    cat /etc/apt/sources.list.d/*.sources | sed -n '/^Types:/s/\bdeb\b/deb-src/;p' |
      $SUDO tee "$list.sources" > /dev/null || fail "cannot write $list.sources"
  elif [ -f /etc/apt/sources.list ]; then
    sed -n 's/^deb /deb-src /p' /etc/apt/sources.list | $SUDO tee "$list.list" > /dev/null ||
      fail "cannot write $list.list"
  else
    fail "no Debian sources to derive a deb-src entry from"
  fi
  $SUDO apt-get update -qq || fail "apt-get update failed"
fi

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
echo "build_sundials: building $source_pkg $version from Debian's source with -O2 into $prefix"
(cd "$work" && apt-get source -qq --download-only "$source_pkg=$version" > /dev/null 2>&1) ||
  fail "apt-get source $source_pkg=$version failed"
dsc="$(ls "$work"/*.dsc 2>/dev/null | head -1)"
[ -n "$dsc" ] || fail "no source package downloaded"
dpkg-source -x "$dsc" "$work/src" > /dev/null 2>&1 || fail "dpkg-source could not unpack $dsc"
rm -rf "$prefix"
cmake -S "$work/src" -B "$work/build" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_C_FLAGS_RELEASE="-O2 -DNDEBUG" -DCMAKE_INSTALL_PREFIX="$prefix" \
  -DCMAKE_INSTALL_LIBDIR=lib -DBUILD_SHARED_LIBS=ON -DBUILD_STATIC_LIBS=OFF \
  -DBUILD_CVODE=ON -DBUILD_ARKODE=OFF -DBUILD_CVODES=OFF -DBUILD_IDA=OFF -DBUILD_IDAS=OFF \
  -DBUILD_KINSOL=OFF -DEXAMPLES_ENABLE_C=OFF -DEXAMPLES_INSTALL=OFF \
  -DBUILD_FORTRAN_MODULE_INTERFACE=OFF > "$work/configure.log" 2>&1 ||
  { tail -20 "$work/configure.log" >&2; fail "configuring SUNDIALS failed"; }
cmake --build "$work/build" -j "$(nproc)" > "$work/build.log" 2>&1 ||
  { tail -20 "$work/build.log" >&2; fail "building SUNDIALS failed"; }
cmake --install "$work/build" > /dev/null 2>&1 || fail "installing SUNDIALS into $prefix failed"
echo "$source_pkg $version -O2" > "$stamp"
echo "build_sundials: done ($prefix)"
