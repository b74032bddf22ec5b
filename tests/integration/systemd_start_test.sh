#!/usr/bin/env bash
# deploy/systemd/upwash-start: the common flags from the environment, --resume only on a restart
# within the same run (a mark in the unit's runtime directory), the journal folder per run id; and
# every unit template starts a program that exists with flags it lists.
# usage: systemd_start_test.sh BUILD_DIR SOURCE_DIR
set -uo pipefail
build="$1"; src="$2"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
passed=0; failed=0
check() { local name="$1"; shift; if "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: $name"; fi; }
mkdir -p "$tmp/bin" "$tmp/run"
printf '#!/bin/sh\necho "$*"\n' > "$tmp/bin/upwash-uav"; chmod +x "$tmp/bin/upwash-uav"
export UPWASH_SCENARIO=/etc/s.yaml UPWASH_DOMAIN=40 UPWASH_RUN_ID=aaaa UPWASH_STATE_ROOT="$tmp/state" \
  UPWASH_BIN="$tmp/bin" RUNTIME_DIRECTORY="$tmp/run"
start="$src/deploy/systemd/upwash-start"
first=$("$start" upwash-uav --id f1); again=$("$start" upwash-uav --id f1)
check "first start: no --resume" test "$first" = "--scenario /etc/s.yaml --domain 40 --run-id aaaa --state-dir $tmp/state/aaaa --id f1"
check "restart: --resume" test "$again" = "--scenario /etc/s.yaml --domain 40 --run-id aaaa --state-dir $tmp/state/aaaa --resume --id f1"
other=$(UPWASH_RUN_ID=bbbb "$start" upwash-uav --id f1)
check "a new run never resumes" bash -c "[[ '$other' != *--resume* && '$other' == *state/bbbb* ]]"
rm -rf "$tmp/run"/*
check "a stopped unit (runtime directory gone) starts afresh" bash -c "[[ \$('$start' upwash-uav --id f1) != *--resume* ]]"
check "no run id: refused" bash -c "! UPWASH_RUN_ID= '$start' upwash-uav --id f1 2>/dev/null"
# A Cyclone DDS program (its --version says so) needs a configuration without multicast locators.
# shellcheck disable=SC2016  # the fake program's own $1 and $*
printf '#!/bin/sh\n[ "$1" = --version ] && echo "DDS vendor: cyclonedds 0.10.2" || echo "$*"\n' > "$tmp/bin/upwash-esc"
chmod +x "$tmp/bin/upwash-esc"
cyclone_rc() {  # cyclone_rc [URI]: upwash-start's exit code for that program, CYCLONEDDS_URI=URI (or unset)
  if [ $# -eq 0 ]; then (unset CYCLONEDDS_URI; "$start" upwash-esc --id f1); else CYCLONEDDS_URI="$1" "$start" upwash-esc --id f1; fi \
    > /dev/null 2>&1
  echo $?
}
shipped="file://$src/deploy/dds/cyclonedds-loopback.xml"
check "Cyclone program, no CYCLONEDDS_URI (the backend's spdp): started" test "$(cyclone_rc)" -eq 0
check "Cyclone program, the shipped loopback profile: started" test "$(cyclone_rc "$shipped")" -eq 0
check "Cyclone program, AllowMulticast spdp inline: started" \
  test "$(cyclone_rc "<General><AllowMulticast>spdp</AllowMulticast></General>")" -eq 0
check "Cyclone program, multicast allowed last: refused" \
  test "$(cyclone_rc "$shipped,<General><AllowMulticast>true</AllowMulticast></General>")" -eq 2
check "Cyclone program, a profile without AllowMulticast: started" test "$(cyclone_rc "<Tracing/>")" -eq 0
check "Cyclone program, AllowMulticast default: refused, exit 2" \
  test "$(cyclone_rc "<General><AllowMulticast>default</AllowMulticast></General>")" -eq 2
# Every unit's ExecStart names a program that exists and flags that its --help lists (a flag
# it does not know would make it exit 2 at every start).
for unit in "$src"/deploy/systemd/*.service; do
  line=$(sed -n 's|^ExecStart=/usr/lib/upwash/upwash-start ||p' "$unit")
  program=${line%% *}
  exe=$(find "$build/services" -name "$program" -type f | head -1)
  check "$(basename "$unit"): $program exists" test -x "$exe"
  help=$("$exe" --help)
  for flag in $(echo "$line" | grep -o -- '--[a-z-]*'); do
    check "$(basename "$unit"): $program takes $flag" grep -q -- "$flag" <<< "$help"
  done
done
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
