#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
#
# Writers that meet in one store (docs/JOBS.md): four sweeps with
# overlapping grids started at once (-j 2 each) and a fifth plan run by
# Snakemake on the same store; then the four again, on a fresh store, with
# one of them killed at a seeded random moment, three times over. Every
# output must exist once and equal what the five sweeps make one after
# another, byte for byte, each run's SUMO must have run once (a wrapper
# counts them), and nothing
# may be left under a temporary name.
#
#   concurrent.sh MODE DAVN SOURCE_DIR      MODE: together | killed
set -euo pipefail

mode=$1 davn=$2 src=$3
tmp=$(mktemp -d /tmp/davn-store.XXXXXX)
trap 'kill -9 -- $(jobs -p | sed "s/^/-/") 2>/dev/null || true; rm -rf "$tmp"' EXIT
fail() {
	echo "FAIL: $*" >&2
	exit 1
}
cd "$tmp"

# Every SUMO run is counted by a wrapper that davn runs (DAVN_SUMO); the
# reference runs it too, so the runs' manifests name the same program.
mkdir bin
cat >bin/sumo <<SH
#!/bin/sh
case "\$*" in *--version*) ;; *) echo run >>"$tmp/sumo-runs" ;; esac
exec /usr/bin/sumo "\$@"
SH
chmod +x bin/sumo
export DAVN_SUMO=$tmp/bin/sumo
sumo_runs() { wc -l <"$tmp/sumo-runs" 2>/dev/null || echo 0; }

# Five sweeps of 40 s runs over densities 10, 20, 30, two ranges.
sweep() {  # NAME DENSITIES RANGES STORE
	cat >"$1.toml" <<-TOML
		name = "$1"
		store = "$4"
		[traffic]
		densities = $2
		seeds = [1]
		duration = 40
		[replay]
		config = "$src/data/configs/report.toml"
		[replay.grid]
		"uav.range_m" = $3
	TOML
}
make_sweeps() {  # STORE
	sweep a "[10, 20]" "[300, 400]" "$1"
	sweep b "[20, 30]" "[300]" "$1"
	sweep c "[10, 30]" "[400]" "$1"
	sweep d "[10, 20, 30]" "[400]" "$1"
	sweep e "[10, 30]" "[300, 400]" "$1"
}

# The reference: one sweep after another, in a folder of its own laid out
# as the others (runs record their command lines, store paths included).
mkdir ref && cd ref
make_sweeps store
for s in a b c d e; do "$davn" sweep $s.toml -o $s -j 2 -q >/dev/null 2>&1 || fail "sweep $s alone failed"; done
cd "$tmp"
[[ $(sumo_runs) == 3 ]] || fail "the sequential sweeps ran SUMO $(sumo_runs) times, not 3"
rm sumo-runs

same_store() {  # STORE
	diff -r ref/store "$1" >&2 || fail "store $1 differs from the sequential one"
	local left
	left=$(find "$1" -name '.*.tmp-*' -o -name '.*.lock')
	[[ -z $left ]] || fail "left in $1: $left"
}

case $mode in
together)
	make_sweeps store
	"$davn" sweep e.toml --plan -o e >/dev/null
	pids=()
	for s in a b c d; do
		"$davn" sweep $s.toml -o $s -j 2 -q >$s.log 2>&1 &
		pids+=($!)
	done
	timeout 600 snakemake -s "$src/workflow/Snakefile" -d e -j 2 -q >e.log 2>&1 &
	pids+=($!)
	for i in 0 1 2 3 4; do
		status=0
		wait "${pids[$i]}" || status=$?
		[[ $status == 0 ]] || { cat ./*.log >&2; fail "writer $i exited $status"; }
	done
	for s in a b c d; do
		tail -n 1 $s.log | grep -q "$s/index.json" || { cat $s.log >&2; fail "sweep $s ended without its index"; }
		# Its summary counts each of its jobs once.
		jobs=$(sed -n "s/^sweep $s: \([0-9]*\) jobs, .*/\1/p" $s.log)
		read -r ran reused < <(sed -n "s/^sweep $s: \([0-9]*\) ran, \([0-9]*\) reused, 0 failed, 0 skipped$/\1 \2/p" $s.log)
		[[ -n $ran && $((ran + reused)) == "$jobs" ]] || { cat $s.log >&2; fail "sweep $s's summary does not count its $jobs jobs"; }
	done
	same_store store
	# Three (density, seed) runs in all five grids: SUMO ran once for each.
	[[ $(sumo_runs) == 3 ]] || fail "SUMO ran $(sumo_runs) times for 3 runs"
	;;
killed)
	make_sweeps store
	RANDOM=20261218
	for round in 1 2 3; do
		rm -rf a b c d
		pids=()
		for s in a b c d; do
			setsid "$davn" sweep $s.toml -o $s -j 2 -q >$s.log 2>&1 &
			pids+=($!)
		done
		victim=$((RANDOM % 4))
		# Once a writer works in the store, then a little later, at random.
		for _ in $(seq 400); do
			[[ -n $(find store -name '.*.tmp-*' 2>/dev/null | head -1) ]] && break
			sleep 0.01
		done
		sleep "0.$((RANDOM % 10))"
		kill -9 -- "-${pids[$victim]}" 2>/dev/null || true
		for i in 0 1 2 3; do
			status=0
			wait "${pids[$i]}" || status=$?
			if [[ $i != "$victim" && $status != 0 ]]; then cat ./*.log >&2; fail "round $round: sweep $i exited $status"; fi
			if [[ $i == "$victim" && $status != 137 ]]; then echo "round $round: the victim had ended (exit $status) when killed" >&2; fi
		done
		killed=$(echo a b c d | cut -d' ' -f$((victim + 1)))
		"$davn" sweep $killed.toml -o $killed -j 2 -q >again.log 2>&1 || { cat again.log >&2; fail "rerunning $killed failed"; }
		# Until every writer's children are gone (SUMO goes with its davn).
		for _ in $(seq 100); do pgrep -f "$tmp" >/dev/null || break; sleep 0.1; done
		"$davn" sweep $killed.toml -o $killed --status >status.log 2>&1 || true
		same_store store
		rm -rf store
	done
	;;
*)
	fail "unknown mode $mode"
	;;
esac
echo "ok: $mode"
