#!/usr/bin/env bash
# A foreign participant on the run's domain never disturbs a run: a formation of this build's
# vendor (paper-3uav, 5 s lockstep, the shipped loopback profile) next to participants of the OTHER
# vendor's build with that vendor's default transports (no profile variable), once started before
# the formation and once while it runs. Each run must exit 0 with no process dead or restarted and
# equal the in-process run byte for byte.
# Why: Fast DDS 2.9.1 aborts (OutputTrafficManager::set_statistics_message_data assertion) when
# readers of several Cyclone DDS participants announce a shared multicast locator, as Cyclone's
# defaults do (docs/DDS-NOTES.md, "Foreign participants"); upwash's profiles must keep every
# foreign participant from crashing an upwash process, both vendors.
# The foreign set: the other build's upwash-clock and upwash-uav of a run of their own (another run
# id: they announce themselves and publish and subscribe to each other), and, for a Fast DDS
# formation, two ddsperf processes (Cyclone DDS's own tool, cyclonedds-tools: pure Cyclone defaults,
# publishing and subscribing on their own topic). For a Fast DDS formation the foreign clock traces
# Cyclone's discovery (tracing only, its transports stay the defaults), and the test checks that it
# met the formation's participants, so that the case is not passed by never meeting.
# Runs inside tests/netns-run. Skipped (77) without the other vendor's build (tests/run builds it).
# usage: foreign_participant_test.sh BUILD_DIR SOURCE_DIR DOMAIN
set -uo pipefail
build="$1"; src="$2"; domain="$3"
lab="$build/services/lab/upwash-lab"
launch="$build/services/launch/upwash-launch"
# shellcheck source=tests/integration/other_build.sh
source "$src/tests/integration/other_build.sh"
other_vendor_build "$launch" "$src"
tmp="$(mktemp -d)"
foreign_pids=()
stop_foreign() {  # the foreign processes this test started, by pid
  local p
  for p in "${foreign_pids[@]}"; do kill -TERM "$p" 2>/dev/null; done
  for p in "${foreign_pids[@]}"; do wait "$p" 2>/dev/null; done
  foreign_pids=()
}
trap 'stop_foreign; rm -rf "$tmp"' EXIT
passed=0; failed=0
check() {  # check NAME COMMAND...: passes when COMMAND succeeds
  local name="$1"; shift
  if "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: $name"; fi
}
echo "formation on $own, foreign participants on $other (default transports)"

sed -e "s/^duration_s: .*/duration_s: 5/" -e "s/^clock: .*/clock: lockstep/" \
  "$src/deploy/scenarios/paper-3uav.yaml" > "$tmp/scenario.yaml"
"$lab" sim --scenario "$tmp/scenario.yaml" --out "$tmp/lab" --no-plot > /dev/null
foreign_run=0f0f0f0f0f0f

start_foreign() {  # start_foreign CASE: the foreign set, logs in $tmp/CASE.foreign.*
  local name="$1" trace_uri=()
  [ "$other" = cyclonedds ] &&
    trace_uri=(CYCLONEDDS_URI="<Tracing><Category>discovery</Category><OutputFile>$tmp/$name.foreign-trace</OutputFile></Tracing>")
  env -u CYCLONEDDS_URI -u FASTRTPS_DEFAULT_PROFILES_FILE "${trace_uri[@]}" \
    "$other_build/services/launch/upwash-clock" --scenario "$tmp/scenario.yaml" --domain "$domain" \
    --run-id "$foreign_run" > "$tmp/$name.foreign.clock" 2>&1 &
  foreign_pids+=($!)
  env -u CYCLONEDDS_URI -u FASTRTPS_DEFAULT_PROFILES_FILE \
    "$other_build/services/launch/upwash-uav" --scenario "$tmp/scenario.yaml" --domain "$domain" \
    --run-id "$foreign_run" --id leader > "$tmp/$name.foreign.uav" 2>&1 &
  foreign_pids+=($!)
  if [ "$other" = cyclonedds ] && command -v ddsperf > /dev/null; then
    env -u CYCLONEDDS_URI -u FASTRTPS_DEFAULT_PROFILES_FILE ddsperf -i "$domain" -D 120 pub 100Hz \
      > "$tmp/$name.foreign.pub" 2>&1 &
    foreign_pids+=($!)
    env -u CYCLONEDDS_URI -u FASTRTPS_DEFAULT_PROFILES_FILE ddsperf -i "$domain" -D 120 sub \
      > "$tmp/$name.foreign.sub" 2>&1 &
    foreign_pids+=($!)
  fi
}

run_case() {  # run_case before|during
  local name="$1" out="$tmp/$1" rc pid waited=0
  local run_id; run_id="$(od -An -N6 -tx1 /dev/urandom | tr -d ' \n')"
  if [ "$name" = before ]; then
    start_foreign "$name"
    sleep 2
  fi
  "$launch" --scenario "$tmp/scenario.yaml" --out "$out" --domain "$domain" --run-id "$run_id" \
    > "$out.stdout" 2> "$out.stderr" &
  pid=$!
  if [ "$name" = during ]; then
    # Once the clock reports progress: the formation has met and ticks.
    until grep -q '\[launch\] tick [1-9]' "$out.stderr" 2> /dev/null || [ "$waited" -ge 300 ] ||
          ! kill -0 "$pid" 2> /dev/null; do
      sleep 0.1; waited=$((waited + 1))
    done
    start_foreign "$name"
  fi
  wait "$pid"; rc=$?
  stop_foreign
  check "$name: upwash-launch exits 0 ($rc)" test "$rc" -eq 0
  [ "$rc" -eq 0 ] || grep -v '\[launch\] tick ' "$out.stderr" | tail -n 8 | sed 's/^/  | /'
  check "$name: no process of the run died or was restarted" /usr/bin/python3 -c "
import json; s=json.load(open('$out/summary.json')); p=s['processes']
assert len(p)==8, [x['name'] for x in p]
bad=[(x['name'], x.get('restarts'), x.get('deaths'), x.get('exit_code')) for x in p
     if x.get('restarts')!=0 or x.get('deaths')!=[] or x.get('exit_code')!=0]
assert not bad, bad"
  check "$name: no assertion failed in the run's logs" bash -c "! grep -l 'Assertion' '$out'/logs/*.log"
  check "$name: the run folder equals the in-process run" \
    /usr/bin/python3 "$src/tests/integration/compare_runs.py" "$tmp/lab" "$out"
  if [ "$other" = cyclonedds ]; then
    local met
    met=$(grep 'SPDP ST0.*NEW' "$tmp/$name.foreign-trace" 2> /dev/null | grep -c "run=$run_id")
    echo "$name: the foreign clock ($other) discovered $met participants of the run"
    check "$name: the foreign participant met the formation" test "$met" -gt 0
  fi
  local f
  for f in "$tmp/$name".foreign.*; do
    grep -q 'Assertion' "$f" && echo "$name: note: foreign $(basename "$f") aborted (not an upwash process of the run)"
  done
  grep -h "ticks in" "$out/logs/clock.log" | tail -1 | sed "s/^/$name: /"
}

run_case before
run_case during
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
