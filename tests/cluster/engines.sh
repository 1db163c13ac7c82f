#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
#
# A small sweep run by real engines, each compared file by file with what
# `davn sweep` makes: Snakemake here (snakemake-local), Snakemake on a real
# single-node Slurm started by this test (slurm-snakemake), and the Slurm
# job-array scripts (slurm-array).
#
#   engines.sh MODE DAVN SOURCE_DIR
set -euo pipefail

mode=$1 davn=$2 src=$3
tmp=$(mktemp -d /tmp/davn-engines.XXXXXX)
cluster=""
cleanup() {
	if [[ -n $cluster ]]; then "$src/tests/cluster/slurm-cluster.sh" stop "$cluster" || true; fi
	rm -rf "$tmp"
}
trap cleanup EXIT
fail() {
	echo "FAIL: $*" >&2
	exit 1
}

# Two (density, seed) chains of 20 s, two replays each: eight jobs.
cat >"$tmp/s.toml" <<TOML
name = "engines"
[traffic]
densities = [10, 20]
seeds = [3]
duration = 20
[replay]
config = "$src/data/configs/report.toml"
[replay.grid]
"channel.interference" = ["all", "none"]
TOML
cd "$tmp"
if [[ $mode != benchmark-snakemake ]]; then "$davn" sweep s.toml -o ref -j 2 -q >/dev/null; fi

# Every file but the engines' own logs and state: the same bytes.
same_as_ref() {
	diff -r -x logs -x .snakemake -x slurm ref "$1" >&2 || fail "$1 differs from davn sweep's output"
	[[ $(find "$1/datasets" -name '*.h5' | wc -l) == 4 ]] || fail "$1 has not 4 datasets"
	grep -q '"complete": true' "$1/index.json" || fail "$1/index.json is not complete"
}

start_cluster() {
	cluster="$tmp/cluster"
	"$src/tests/cluster/slurm-cluster.sh" start "$cluster" || fail "the Slurm cluster did not start"
	# shellcheck disable=SC1091
	source "$cluster/env.sh"
}

# Until the queue is empty, at most 300 s.
wait_queue() {
	local i
	for ((i = 0; i < 600; i++)); do
		[[ -z $(squeue -h -o %i) ]] && return 0
		sleep 0.5
	done
	squeue >&2
	fail "jobs still queued after 300 s"
}

