#!/usr/bin/env bash
# `cmake --install` into a scratch prefix, then the installed programs run the paper scenario
# with the source and build trees hidden (lib.sh, run_installed). Runs inside tests/netns-run.
# usage: install_test.sh BUILD_DIR SOURCE_DIR VENDOR DOMAIN PROGRAM...
set -uo pipefail
main() {
  local build="$1" src="$2" vendor="$3" domain="$4"; shift 4
  source "$src/tests/install/lib.sh"
  tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
  local prefix="$tmp/prefix"
  cmake --install "$build" --prefix "$prefix" > "$tmp/install.log"
  check "cmake --install exits 0" test $? -eq 0
  mapfile -t expected < <(installed_files "$@" | tr ' ' '\n')
  check "installed: programs, scenarios, DDS profiles, plot scripts" has_files "$prefix" "${expected[@]}"
  check "installed: nothing but bin/ and share/upwash/" test -z "$(cd "$prefix" && find . -type f | grep -Ev '^\./(bin/upwash-[a-z]+|share/upwash/.*)$')"
  check "no installed file names the source or build tree" no_tree_paths "$prefix" "$src" "$build"
  cp "$src/tests/integration/compare_runs.py" "$tmp/"
  hide_trees "$build" "$src"
  run_installed "$prefix" "$vendor" "$domain" "$tmp" "$@"
  finish
}
main "$@"
