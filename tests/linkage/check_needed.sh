#!/usr/bin/env bash
# Checks the shared libraries a program loads: the NEEDED entries of its dynamic section.
#
#   check_needed.sh PROGRAM absent|present LIBRARY...
#
# absent: fails if any NEEDED entry starts with one of the LIBRARY names; present: fails
# unless each has one. A program without NEEDED entries fails either way, so a check that
# reads nothing cannot pass.
set -euo pipefail

program=$1 want=$2
shift 2
needed=$(readelf -d "$program" | sed -n 's/.*(NEEDED).*\[\(.*\)\].*/\1/p')
if [[ -z $needed ]]; then
  echo "$program: no NEEDED entries read" >&2
  exit 1
fi

status=0
for library in "$@"; do
  found=$(grep -E "^$library([.-]|[0-9]|$)" <<<"$needed" || true)
  if [[ $want == absent && -n $found ]]; then
    echo "$program loads $found" >&2
    status=1
  elif [[ $want == present && -z $found ]]; then
    echo "$program does not load $library; it loads:" $needed >&2
    status=1
  fi
done
exit $status
