#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The Debian package `make package` builds: its Depends name the runtime
# packages, and it holds davn and its data under /usr.
#   package.sh BUILD_DIR
set -euo pipefail
build=$1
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
for f in ./usr/bin/davn ./usr/share/davn/scenarios/ring/ring.edg.xml ./usr/share/davn/configs/report.toml \
         ./usr/share/davn/workflow/Snakefile ./usr/share/doc/davn/README.md \
         "./usr/lib/$(/usr/bin/python3 -c 'import sys; print(f"python{sys.version_info[0]}.{sys.version_info[1]}")')/dist-packages/davn/__init__.py"; do
  grep -q " $f\$" <<<"$contents" || fail "the package lacks $f"
done
grep -q "dist-packages/_davn\..*\.so\$" <<<"$contents" || fail "the package lacks the native module _davn"
# Unpacked, its davn finds its data beside itself.
dpkg-deb -x "$deb" "$tmp/root"
"$tmp/root/usr/bin/davn" traffic --help >/dev/null || fail "the packaged davn does not run"
DAVN_DATA_DIR= "$tmp/root/usr/bin/davn" sweep "$tmp/root/usr/share/davn/configs/quick-sweep.toml" -o "$tmp/q" --plan \
  >/dev/null || fail "the packaged davn cannot plan the quick sweep with its own data"
echo "ok: $(basename "$deb"): Depends: $depends"
