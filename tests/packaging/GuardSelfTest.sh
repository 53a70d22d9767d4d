#!/usr/bin/env bash
# The package guard must catch a package that the build uses and the lists leave out. Runs the
# guard on this build with copies of the lists from which one package is removed, and expects
# a failure that names the package and the file that needed it:
#   - libqt6opengl6-dev (Qt 3D's CMake configuration needs Qt6OpenGL): the fresh-machine
#     failure that the guard was made for;
#   - socat (a tool the serial tests call).
# Then the lists as they are must pass.
#   GuardSelfTest.sh SOURCE_DIR BUILD_DIR
set -uo pipefail
src=$1 build=$2
guard="$src/scripts/check-packages.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

expect_missing() { # PACKAGE LISTFILE-TO-EDIT EXPECTED-TEXT
  local pkg=$1 list=$2 text=$3
  mkdir -p "$tmp/$pkg"
  for f in "$src"/scripts/packages-*.txt; do
    if [ "$(basename "$f")" = "$list" ]; then
      grep -vx "$pkg" "$f" >"$tmp/$pkg/$(basename "$f")"
      grep -qx "$pkg" "$tmp/$pkg/$(basename "$f")" && fail "could not remove $pkg from $list"
    else
      cp "$f" "$tmp/$pkg/"
    fi
  done
  local args=()
  for f in "$tmp/$pkg"/packages-*.txt; do args+=(--list "$f"); done
  "$guard" "${args[@]}" "$build" >"$tmp/$pkg.out" 2>&1
  local rc=$?
  cat "$tmp/$pkg.out"
  [ "$rc" -eq 1 ] || fail "the guard exited $rc without $pkg (expected 1)"
  grep -q "^  $pkg  (needs " "$tmp/$pkg.out" || fail "the guard did not name $pkg"
  grep -q "$text" "$tmp/$pkg.out" || fail "the guard did not name the file that needs $pkg ($text)"
  echo "ok: without $pkg the guard fails and names it"
}

expect_missing libqt6opengl6-dev packages-gui.txt 'Qt6OpenGLConfig.cmake'
expect_missing socat packages-test.txt '/usr/bin/socat'

"$guard" "$build" >"$tmp/all.out" 2>&1 || { cat "$tmp/all.out"; fail "the guard fails with the lists as they are"; }
cat "$tmp/all.out"
echo "ok: the lists as they are pass"
