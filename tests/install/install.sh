#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# davn installed into a temporary prefix runs from any folder without the
# source tree, makes the same bytes as the build tree's davn, and
# names DAVN_DATA_DIR when it cannot find its data; its Python package
# imports and opens its datasets through xarray (check_python.py).
# Usage: DAVN_VERSION=X.Y.Z install.sh CMAKE BUILD_DIR BUILD_DAVN
set -euo pipefail

if [[ $# -ne 3 ]]; then
    echo "usage: install.sh CMAKE BUILD_DIR BUILD_DAVN" >&2
    exit 2
fi
cmake=$1 build=$2 build_davn=$3

here=$(cd "$(dirname "$0")" && pwd)
: "${DAVN_VERSION:?must be the version of davn (ctest sets it)}"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/davn-install-XXXXXX")
trap 'rm -rf "$tmp"' EXIT
unset DAVN_DATA_DIR

fail() {
    echo "FAIL: $*" >&2
    exit 1
}

# Runs a command, its output kept in $tmp/log; the log is shown when it fails.
run() {
    local status=0
    "$@" >"$tmp/log" 2>&1 || status=$?
    [[ $status -eq 0 ]] || { cat "$tmp/log" >&2; fail "exit $status: $*"; }
}

prefix=$tmp/prefix
run "$cmake" --install "$build" --prefix "$prefix"
for f in bin/davn share/davn/scenarios/ring/ring.nod.xml share/davn/scenarios/ring/ring.edg.xml \
         share/davn/scenarios/ring/vtypes.add.xml share/davn/configs/report.toml \
         share/davn/schemas/dataset-v1.json share/davn/schemas/dataset-v2.json share/davn/schemas/trace-v1.json \
         share/davn/schemas/trace-v2.json share/davn/benchmarks/ring.toml share/davn/benchmarks/ring-quick.toml \
         share/davn/workflow/Snakefile share/davn/workflow/profiles/slurm/config.yaml \
         share/doc/davn/README.md share/doc/davn/docs/TRAFFIC.md; do
    [[ -f $prefix/$f ]] || fail "cmake --install left out $f"
done
[[ -x $prefix/bin/davn ]] || fail "the installed davn is not executable"
links=$(find "$prefix" -type l)
[[ -z $links ]] || fail "cmake --install made links instead of copies: $links"

# The same commands from two folders outside the source tree, each binary
# called as `davn` so the recorded command lines agree: the same bytes.
pipeline() {  # BIN_DIR DIR
    local bin=$1 dir=$2
    [[ $(PATH=$bin:$PATH command -v davn) == "$bin/davn" ]] || fail "davn on PATH is not $bin/davn"
    mkdir "$dir" && cd "$dir"
    PATH=$bin:$PATH run davn traffic --density 10 --seed 3 --duration 20 -o run
    PATH=$bin:$PATH run davn ingest run -o trace.h5
    PATH=$bin:$PATH run davn replay trace.h5 --config "$prefix/share/davn/configs/report.toml" -o dataset.h5
    PATH=$bin:$PATH run davn validate dataset.h5
    cd "$tmp"
}
pipeline "$prefix/bin" "$tmp/installed"
# A shipped benchmark task by name, planned from outside the sources.
PATH=$prefix/bin:$PATH run davn benchmark make ring-quick --plan -o "$tmp/bench"
grep -q '"task": "ring-quick"' "$tmp/bench/task.json" || fail "benchmark make ring-quick wrote no task.json of it"
pipeline "$(dirname "$build_davn")" "$tmp/build"
for f in run/manifest.json run/fcd.xml.gz trace.h5 dataset.h5; do
    cmp "$tmp/build/$f" "$tmp/installed/$f" || fail "the installed davn made another $f than the build tree's"
done

# Expects exit 1 and a message naming DAVN_DATA_DIR from `davn traffic`.
work=$tmp/work
expect_data_error() {
    local davn=$1 status=0
    rm -rf "$work" && mkdir "$work" && cd "$work"
    "$davn" traffic --density 10 --seed 3 --duration 4 -o run >"$tmp/log" 2>&1 || status=$?
    cd "$tmp"
    [[ $status -eq 1 ]] || { cat "$tmp/log" >&2; fail "exit $status, not 1, with DAVN_DATA_DIR='${DAVN_DATA_DIR-}'"; }
    grep -q DAVN_DATA_DIR "$tmp/log" || { cat "$tmp/log" >&2; fail "the message does not name DAVN_DATA_DIR"; }
    [[ ! -e $work/run ]] || fail "a run was made without the data"
}

# The binary alone: neither $tmp/share/davn nor $tmp/alone/share/davn exists.
mkdir "$tmp/alone"
cp "$prefix/bin/davn" "$tmp/alone/davn"
[[ ! -e $tmp/share && ! -e $tmp/alone/share ]] || fail "data beside the copied binary"
expect_data_error "$tmp/alone/davn"
DAVN_DATA_DIR='' expect_data_error "$tmp/alone/davn"

DAVN_DATA_DIR=$prefix/share/davn pipeline "$tmp/alone" "$tmp/alone-run"
cmp "$tmp/installed/dataset.h5" "$tmp/alone-run/dataset.h5" \
    || fail "the copied binary with DAVN_DATA_DIR made another dataset"

# A variable that points at a folder without the scenario is refused.
mkdir "$tmp/empty"
DAVN_DATA_DIR=$tmp/empty expect_data_error "$prefix/bin/davn"
grep -q "cannot use DAVN_DATA_DIR '$tmp/empty'" "$tmp/log" || { cat "$tmp/log" >&2; fail "the message does not name the folder"; }
# The installed Python package, where Debian's python3 looks under PREFIX,
# with its native module inside it and its dist-info beside it: run from
# a folder of its own, xarray opens the installed davn's dataset through
# the engine "davn" and an environment episode runs (check_python.py).
pydir=$prefix/lib/$(/usr/bin/python3 -c 'import sys; print(f"python{sys.version_info[0]}.{sys.version_info[1]}")')/dist-packages
[[ -f $pydir/davn/__init__.py ]] || fail "cmake --install left out the Python package in $pydir"
compgen -G "$pydir/davn/_davn.*.so" >/dev/null || fail "cmake --install left out the native module davn/_davn in $pydir"
! compgen -G "$pydir/_davn*" >/dev/null || fail "cmake --install put a top-level _davn in $pydir"
for f in METADATA entry_points.txt; do
    [[ -f $pydir/davn-$DAVN_VERSION.dist-info/$f ]] || fail "cmake --install left out davn-$DAVN_VERSION.dist-info/$f"
done
mkdir "$tmp/elsewhere" && cd "$tmp/elsewhere"
# DAVN_PYTHON_PRELOAD: the sanitizer runtimes of a sanitizer build (tests/CMakeLists.txt).
PYTHONPATH=$pydir LD_PRELOAD=${DAVN_PYTHON_PRELOAD:-} ASAN_OPTIONS=detect_leaks=0 \
    run /usr/bin/python3 "$here/check_python.py" "$pydir" "$DAVN_VERSION" "$tmp/installed/dataset.h5" "$tmp/installed/trace.h5"
cd "$tmp"
echo "ok: the installed davn runs without the source tree, and so does its Python package"
