#!/usr/bin/env bash
# --version of every program: three lines on stdout, exit 0, nothing on stderr:
#   NAME VERSION / DDS vendor: VENDOR X.Y.Z / git revision: REV
# REV is "unknown" outside a git checkout, else a commit of the source tree's repository.
# usage: version_test.sh SOURCE_DIR PROJECT_VERSION VENDOR PROGRAM...
set -uo pipefail
src="$1"; version="$2"; vendor="$3"; shift 3
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
passed=0; failed=0
check() {  # check NAME COMMAND...: passes when COMMAND succeeds
  local name="$1"; shift
  if "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: $name"; fi
}
if git -C "$src" rev-parse --is-inside-work-tree > /dev/null 2>&1; then in_git=1; else in_git=0; fi
known_revision() {  # known_revision REV
  if [ "$in_git" -eq 1 ]; then [[ "$1" =~ ^[0-9a-f]{12}$ ]] && git -C "$src" cat-file -e "$1^{commit}"
  else [ "$1" = unknown ]; fi
}
[ "$vendor" = none ] && vendor_re='none' || vendor_re="$vendor [0-9]+\.[0-9]+\.[0-9]+"
check "at least one program" test $# -gt 0
for exe in "$@"; do
  name="$(basename "$exe")"
  "$exe" --version > "$tmp/out" 2> "$tmp/err"; rc=$?
  check "$name --version exits 0" test "$rc" -eq 0
  check "$name --version: nothing on stderr" test ! -s "$tmp/err"
  check "$name --version: three lines" test "$(wc -l < "$tmp/out")" -eq 3
  check "$name --version: name and version" test "$(sed -n 1p "$tmp/out")" = "$name $version"
  check "$name --version: DDS vendor" grep -Eqx "DDS vendor: $vendor_re" <(sed -n 2p "$tmp/out")
  rev="$(sed -n 3p "$tmp/out" | sed -n 's/^git revision: //p')"
  check "$name --version: git revision ($rev)" known_revision "$rev"
done
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
