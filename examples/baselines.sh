#!/bin/sh
# SPDX-License-Identifier: MIT
# The baseline tables of docs/PLACEMENT.md, from a clone:
#
#     examples/baselines.sh [BUILD_DIR]      (default build/release; or sh examples/baselines.sh)
#
# 1. the default sweep (`make dataset`; whatever is stored is reused): the
#    four policies over one hour at each density, scored;
# 2. the same traces with a 300 m coverage radius, where four hover points
#    no longer cover the ring: replayed into out/baselines-300m/, scored.
# POSIX sh: no arrays, no pipefail (dash is Debian's sh).
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build/release}
davn="$build/davn"
cd "$here"
"$davn" sweep data/configs/default-sweep.toml -j "$(nproc)" -q >/dev/null

echo "## The default sweep (uav.range_m = 500)"
"$davn" score out/report

# The sweep's traces in index order (density by density), with their density.
traces=$(/usr/bin/python3 -c '
import json, sys
seen = {}
for d in json.load(open(sys.argv[1]))["datasets"]:
    seen.setdefault(d["trace"], d["parameters"]["density"])
for trace, density in seen.items():
    print(trace, density)' out/report/index.json)
out=out/baselines-300m
mkdir -p "$out"
set --  # the datasets, in order
while read -r trace density; do
  for policy in report hover random-waypoint greedy; do
    ds="$out/$density-$policy.h5"
    "$davn" replay "out/report/$trace" --config data/configs/report.toml \
      --set uav.range_m=300 --set "trajectory.policy=$policy" -o "$ds" -q --force
    set -- "$@" "$ds"
  done
done <<TRACES
$traces
TRACES
echo
echo "## The same traces, uav.range_m = 300"
"$davn" score "$@"
