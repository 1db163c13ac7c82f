#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
#
# Writers that meet in one store (docs/JOBS.md): four sweeps with
# overlapping grids started at once (-j 2 each) and a fifth plan run by
# Snakemake on the same store; then the four again, on a fresh store, with
# one of them killed at a seeded random moment, three times over. Every
# output must exist once and equal what the five sweeps make one after
# another, byte for byte, each run's SUMO must have run once, and nothing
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

# Five sweeps of 20 s runs over densities 10, 20, 30, two ranges.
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

same_store() {  # STORE
	diff -r ref/store "$1" >&2 || fail "store $1 differs from the sequential one"
	local left
	left=$(find "$1" -name '.*.tmp-*' -o -name '.*.lock')
	[[ -z $left ]] || fail "left in $1: $left"
}

# The traffic jobs that ran SUMO (their logs do not say another writer made the run), per run.
sumo_runs() {  # LOG_DIRS...
	local d f
	for d in "$@"; do
		for f in "$d"/logs/traffic-*.log; do
			[[ -e $f ]] || continue
			grep -q "another writer made it" "$f" || basename "$f"
		done
	done | sort | uniq -c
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
		wait "${pids[$i]}" || { cat ./*.log >&2; fail "writer $i exited $?"; }
	done
	for s in a b c d; do
		tail -n 1 $s.log | grep -q "$s/index.json" || { cat $s.log >&2; fail "sweep $s ended without its index"; }
		# Its summary counts each of its 2 x chains + replays once.
		grep -Eq "^sweep $s: [0-9]+ ran, [0-9]+ reused, 0 failed, 0 skipped$" $s.log || { cat $s.log >&2; fail "sweep $s's summary"; }
	done
	same_store store
	counts=$(sumo_runs a b c d e)
	[[ $(wc -l <<<"$counts") == 3 ]] || fail "not 3 runs made: $counts"
	! grep -vq '^ *1 ' <<<"$counts" || fail "a run was made more than once: $counts"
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
		sleep "$((RANDOM % 3)).$((RANDOM % 10))"
		kill -9 -- "-${pids[$victim]}" 2>/dev/null || true
		for i in 0 1 2 3; do
			status=0
			wait "${pids[$i]}" || status=$?
			if [[ $i != "$victim" && $status != 0 ]]; then cat ./*.log >&2; fail "round $round: sweep $i exited $status"; fi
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
