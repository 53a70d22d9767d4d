#!/usr/bin/env bash
# Builds the Debian package from a Release build, checks it as a clinic's IT would meet it, and
# removes it again:
#   - the package guard on the Release build with the GUI list alone (what `quickstart.sh gui`
#     installs);
#   - lintian (no errors; the warnings we keep are listed in docs/development.md), the desktop
#     entry (desktop-file-validate) and the AppStream metainfo (appstreamcli validate --no-net);
#   - `apt-get install ./turmell_<version>_amd64.deb`, then from outside the source tree:
#     `turmell-cli --version`, `man turmell-cli` content, a CLI command on an installed device
#     profile by name, `turmell --help` and `turmell --version` with no display,
#     `turmell --demo --screenshot` under Xvfb (English and Spanish, the translation from its
#     installed place);
#   - `apt-get remove`, and that no file of the package is left.
# Needs root (apt-get). Used by `quickstart.sh test` (so by CI) after the test suite.
#   scripts/test-deb.sh [SOURCE_ROOT]
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=${1:-$(cd "$here/.." && pwd)}
# shellcheck source=scripts/lib.sh
source "$here/lib.sh"

if [ "$(id -u)" -ne 0 ] && ! command -v sudo >/dev/null 2>&1; then
  turmell_die "test-deb: needs root or sudo to install the package"
fi

turmell_configure "$root" release
turmell_log "building the Release programs and the Debian package"
turmell_build release
(cd "$root/build/release" && cpack -G DEB >"$root/build/release/cpack.log" 2>&1) ||
  { cat "$root/build/release/cpack.log" >&2; turmell_die "test-deb: cpack failed"; }
version=$(sed -n 's/^CMAKE_PROJECT_VERSION:STATIC=//p' "$root/build/release/CMakeCache.txt")
deb="$root/build/release/turmell_${version}_amd64.deb"
[ -f "$deb" ] || turmell_die "test-deb: cpack did not write $deb"
turmell_log "package: $deb ($(du -k "$deb" | cut -f1) kB)"

"$here/check-packages.sh" --list "$here/packages-gui.txt" --without-tools "$root/build/release"

turmell_log "lintian"
lint="$root/build/release/lintian.log"
# lintian exits 0 with warnings and 1 with errors; both are read from its output.
lintian --tag-display-limit 0 --display-info "$deb" >"$lint" 2>&1 || true
cat "$lint" >&2
if grep -q '^E: ' "$lint"; then turmell_die "test-deb: lintian reports errors (above)"; fi
# No warning is kept (docs/development.md lists the information tags that remain, and why).
if grep -q '^W: ' "$lint"; then turmell_die "test-deb: lintian reports warnings (above)"; fi

extract=$(mktemp -d)
trap 'rm -rf "$extract"' EXIT
dpkg-deb -x "$deb" "$extract"
desktop-file-validate "$extract/usr/share/applications/org.turmell.Turmell.desktop"
appstreamcli validate --no-net "$extract/usr/share/metainfo/org.turmell.Turmell.metainfo.xml"

turmell_log "installing the package"
export DEBIAN_FRONTEND=noninteractive
turmell_as_root apt-get install -y -qq --no-install-recommends "$deb" >/dev/null
trap 'rm -rf "$extract"; turmell_as_root apt-get remove -y -qq turmell >/dev/null 2>&1 || true' EXIT

# From a folder that has nothing of the source tree, with no build folder on PATH.
cd /
PATH=/usr/sbin:/usr/bin:/sbin:/bin
for p in /usr/bin/turmell /usr/bin/turmell-cli; do
  [ -x "$p" ] || turmell_die "test-deb: $p is not installed"
done
/usr/bin/turmell-cli --version | grep -qx "turmell-cli $version" ||
  turmell_die "test-deb: turmell-cli --version does not say $version"
/usr/bin/turmell-cli device show --device prototype >/dev/null ||
  turmell_die "test-deb: turmell-cli does not find the installed prototype profile by name"
man -P cat turmell-cli 2>/dev/null | grep -q 'COMMANDS' ||
  turmell_die "test-deb: the turmell-cli man page is missing or has no COMMANDS section"
env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM /usr/bin/turmell --help | grep -q -- '--demo' ||
  turmell_die "test-deb: turmell --help without a display failed"
env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM /usr/bin/turmell --version | grep -q "$version" ||
  turmell_die "test-deb: turmell --version without a display failed"
shots=$(mktemp -d)
for lang in en es; do
  QT3D_RENDERER=opengl xvfb-run -a -s '-screen 0 1280x800x24' \
    /usr/bin/turmell --demo --lang "$lang" --screenshot "$shots/demo-$lang.png" ||
    turmell_die "test-deb: the installed turmell --demo --lang $lang failed"
  [ -s "$shots/demo-$lang.png" ] || turmell_die "test-deb: no screenshot from the installed GUI"
done
turmell_log "installed programs ran: screenshots in $shots"

turmell_log "removing the package"
turmell_as_root apt-get remove -y -qq turmell >/dev/null
trap 'rm -rf "$extract"' EXIT
left=""
while IFS= read -r f; do
  f=${f#.}
  [ -n "$f" ] && [ -f "$f" ] && left="$left $f"
done < <(cd "$extract" && find . -type f)
[ -z "$left" ] || turmell_die "test-deb: files left after removal:$left"
turmell_log "the package installed, ran and was removed cleanly"
