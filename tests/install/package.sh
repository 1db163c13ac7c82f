#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The Debian package `make package` builds: its Depends name the runtime
# packages; it holds davn and its data under /usr, and the Python package
# with its native module and dist-info. Unpacked, the package opens a
# dataset its davn makes of the run RUN_DIR through xarray (check_python.py).
#   DAVN_VERSION=X.Y.Z package.sh BUILD_DIR RUN_DIR
set -euo pipefail
build=$1 run=$2
here=$(cd "$(dirname "$0")" && pwd)
: "${DAVN_VERSION:?must be the version of davn (ctest sets it)}"
tmp=$(mktemp -d /tmp/davn-package.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

cpack --config "$build/CPackConfig.cmake" -G DEB -B "$tmp" >"$tmp/cpack.log" 2>&1 || { cat "$tmp/cpack.log" >&2; fail "cpack failed"; }
deb=$(ls "$tmp"/*.deb 2>/dev/null | head -1)
[[ -n $deb ]] || { cat "$tmp/cpack.log" >&2; fail "cpack made no .deb"; }
depends=$(dpkg-deb -f "$deb" Depends)
for p in sumo libfaketime libhdf5 libssl3 libfmt9 libstdc++6; do
  [[ $depends == *"$p"* ]] || fail "Depends lacks $p: $depends"
done
contents=$(dpkg-deb -c "$deb")
site=usr/lib/$(/usr/bin/python3 -c 'import sys; print(f"python{sys.version_info[0]}.{sys.version_info[1]}")')/dist-packages
for f in ./usr/bin/davn ./usr/share/davn/scenarios/ring/ring.edg.xml ./usr/share/davn/configs/report.toml \
         ./usr/share/davn/workflow/Snakefile ./usr/share/doc/davn/README.md ./usr/share/doc/davn/docs/PYTHON.md \
         "./$site/davn/__init__.py" "./$site/davn/xarray_backend.py" \
         "./$site/davn-$DAVN_VERSION.dist-info/METADATA" "./$site/davn-$DAVN_VERSION.dist-info/entry_points.txt"; do
  grep -q " $f\$" <<<"$contents" || fail "the package lacks $f"
done
grep -q " \./$site/davn/_davn\..*\.so\$" <<<"$contents" || fail "the package lacks the native module davn/_davn"
! grep -q "dist-packages/_davn" <<<"$contents" || fail "the package has a top-level _davn"
# Unpacked, its davn finds its data beside itself.
dpkg-deb -x "$deb" "$tmp/root"
"$tmp/root/usr/bin/davn" traffic --help >/dev/null || fail "the packaged davn does not run"
DAVN_DATA_DIR= "$tmp/root/usr/bin/davn" sweep "$tmp/root/usr/share/davn/configs/quick-sweep.toml" -o "$tmp/q" --plan \
  >/dev/null || fail "the packaged davn cannot plan the quick sweep with its own data"
# Its Python package, run from a folder of its own, over a dataset and
# trace its davn makes (no SUMO: ingest and replay of a recorded run).
grep -qx "davn = davn.xarray_backend:DavnBackendEntrypoint" "$tmp/root/$site/davn-$DAVN_VERSION.dist-info/entry_points.txt" \
  || fail "the package's dist-info has no entry point for xarray's engine davn"
mkdir "$tmp/elsewhere" && cd "$tmp/elsewhere"
DAVN_DATA_DIR= "$tmp/root/usr/bin/davn" ingest "$run" -o trace.h5 >"$tmp/log" 2>&1 \
  && DAVN_DATA_DIR= "$tmp/root/usr/bin/davn" replay trace.h5 -o dataset.h5 -q >>"$tmp/log" 2>&1 \
  || { cat "$tmp/log" >&2; fail "the packaged davn cannot make a dataset of $run"; }
# DAVN_PYTHON_PRELOAD: the sanitizer runtimes of a sanitizer build (tests/CMakeLists.txt).
PYTHONPATH=$tmp/root/$site LD_PRELOAD=${DAVN_PYTHON_PRELOAD:-} ASAN_OPTIONS=detect_leaks=0 \
  /usr/bin/python3 "$here/check_python.py" "$tmp/root/$site" "$DAVN_VERSION" dataset.h5 trace.h5 >"$tmp/log" 2>&1 \
  || { cat "$tmp/log" >&2; fail "the packaged Python package does not work"; }
echo "ok: $(basename "$deb"): Depends: $depends"
