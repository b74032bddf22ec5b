#!/bin/bash
# test_refusals.sh IDLC PLUGIN DIR: every DIR/*.idl, whose first line reads
# "// refused: LINE: REASON", must make the upwash idlc plugin fail with
# "FILE:LINE: REASON" on stderr (and write nothing).
set -uo pipefail
idlc="$1"; plugin="$2"; dir="$3"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
passed=0; failed=0
for idl in "$dir"/*.idl; do
  name="$(basename "$idl")"
  expected="$(sed -n '1s|^// refused: ||p' "$idl")"
  if [ -z "$expected" ]; then echo "FAIL: $name has no '// refused:' line"; failed=$((failed + 1)); continue; fi
  out="$tmp/${name%.idl}"; mkdir -p "$out"
  (cd "$dir" && "$idlc" -l "$plugin" -o "$out" "$name") > "$out.stdout" 2> "$out.stderr"; rc=$?
  if [ "$rc" -eq 0 ]; then
    echo "FAIL: $name was accepted"; failed=$((failed + 1))
  elif ! grep -qF "$name:$expected" "$out.stderr"; then
    echo "FAIL: $name: expected '$name:$expected' on stderr, got:"; cat "$out.stderr"; failed=$((failed + 1))
  elif [ -n "$(ls -A "$out")" ]; then
    echo "FAIL: $name: files written although refused"; failed=$((failed + 1))
  else
    passed=$((passed + 1))
  fi
done
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ] && [ "$passed" -gt 0 ]
