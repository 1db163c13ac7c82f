#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
#
# A real, throw-away, single-node Slurm cluster (munged + slurmctld + slurmd)
# for tests. Everything it creates lives in one directory; /etc/slurm,
# /etc/munge and any system munged/slurm daemons are left alone, so several
# clusters (different DIRs) can run side by side.
#
#   slurm-cluster.sh start DIR   DIR: an empty scratch directory (created if
#                                missing). Exits 0 only once a job has run.
#   source DIR/env.sh            then sbatch/srun/squeue/snakemake --slurm
#   slurm-cluster.sh stop DIR    cancels jobs, stops the daemons; keeps files.
#
# Needs root and the Debian 12 packages slurm-wlm (22.05) and munge.
# Optional environment: SLURM_CLUSTER_TIMEOUT (seconds for start, default 60),
# SLURM_CLUSTER_CPUS (CPUs of the node, default 2).
set -euo pipefail

prog=${0##*/}

usage() {
	echo "usage: $prog start|stop DIR" >&2
	exit 2
}

die() {
	echo "$prog: $*" >&2
	exit 1
}

# --- helpers -----------------------------------------------------------------

# Ports with any local socket (listening or not) on this machine, IPv4 and 6.
used_ports() {
	local f sl local_addr rest
	for f in /proc/net/tcp /proc/net/tcp6; do
		[[ -r $f ]] || continue
		while read -r sl local_addr rest; do
			[[ $sl == sl ]] && continue
			echo $((16#${local_addr##*:}))
		done <"$f"
	done
}

# A TCP port that nothing uses now. Chosen below the kernel's ephemeral range
# (32768+) so outgoing connections cannot grab it before the daemon binds it.
free_port() {
	local used p i
	used=" $(used_ports | tr '\n' ' ') $* "
	for ((i = 0; i < 200; i++)); do
		p=$((10000 + RANDOM % 22000))
		[[ $used == *" $p "* ]] && continue
		# Nothing answers on it either (covers sockets hidden from /proc).
		if ! (exec 3<>"/dev/tcp/127.0.0.1/$p") 2>/dev/null; then
			echo "$p"
			return 0
		fi
	done
	die "no free TCP port found"
}

# pid from a pid file, only if that process is alive and was started for DIR
# (its command line names DIR), so a recycled pid is never signalled.
daemon_pid() {
	local pidfile=$1 pid
	[[ -r $pidfile ]] || return 1
	read -r pid <"$pidfile" || return 1
	[[ $pid =~ ^[0-9]+$ ]] || return 1
	[[ -r /proc/$pid/cmdline ]] || return 1
	tr '\0' ' ' <"/proc/$pid/cmdline" | grep -qF -- "$DIR/" || return 1
	echo "$pid"
}

# A zombie counts as gone: our daemons are reparented to whatever init this
# machine has, which may reap them late.
alive() {
	local stat
	stat=$(cat "/proc/$1/stat" 2>/dev/null) || return 1
	stat=${stat##*) }
	[[ ${stat%% *} != Z ]]
}

# SIGTERM, wait up to $2 seconds, then SIGKILL.
stop_pid() {
	local pid=$1 wait_s=$2 i
	kill -TERM "$pid" 2>/dev/null || return 0
	for ((i = 0; i < wait_s * 10; i++)); do
		alive "$pid" || return 0
		sleep 0.1
	done
	kill -KILL "$pid" 2>/dev/null || true
}

# This cluster's slurmstepd processes (they keep DIR/log/slurmd.log open;
# their environment is scrubbed, so that is the reliable mark), each
# followed by all of its descendants.
stepd_trees() {
	local d pid stat ppid queue=() out=()
	declare -A children=()
	for d in /proc/[0-9]*; do
		stat=$(cat "$d/stat" 2>/dev/null) || continue
		stat=${stat##*) } # the fields after "(comm) ": state ppid ...
		ppid=${stat#* }
		ppid=${ppid%% *}
		children[$ppid]+=" ${d#/proc/}"
	done
	for d in /proc/[0-9]*; do
		[[ $(cat "$d/comm" 2>/dev/null) == slurmstepd ]] || continue
		[[ $(readlink "$d"/fd/* 2>/dev/null) == *"$DIR/log/slurmd.log"* ]] || continue
		queue=("${d#/proc/}")
		while ((${#queue[@]})); do
			pid=${queue[0]}
			queue=("${queue[@]:1}")
			out+=("$pid")
			# shellcheck disable=SC2206 # a list of pids, split on purpose
			queue+=(${children[$pid]:-})
		done
	done
	echo "${out[@]}"
}

report_failure() {
	local name f
	echo "$prog: $*" >&2
	for name in munged slurmctld slurmd; do
		# The daemon's own log; its stdout/stderr only if that is empty
		# (a daemon that dies before opening its log says why there).
		for f in "$DIR/log/$name.log" "$DIR/log/$name.out"; do
			[[ -s $f ]] || continue
			echo "----- $name: last lines of $f -----" >&2
			tail -n 25 "$f" >&2
			break
		done
	done
}

# Undo a failed start: the daemons we launched, then whatever stop finds.
start_cleanup() {
	local pid
	for pid in $slurmd_pid $ctld_pid; do
		stop_pid "$pid" 5
	done
	stop >/dev/null 2>&1 || true
}

# --- start ---------------------------------------------------------------------

start() {
	local timeout=${SLURM_CLUSTER_TIMEOUT:-60}
	local cpus=${SLURM_CLUSTER_CPUS:-2}
	local deadline=$((SECONDS + timeout))
	local cmd node mem_kb mem_mb ctld_port slurmd_port state

	[[ $(id -u) == 0 ]] || die "must run as root (slurmd launches jobs as root)"
	for cmd in munged mungekey munge unmunge slurmctld slurmd sinfo scontrol srun; do
		command -v "$cmd" >/dev/null || die "$cmd not found (apt-get install slurm-wlm munge)"
	done
	# munged's socket path must fit in sockaddr_un (108 bytes).
	((${#DIR} < 90)) || die "DIR path too long for a unix socket: $DIR"
	if daemon_pid "$DIR/run/slurmctld.pid" >/dev/null ||
		daemon_pid "$DIR/run/slurmd.pid" >/dev/null ||
		daemon_pid "$DIR/run/munged.pid" >/dev/null; then
		die "a cluster is already running in $DIR (run: $prog stop $DIR)"
	fi

	mkdir -p "$DIR"/{log,run,state,spool,munge}
	# Every daemon must be gone again if start does not finish successfully,
	# including one that hung before writing its pid file.
	ctld_pid='' slurmd_pid=''
	trap 'rc=$?; if ((rc != 0)); then start_cleanup; fi' EXIT

	# --- munge: private key and daemon with its own socket -------------------
	local sock=$DIR/munge/munge.socket
	rm -f "$DIR/munge/munge.key"
	mungekey --create --keyfile="$DIR/munge/munge.key" >/dev/null 2>&1 ||
		dd if=/dev/urandom of="$DIR/munge/munge.key" bs=1024 count=1 status=none
	chmod 0400 "$DIR/munge/munge.key"
	# --force: munged refuses a socket whose parent dirs are not o+x (mktemp -d
	# gives 0700); only root talks to this socket, so that check is moot here.
	if ! munged --force --socket="$sock" --key-file="$DIR/munge/munge.key" \
		--pid-file="$DIR/run/munged.pid" --log-file="$DIR/log/munged.log" \
		--seed-file="$DIR/munge/munged.seed" </dev/null >>"$DIR/log/munged.out" 2>&1; then
		report_failure "munged failed to start"
		exit 1
	fi
	# munged only returns once its socket is up; prove a credential round trip.
	if ! munge -n -S "$sock" 2>/dev/null | unmunge -S "$sock" >/dev/null 2>&1; then
		report_failure "munged does not answer on $sock"
		exit 1
	fi

	# --- slurm.conf -----------------------------------------------------------
	node=$(hostname -s)
	mem_kb=$(awk '/^MemTotal:/ {print $2}' /proc/meminfo)
	mem_mb=$((mem_kb * 9 / 10 / 1024))
	ctld_port=$(free_port)
	slurmd_port=$(free_port "$ctld_port")

	cat >"$DIR/slurm.conf" <<EOF
# Generated by $prog for a test cluster in $DIR.
ClusterName=davntest
# slurmctld only starts where its short hostname matches; the address in
# parentheses avoids any DNS lookup.
SlurmctldHost=$node(127.0.0.1)
# Random free ports so this cluster never clashes with another one or with a
# system Slurm on the default 6817/6818.
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
# Authentication and job credentials both through our private munged.
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$sock
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$DIR/state
SlurmdSpoolDir=$DIR/spool
SlurmctldPidFile=$DIR/run/slurmctld.pid
SlurmdPidFile=$DIR/run/slurmd.pid
SlurmctldLogFile=$DIR/log/slurmctld.log
SlurmdLogFile=$DIR/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
# Keep the system's /etc/slurm/plugstack.conf (SPANK plugins) out of it.
PlugStackConfig=$DIR/plugstack.conf
MailProg=/bin/true
# No cgroups: works in containers/VMs without a delegated cgroup tree.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
MpiDefault=none
SwitchType=switch/none
# No slurmdbd: sacct exits 1 ("accounting storage is disabled"), and
# snakemake 7.21 --slurm then polls 'scontrol show jobid -dd' instead, which
# needs nothing more. jobcomp/filetxt keeps a line per finished job in
# DIR/log/jobcomp.txt for debugging ('sacct -c' reads it, arrays aside).
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$DIR/log/jobcomp.txt
# Finished jobs stay visible to scontrol for an hour (default 300 s), so that
# fallback still sees COMPLETED/FAILED, not "Invalid job id", when polls lag.
MinJobAge=3600
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MaxArraySize=1001
# A node that was down comes back by itself when slurmd registers again.
ReturnToService=2
# Trust the CPUs/RealMemory below instead of draining the node when the
# hardware differs (e.g. CPUs=2 on a one-core runner).
SlurmdParameters=config_overrides
# Short kill grace so scancel and stop are quick.
KillWait=5
# Full scheduling pass every second (default 60 s): a job whose dependency
# (afterok, aftercorr) was just satisfied then starts within ~1 s; without
# it, 3-5 s per dependency level were measured here.
SchedulerParameters=sched_interval=1
NodeName=$node NodeHostname=$node NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=debug Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
	: >"$DIR/plugstack.conf"

	{
		printf '# Source this to use the test cluster in %q.\n' "$DIR"
		printf 'export SLURM_CONF=%q\n' "$DIR/slurm.conf"
		printf 'export SLURM_CLUSTER_DIR=%q\n' "$DIR"
		echo '# snakemake 7.21 --slurm reads os.environ["USER"] (KeyError if unset).'
		# shellcheck disable=SC2016 # expanded when env.sh is sourced
		echo 'export USER="${USER:-$(id -un)}"'
	} >"$DIR/env.sh"
	export SLURM_CONF=$DIR/slurm.conf

	# --- slurm daemons ----------------------------------------------------------
	# -D: stay in the foreground so "$!" is the daemon; setsid and redirections
	# detach them from the caller's terminal, signals and output pipes.
	setsid slurmctld -D -f "$DIR/slurm.conf" \
		</dev/null >>"$DIR/log/slurmctld.out" 2>&1 &
	ctld_pid=$!
	until timeout 5 scontrol ping 2>/dev/null | grep -q 'is UP'; do
		alive "$ctld_pid" || { report_failure "slurmctld exited during start"; exit 1; }
		((SECONDS < deadline)) || { report_failure "slurmctld did not answer within ${timeout}s"; exit 1; }
		sleep 0.2
	done

	setsid slurmd -D -f "$DIR/slurm.conf" -N "$node" \
		</dev/null >>"$DIR/log/slurmd.out" 2>&1 &
	slurmd_pid=$!
	while :; do
		state=$(timeout 5 sinfo -h -N -n "$node" -o %t 2>/dev/null || true)
		[[ $state == idle ]] && break
		alive "$slurmd_pid" || { report_failure "slurmd exited during start"; exit 1; }
		alive "$ctld_pid" || { report_failure "slurmctld exited during start"; exit 1; }
		((SECONDS < deadline)) || { report_failure "node $node not idle within ${timeout}s (state: ${state:-none}); slurmd not registered?"; exit 1; }
		sleep 0.2
	done

	# --- a real job step, end to end --------------------------------------------
	local left=$((deadline - SECONDS))
	((left > 5)) || left=5
	if ! timeout "$left" srun -N1 -n1 -t 1 -J slurm-cluster-check true </dev/null >"$DIR/log/srun-check.out" 2>&1; then
		report_failure "test job 'srun -N1 true' failed or timed out: $(tail -n 5 "$DIR/log/srun-check.out")"
		exit 1
	fi

	trap - EXIT
	echo "Slurm test cluster up in $DIR (node $node, slurmctld :$ctld_port, slurmd :$slurmd_port); source $DIR/env.sh"
}

# --- stop ----------------------------------------------------------------------

stop() {
	local name pid jobs
	[[ -d $DIR ]] || return 0
	export SLURM_CONF=$DIR/slurm.conf

	# Cancel what is still queued or running while slurmctld can still do it.
	if daemon_pid "$DIR/run/slurmctld.pid" >/dev/null && [[ -r $SLURM_CONF ]]; then
		jobs=$(timeout 5 squeue -h -o %A 2>/dev/null || true)
		if [[ -n $jobs ]]; then
			# shellcheck disable=SC2086 # one job id per word
			timeout 5 scancel $jobs 2>/dev/null || true
		fi
	fi

	# slurmd first (it reports its jobs gone), munged last (both need it).
	for name in slurmd slurmctld munged; do
		if pid=$(daemon_pid "$DIR/run/$name.pid"); then
			stop_pid "$pid" 10
		fi
	done

	# Job steps outlive slurmd by design; kill any that scancel did not end.
	for pid in $(stepd_trees); do
		kill -KILL "$pid" 2>/dev/null || true
	done
	return 0
}

# --- main ----------------------------------------------------------------------

(($# == 2)) || usage
case $2 in
/*) DIR=$2 ;;
*) DIR=$PWD/$2 ;;
esac
DIR=${DIR%/}

case $1 in
start)
	mkdir -p "$DIR"
	DIR=$(cd "$DIR" && pwd -P)
	start
	;;
stop)
	if [[ -d $DIR ]]; then DIR=$(cd "$DIR" && pwd -P); fi
	stop
	;;
*) usage ;;
esac
