#!/usr/bin/env bash
# Turmell quick start. Two commands, both idempotent (they install only what is missing and
# rebuild only what changed):
#   scripts/quickstart.sh gui    install, build and start the GUI on the simulated device
#   scripts/quickstart.sh test   install, build and run the whole test suite (what CI runs)
# Run as root or as a user with sudo, on Debian 12.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
# shellcheck source=scripts/lib.sh
source "$here/lib.sh"

usage() {
  sed -n '2,6p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
}

case "${1:-}" in
  gui)
    shift
    turmell_install_packages "$here/packages-gui.txt"
    turmell_configure "$root" release
    turmell_build release turmell turmell-cli
    turmell_start_gui "$root/build/release" "$@"
    ;;
  test)
    shift
    turmell_install_packages "$here/packages-gui.txt" "$here/packages-test.txt"
    turmell_run_tests "$root" "$@"
    ;;
  -h | --help | help)
    usage
    ;;
  *)
    usage >&2
    exit 2
    ;;
esac
