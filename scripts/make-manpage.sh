#!/usr/bin/env bash
# Writes a man page (roff) generated from a program's own --help, so that the page and the
# program cannot disagree. For turmell-cli it adds one subsection per command from
# `turmell-cli <command> --help`.
#   scripts/make-manpage.sh PROGRAM NAME VERSION SUMMARY OUT.1
set -euo pipefail
[ $# -eq 5 ] || { echo "usage: make-manpage.sh PROGRAM NAME VERSION SUMMARY OUT.1" >&2; exit 2; }
program=$1 name=$2 version=$3 summary=$4 out=$5
export QT_QPA_PLATFORM=offscreen

# Text into roff: backslashes doubled, hyphens in options kept as ASCII minus signs, lines
# that would start with a control character (. or ') protected.
roff() { sed -e 's/\\/\\e/g' -e 's/-/\\-/g' -e "s/^\\([.']\\)/\\\\\\&\\1/"; }

# The usage line names the program as it was started (a build path): use its name instead.
help=$("$program" --help | sed "1s|^Usage: [^ ]*|Usage: $name|")
date=$(date -u -d "@${SOURCE_DATE_EPOCH:-$(date +%s)}" +%Y-%m-%d)
upper=$(echo "$name" | tr '[:lower:]' '[:upper:]')
tmp="$out.tmp"
{
  printf '.TH %s 1 "%s" "%s %s" "User Commands"\n' "$upper" "$date" "$name" "$version"
  printf '.SH NAME\n%s \\- %s\n' "$(echo "$name" | roff)" "$(echo "$summary" | roff)"
  printf '.SH SYNOPSIS\n'
  echo "$help" | sed -n 's/^Usage: //p' | head -n 1 | roff | sed 's/^/.B /'
  printf '.SH DESCRIPTION\n.nf\n'
  echo "$help" | sed '1{/^Usage: /d}' | roff
  printf '.fi\n'
  commands=$(echo "$help" | awk '/^Commands:/ { on = 1; next } on && /^  [a-z]/ { print $1 } on && /^$/ { on = 0 }')
  if [ -n "$commands" ]; then
    printf '.SH COMMANDS\n'
    for c in $commands; do
      printf '.SS %s\n.nf\n' "$c"
      "$program" "$c" --help | sed "1s|^Usage: [^ ]*|Usage: $name|" | roff
      printf '.fi\n'
    done
  fi
  printf '.SH FILES\n'
  printf '.TP\n.I /usr/share/turmell/devices\n'
  printf 'Device profiles (JSON) that \\-\\-device takes by name.\n'
  printf '.TP\n.I /usr/share/turmell/translations\n'
  printf 'The translations of the user interface and the reports.\n'
  printf '.SH SEE ALSO\n'
  printf 'The documentation in\n.IR /usr/share/doc/turmell .\n'
} >"$tmp"
mv "$tmp" "$out"
