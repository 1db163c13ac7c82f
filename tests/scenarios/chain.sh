#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
#
# One scenario from SUMO to a verified release, as a user runs it:
# davn traffic (with --trace) -> davn ingest (the same bytes) -> davn replay
# with the scenario's default policy -> validate -> score -> plot_dataset.py
# -> the independent recomputation (recompute.py) -> davn release -> davn
# verify --regenerate=scratch; then the whole chain again in another folder,
# to the same bytes.
#
#   chain.sh SCENARIO DAVN SOURCE_DIR
#
# SCENARIO is a bundled one (ring, highway, grid, town) or a folder the
# test makes with nothing davn-specific in it: `plain` (a .nod.xml, an
# .edg.xml and a .rou.xml of flows, SUMO's default vehicle type, run with
# --scale) or `osm` (only town.osm, run with --rate). Every component
# (SUMO, netconvert, /usr/bin/python3 with numpy, h5py, matplotlib,
# xarray) must be there: a missing one fails the test, it never skips.
set -euo pipefail

if [[ $# -ne 3 ]]; then
	echo "usage: chain.sh SCENARIO DAVN SOURCE_DIR" >&2
	exit 2
fi
name=$1 davn=$(realpath "$2") src=$(realpath "$3")
. "$(dirname "$0")/lib.sh" "scenario-$name"

for program in sumo netconvert; do
	command -v "$program" >/dev/null || fail "$program is not installed (Debian's sumo package)"
done
needs_python numpy h5py matplotlib xarray

# The scenario, its demand, and a warm-up that fills its roads; 60 s of
# traffic recorded (150 steps) keeps SUMO to about a second.
demand=() warmup=60 seed=3 hover=1
case $name in
ring)
	# 100 veh/km: vehicles blocking emergency ones (D25), and a collision.
	scenario=$src/data/scenarios/ring demand=(--density 100) warmup=8 hover=0
	;;
highway)
	scenario=$src/data/scenarios/highway demand=(--scale 1)
	;;
grid)
	scenario=$src/data/scenarios/grid demand=(--rate 1800)
	;;
town)
	scenario=$src/data/scenarios/town demand=(--rate 900)
	;;
plain)
	# An L-shaped road, two lanes each way, flows from both ends, no types.
	scenario=$tmp/plain
	mkdir "$scenario"
	cat >"$scenario/road.nod.xml" <<-'XML'
		<nodes>
		    <node id="a" x="0" y="0"/>
		    <node id="b" x="1500" y="0"/>
		    <node id="c" x="1500" y="1000"/>
		</nodes>
	XML
	cat >"$scenario/road.edg.xml" <<-'XML'
		<edges>
		    <edge id="ab" from="a" to="b" numLanes="2" speed="27.78"/>
		    <edge id="bc" from="b" to="c" numLanes="2" speed="27.78"/>
		    <edge id="cb" from="c" to="b" numLanes="2" speed="27.78"/>
		    <edge id="ba" from="b" to="a" numLanes="2" speed="27.78"/>
		</edges>
	XML
	cat >"$scenario/road.rou.xml" <<-'XML'
		<routes>
		    <route id="out" edges="ab bc"/>
		    <route id="back" edges="cb ba"/>
		    <flow id="out" route="out" begin="0" end="3600" vehsPerHour="900" departLane="best" departSpeed="max"/>
		    <flow id="back" route="back" begin="0" end="3600" vehsPerHour="600" departLane="best" departSpeed="max"/>
		</routes>
	XML
	demand=(--scale 1)
	;;
osm)
	scenario=$tmp/osm
	mkdir "$scenario"
	cp "$src/data/scenarios/town/town.osm" "$scenario/map.osm"
	demand=(--rate 1200) seed=5
	;;
*)
	fail "unknown scenario $name"
	;;
esac

# The content hash `davn validate` prints for FILE.
content_hash() {
	run "$davn" validate "$1"
	sed -n 's/^content_hash \([0-9a-f]\{64\}\)$/\1/p' "$log"
}

# The chain in folder $1, with the same relative names each time (the run's
# manifest records its command line).
chain() {
	mkdir "$1"
	cd "$1"
	run "$davn" traffic --scenario "$scenario" "${demand[@]}" --seed "$seed" --duration 60 --warmup "$warmup" \
		-o run --trace trace.h5
	run "$davn" replay trace.h5 -o dataset.h5
	cp "$log" replay.log
	run "$davn" release dataset.h5 --trace trace.h5 --run run -o bag --name "e2e-$name" --version 0.1.0 \
		--date 2026-12-16
	cd "$tmp"
}

chain "$tmp/a"
cd "$tmp/a"

