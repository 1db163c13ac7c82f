# SPDX-License-Identifier: MIT
# Sourced by benchmarks: the report's hour at 75 veh/km (300 vehicles, 9000
# steps, 2.7 M records), made once per build folder and kept in
# BUILD/bench-data so each benchmark measures only its own stage.
#   hour_run BUILD   -> prints the run folder
#   hour_trace BUILD -> prints the trace file
hour_run() {
  local build=$1 dir="$1/bench-data/run-75-1"
  # Made again when an older davn made it (another manifest format).
  if ! grep -q '"davn-traffic-run/3"' "$dir/manifest.json" 2>/dev/null; then
    mkdir -p "$build/bench-data"
    echo "bench: recording the hour of traffic once (SUMO, about a minute)" >&2
    "$build/davn" traffic --density 75 --seed 1 --force -o "$dir" 2>"$build/bench-data/traffic.log" >&2
  fi
  echo "$dir"
}

hour_trace() {
  local build=$1 trace="$1/bench-data/trace-75-1.h5" run
  run=$(hour_run "$build")
  # Made again by a newer davn: the layout may have changed.
  if [ ! -f "$trace" ] || [ "$build/davn" -nt "$trace" ]; then
    "$build/davn" ingest "$run" -o "$trace" --force 2>"$build/bench-data/ingest.log"
  fi
  echo "$trace"
}

# Plans SWEEP (one chain: the hour at 75 veh/km) into OUT and puts the
# stored run and trace where the plan wants them, so that a sweep of it
# runs only its replays.
#   seed_sweep BUILD SWEEP OUT
seed_sweep() {
  local build=$1 sweep=$2 out=$3 run trace jobs
  run=$(hour_run "$build")
  trace=$(hour_trace "$build")
  "$build/davn" sweep "$sweep" -o "$out" --plan >/dev/null
  jobs="$out/jobs.json"
  read -r run_out trace_out < <(/usr/bin/python3 -c "import json,sys; j=json.load(open(sys.argv[1]))['jobs']; print(j[0]['outputs'][0], j[1]['outputs'][0])" "$jobs")
  rm -rf "${out:?}/$run_out"
  cp -r "$run" "$out/$run_out"
  cp "$trace" "$out/$trace_out"
}
