#!/bin/sh
# SPDX-License-Identifier: MIT
# The step kernel's lane objects (one per instruction set) must define no
# weak or unique symbols: the linker would keep one variant's copy of such a
# function for every caller, and a CPU without that instruction set would
# run it. Usage: lanes_symbols.sh NM OBJECT...
set -eu
nm=$1
shift
[ $# -gt 0 ] || { echo "lanes_symbols: no objects given" >&2; exit 1; }
bad=0
for o in "$@"; do
  [ -f "$o" ] || { echo "lanes_symbols: $o: no such object" >&2; exit 1; }
  weak=$("$nm" -C --defined-only "$o" | awk '$2 ~ /^[WVu]$/')
  if [ -n "$weak" ]; then
    echo "lanes_symbols: $o defines weak symbols:" >&2
    echo "$weak" >&2
    bad=1
  fi
  # and the variant's kernel table is there
  "$nm" --defined-only "$o" | grep -q 'lanes_' || { echo "lanes_symbols: $o has no kernel table" >&2; bad=1; }
done
[ $bad = 0 ] && echo "lanes_symbols: $# objects, no weak symbols"
exit $bad
