#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
#
# The independent recomputation (recompute.py) over replay configs other
# than the defaults, on the ring fixture with collisions (no SUMO): the
# ring's hover points, random waypoints and greedy flights (positions taken
# as given), the SNR channel, a service rate that makes queues unstable
# (+inf sojourns, flagged), the non-preemptive queue, deadline misses, no
# climb work, other ranges and seeds.
#
#   configs.sh DAVN SOURCE_DIR
set -euo pipefail

if [[ $# -ne 2 ]]; then
	echo "usage: configs.sh DAVN SOURCE_DIR" >&2
	exit 2
fi
davn=$(realpath "$1") src=$(realpath "$2")
. "$(dirname "$0")/lib.sh" recompute
needs_python numpy h5py

cd "$tmp"
run "$davn" ingest "$src/data/fixtures/ring-collision" -o trace.h5
variants=(
	"--per-vehicle"
	"--per-vehicle --set trajectory.policy=hover --set channel.interference=none --set queue.discipline=nonpreemptive"
	"--set trajectory.policy=hover --set queue.service=rate --set queue.service_rate_hz=20"
	"--set trajectory.policy=random-waypoint --set uav.range_m=300 --seed 7"
	"--per-vehicle --set trajectory.policy=greedy --set uav.range_m=250 --set uav.weight_n=0 --set delay.deadline_s=1e-5"
	"--set trajectory.policy=hover --set uav.count=6 --set uav.tx_power_w=0.1 --set channel.carrier_frequency_hz=5.8e9"
)
n=0
for v in "${variants[@]}"; do
	n=$((n + 1))
	# shellcheck disable=SC2086 # the variant's words
	run "$davn" replay trace.h5 $v -o "d$n.h5"
	run "$python" "$src/tests/scenarios/recompute.py" trace.h5 "d$n.h5"
	echo "== replay $v"
	grep -E "^(steps|exercised)" "$log"
done
echo "ok: $n configs recomputed"
