# SPDX-License-Identifier: MIT
# What the scenario scripts share, sourced by each: a temporary folder
# removed on exit, fail, run (a command whose output is shown only when it
# fails), and the Python modules a script needs.
#   . lib.sh TAG     (TAG names the temporary folder and the failures)

tag=$1
python=/usr/bin/python3
tmp=$(mktemp -d "${TMPDIR:-/tmp}/davn-$tag.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
log=$tmp/log

fail() {
	echo "FAIL ($tag): $*" >&2
	exit 1
}

run() {
	local status=0
	"$@" >"$log" 2>&1 || status=$?
	[[ $status -eq 0 ]] || { cat "$log" >&2; fail "exit $status: $*"; }
}

# needs_python MODULE...: Debian's python3 has them all, or the test fails.
needs_python() {
	local modules
	modules=$(IFS=,; echo "$*")
	"$python" -c "import $modules" 2>"$log" || { cat "$log" >&2; fail "$python lacks one of: $*"; }
}
