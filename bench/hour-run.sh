# SPDX-License-Identifier: MIT
# Sourced by benchmarks: the report's hour at 75 veh/km (300 vehicles, 9000
# steps, 2.7 M records), made once per build folder and kept in
# BUILD/bench-data so each benchmark measures only its own stage.
#   hour_run BUILD   -> prints the run folder
#   hour_trace BUILD -> prints the trace file
hour_run() {
  local build=$1 dir="$1/bench-data/run-75-1"
  if [ ! -f "$dir/manifest.json" ]; then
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
