#!/bin/sh
# SPDX-License-Identifier: MIT
# The baseline boards of docs/BENCHMARK.md, from a clone:
#
#     examples/benchmark_boards.sh [BUILD_DIR]      (default build/release)
#
# Makes each shipped task (data/benchmarks/ring.toml, highway.toml) under
# out/benchmarks/TASK (whatever is stored is reused), scores its baselines
# and writes each board into docs/BENCHMARK.md between its markers
# (<!-- board TASK --> ... <!-- /board -->).
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build/release}
davn="$build/davn"
cd "$here"
for task in ring highway; do
  "$davn" benchmark make "data/benchmarks/$task.toml" -o "out/benchmarks/$task" -j "$(nproc)" -q >/dev/null
  "$davn" benchmark score "out/benchmarks/$task" >"out/benchmarks/$task.md"
  /usr/bin/python3 - "$task" "out/benchmarks/$task.md" docs/BENCHMARK.md <<'PY'
import re, sys
task, board, doc = sys.argv[1:]
text = open(doc).read()
begin, end = f"<!-- board {task} -->\n", "<!-- /board -->"
at = text.index(begin) + len(begin)
text = text[:at] + open(board).read() + text[text.index(end, at):]
open(doc + ".tmp", "w").write(text)
PY
  mv docs/BENCHMARK.md.tmp docs/BENCHMARK.md
  echo "docs/BENCHMARK.md: the $task board" >&2
done