case $mode in
snakemake-local)
	"$davn" sweep s.toml --plan -o smk >/dev/null
	snakemake -s "$src/workflow/Snakefile" -d smk -j 2 -q >smk.log 2>&1 || { cat smk.log >&2; fail "snakemake failed"; }
	same_as_ref smk
	# The traffic jobs made the traces as SUMO ran: no ingest job ran.
	[[ -z $(find smk/logs -name 'ingest-*') ]] || fail "snakemake ran ingest jobs: $(ls smk/logs)"
	# A second run has nothing to do.
	snakemake -s "$src/workflow/Snakefile" -d smk -j 2 -n >again.log 2>&1
	grep -q "Nothing to be done" again.log || { cat again.log >&2; fail "a second snakemake run had work"; }
	# A run stored without its trace is ingested, not run again.
	rm "$(find smk/traces -name '*.h5' | sort | head -1)"
	snakemake -s "$src/workflow/Snakefile" -d smk -j 2 >notrace.log 2>&1 || { cat notrace.log >&2; fail "snakemake failed to ingest"; }
	grep -Eq "^ingest +1( |$)" notrace.log || { cat notrace.log >&2; fail "snakemake did not ingest the run"; }
	! grep -Eq "^traffic[_0-9a-f]* +[0-9]" notrace.log || { cat notrace.log >&2; fail "snakemake ran traffic again"; }
	same_as_ref smk

	# Failed jobs leave their logs and no output; the rerun does only them.
	# One config is broken: both chains' replays with it fail.
	"$davn" sweep s.toml --plan -o broken >/dev/null
	config=$(find broken/configs -name '*.toml' | sort | head -1)
	cp "$config" good.toml
	echo 'uav.range_m = "far"' >>"$config"
	mapfile -t failing < <(/usr/bin/python3 -c '
import json, sys
for j in json.load(open("broken/jobs.json"))["jobs"]:
    if j["kind"] == "replay" and j["inputs"][1] == sys.argv[1]:
        print(j["outputs"][0], j["log"])' "${config#broken/}")
	[[ ${#failing[@]} == 2 ]] || fail "expected 2 replays of $config, found ${#failing[@]}"
	if snakemake -s "$src/workflow/Snakefile" -d broken -j 2 -q --keep-going >broken.log 2>&1; then
		fail "snakemake succeeded with a broken config"
	fi
	for f in "${failing[@]}"; do
		read -r output log <<<"$f"
		[[ ! -e broken/$output ]] || fail "the failed replay left $output"
		grep -q "uav.range_m" "broken/$log" || { cat "broken/$log" >&2; fail "the failed replay's log does not name the key"; }
	done
	[[ $(find broken/datasets -name '*.h5' | wc -l) == 2 ]] || fail "the other replays did not run"
	cp good.toml "$config"
	snakemake -s "$src/workflow/Snakefile" -d broken -j 2 >rerun.log 2>&1 || { cat rerun.log >&2; fail "the rerun failed"; }
	# Its job counts: the two replays and the index, no traffic or ingest.
	grep -Eq "^replay +2( |$)" rerun.log || { cat rerun.log >&2; fail "the rerun did not redo the 2 replays"; }
	! grep -Eq "^(traffic|ingest)[_0-9a-f]* +[0-9]" rerun.log || { cat rerun.log >&2; fail "the rerun redid traffic or ingest"; }
	same_as_ref broken
	;;
benchmark-snakemake)
	# A task of two test seeds at one density, 20 s: three chains, four baselines each.
	cat >"$tmp/task.toml" <<-TOML
		name = "engines"
		version = 1
		[traffic]
		densities = [10]
		duration = 20
		[split]
		train = [3]
		test = [4, 5]
	TOML
	"$davn" benchmark make task.toml -o ref -j 2 -q >/dev/null
	"$davn" benchmark make task.toml --plan -o smk >/dev/null
	[[ -f smk/task.json && -f smk/jobs.json ]] || fail "benchmark make --plan wrote no task.json or jobs.json"
	snakemake -s "$src/workflow/Snakefile" -d smk -j 2 -q >smk.log 2>&1 || { cat smk.log >&2; fail "snakemake failed"; }
	diff -r -x logs -x .snakemake ref smk >&2 || fail "the benchmark under snakemake differs from davn benchmark make's"
	[[ $(find smk/datasets -name '*.h5' | wc -l) == 12 ]] || fail "smk has not 12 datasets"
	"$davn" benchmark score ref --json >ref.json
	"$davn" benchmark score smk --json >smk.json
	cmp ref.json smk.json || fail "the boards differ"
	grep -q '"name": "hover"' smk.json || fail "the board has no hover baseline"
	;;
slurm-snakemake)
	start_cluster
	"$davn" sweep s.toml --plan -o smk >/dev/null
	timeout 600 snakemake -s "$src/workflow/Snakefile" -d smk --profile "$src/workflow/profiles/slurm" >smk.log 2>&1 ||
		{ cat smk.log >&2; tail -20 "$cluster"/log/*.log >&2; fail "snakemake --slurm failed"; }
	same_as_ref smk
	# One cluster job per (density, seed) chain, not one per job.
	groups=$(grep -c "has been submitted with SLURM jobid .*group_chain" smk.log || true)
	[[ $groups == 2 ]] || { cat smk.log >&2; fail "expected 2 group jobs on Slurm, saw $groups"; }
	submitted=$(grep -c "has been submitted with SLURM jobid" smk.log || true)
	[[ $submitted == 2 ]] || { cat smk.log >&2; fail "expected 2 Slurm jobs in all, saw $submitted"; }
	;;
slurm-array)
	start_cluster
	# One chain per array: two chunks, each a traffic and a replay array.
	"$davn" sweep s.toml --plan --slurm-array --max-array-size 1 -o arr >/dev/null
	sh arr/slurm/submit.sh >submit.log 2>&1 || { cat submit.log >&2; fail "submit.sh failed"; }
	[[ $(grep -c "^chunk" submit.log) == 2 ]] || { cat submit.log >&2; fail "expected 2 chunks"; }
	index=$(sed -n 's/^index //p' submit.log)
	wait_queue
	state=$(scontrol show job "$index" | sed -n 's/.*JobState=\([A-Z]*\).*/\1/p')
	[[ $state == COMPLETED ]] || { cat arr/logs/slurm-* >&2; fail "the index job ended $state"; }
	same_as_ref arr
	# A second submit does only what is missing: nothing, so no job log changes.
	stamp() { find arr/logs arr/datasets -type f ! -name 'slurm-*' -printf '%p %T@\n' | sort; }
	stamp >before.txt
	sh arr/slurm/submit.sh >submit2.log 2>&1 || { cat submit2.log >&2; fail "the second submit.sh failed"; }
	wait_queue
	stamp >after.txt
	diff before.txt after.txt >&2 || fail "the second submit ran jobs again"
	same_as_ref arr
	;;
*)
	fail "unknown mode $mode"
	;;
esac
echo "ok: $mode"