# Ingest afterwards gives the trace --trace made, byte for byte (docs/TRAFFIC.md).
run "$davn" ingest run -o ingested.h5
cmp trace.h5 ingested.h5 >&2 || fail "davn ingest run differs from davn traffic --trace"

# Both files validate; their content hashes tie them together.
trace_hash=$(content_hash trace.h5)
dataset_hash=$(content_hash dataset.h5)
[[ -n $trace_hash && -n $dataset_hash ]] || fail "davn validate printed no content hash"
"$python" - "$trace_hash" <<-'PY' || fail "the dataset does not name its trace, or its policy is not the scenario's default"
	import sys, h5py
	ds = h5py.File("dataset.h5", "r")
	assert ds.attrs["trace_content_hash"] == sys.argv[1], ds.attrs["trace_content_hash"]
	scenario = h5py.File("trace.h5", "r").attrs["traffic_scenario_name"]
	# D31: the ring flies the report's ellipses, every other scenario hovers.
	want = "policy report" if scenario == "ring" else "policy hover"
	assert ds.attrs["trajectory_source"] == want, (scenario, ds.attrs["trajectory_source"])
PY

# The score: a row, and in the JSON the UAVs that served no vehicle, which
# must be those the dataset's served counts say; over a road other than the
# ring's, the default hover points (D31) all serve.
run "$davn" score dataset.h5
grep -q "^dataset.h5 " "$log" || { cat "$log" >&2; fail "davn score printed no row for the dataset"; }
run "$davn" score dataset.h5 --json
cp "$log" score.json
"$python" - "$hover" <<-'PY' || fail "the score's idle UAVs"
	import json, sys, h5py, numpy as np
	score = json.load(open("score.json"))["scores"][0]
	with h5py.File("dataset.h5", "r") as f:
	    features = [n.decode() if isinstance(n, bytes) else n for n in f["observations"].attrs["features"]]
	    served = f["observations"][:, :, features.index("vehicles")]
	    uavs = f["uav"][...]
	idle = [int(u) for u, s in zip(uavs, served.max(axis=0)) if s == 0]
	assert score["idle_uavs"] == idle, (score["idle_uavs"], idle)
	assert 0 < score["coverage"] <= 1, score["coverage"]
	if sys.argv[1] == "1":
	    assert idle == [], f"UAVs {idle} served no vehicle"
	print("idle UAVs", idle, "coverage", score["coverage"])
PY
if [[ $hover == 1 ]] && grep -q "served no vehicle" replay.log; then
	cat replay.log >&2
	fail "the replay warns of idle UAVs"
fi

# The plot writes its two figures (PNG files).
run env MPLBACKEND=Agg "$python" "$src/examples/plot_dataset.py" dataset.h5 --trace trace.h5 --out plot
for f in plot-scenario.png plot-features.png; do
	[[ $(head -c 8 "$f" | od -An -tx1 | tr -d ' \n') == 89504e470d0a1a0a ]] || fail "plot_dataset.py did not write $f"
done

# The independent recomputation (recompute.py's header), of the dataset and
# of one with --per-vehicle, whose rows it checks too.
recompute=("$src/tests/scenarios/recompute.py")
[[ $hover == 1 ]] && recompute+=(--expect-hover-kmeans --every-uav-serves)
run "$python" "${recompute[0]}" trace.h5 dataset.h5 "${recompute[@]:1}"
cat "$log"
run "$davn" replay trace.h5 --per-vehicle -o per-vehicle.h5
run "$python" "${recompute[0]}" trace.h5 per-vehicle.h5 "${recompute[@]:1}"
grep -q "^ok       per_vehicle/serving_uav" "$log" || { cat "$log" >&2; fail "no per-vehicle check ran"; }

# The release verifies, SUMO rerun from its stored scenario: every line ok,
# the same trace and dataset content hashes.
run "$davn" verify bag --regenerate=scratch
! grep -Eq "^(MISMATCH|MISSING|EXTRA)" "$log" || { cat "$log" >&2; fail "davn verify found differences"; }
grep -Eq "^ok +data/traces/[^ ]*: regenerated from scratch \(SUMO, ingest\): the same content hash ${trace_hash:0:16}$" "$log" ||
	{ cat "$log" >&2; fail "verify did not regenerate the trace to its content hash"; }
grep -Eq "^ok +data/datasets/[^ ]*: regenerated from scratch: the same content hash ${dataset_hash:0:16}$" "$log" ||
	{ cat "$log" >&2; fail "verify did not regenerate the dataset to its content hash"; }

# The whole chain again: the same bytes (SUMO's clock is frozen, and the
# command lines are the same).
chain "$tmp/b"
for f in run trace.h5 dataset.h5 bag; do
	diff -r "$tmp/a/$f" "$tmp/b/$f" >&2 || fail "a second chain gave another $f"
done
echo "ok: $name"
