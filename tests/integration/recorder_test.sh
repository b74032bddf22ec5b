#!/usr/bin/env bash
# The recorder's run folder under faults: a full disk, and kill -9 with restarts (--resume). The
# processes of the 3-UAV paper run are started by hand (docs/PROTOCOL.md: any order, any time
# before the start), so that the test can kill and restart the recorder itself; only pids this
# script started are signalled.
# Runs inside tests/netns-run (a private network and mount namespace, root in it: it can mount a
# small tmpfs), on its own DDS domain.
# usage: recorder_test.sh BUILD_DIR SOURCE_DIR CASE DOMAIN
#   CASE: full-disk | kill-and-resume
set -uo pipefail
build="$1"; src="$2"; case_name="$3"; domain="$4"
bin="$build/services/launch"
tmp="$(mktemp -d)"
declare -A pid_of
cleanup() {
  [ -n "${RECORDER_TEST_KEEP:-}" ] && cp -r "$tmp" "$RECORDER_TEST_KEEP"
  for p in "${pid_of[@]}"; do kill -9 "$p" 2> /dev/null; done
  wait 2> /dev/null
  mountpoint -q "$tmp/disk" && umount "$tmp/disk"
  rm -rf "$tmp"
}
trap cleanup EXIT
passed=0; failed=0
check() {  # check NAME COMMAND...: passes when COMMAND succeeds
  local name="$1"; shift
  if "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: $name"; fi
}
finish() { echo "$passed passed, $failed failed"; [ "$failed" -eq 0 ]; exit; }
scenario() {  # scenario DURATION_S: paper-3uav, lockstep, shortened
  sed -e "s/^duration_s: .*/duration_s: $1/" -e "s/^clock: .*/clock: lockstep/" \
    "$src/deploy/scenarios/paper-3uav.yaml" > "$tmp/scenario.yaml"
}
mkdir -p "$tmp/logs"
# The shipped loopback profile, as upwash-launch gives every process (the vendors' defaults put
# Fast DDS data on SHM, over which a restarted process sometimes got nothing more: DDS-NOTES.md).
export FASTRTPS_DEFAULT_PROFILES_FILE="$src/deploy/dds/fastdds-loopback.xml"
export CYCLONEDDS_URI="file://$src/deploy/dds/cyclonedds-loopback.xml"
start() {  # start NAME PROGRAM [ARG...]: one process of the run, its log in $tmp/logs/NAME.log
  local name="$1" program="$2"; shift 2
  "$bin/$program" --scenario "$tmp/scenario.yaml" --domain "$domain" "$@" >> "$tmp/logs/${name//\//_}.log" 2>&1 &
  pid_of[$name]=$!
}
start_all_but_recorder() {
  for id in leader follower1 follower2; do start "uav/$id" upwash-uav --id "$id"; done
  for id in follower1 follower2; do start "esc/$id" upwash-esc --id "$id"; done
  start wake/0 upwash-wake --shard 0 --shards 1
  start clock upwash-clock --shards 1
}
wait_for() {  # wait_for NAME [LIMIT_S]: its exit code (137 when killed after LIMIT_S, default 120)
  local pid="${pid_of[$1]}" limit="${2:-120}"
  for ((i = 0; i < limit * 10; i++)); do kill -0 "$pid" 2> /dev/null || break; sleep 0.1; done
  kill -0 "$pid" 2> /dev/null && { echo "$1 still running after $limit s: killed"; kill -9 "$pid"; }
  wait "$pid"; local rc=$?
  unset "pid_of[$1]"
  return "$rc"
}
# whole_rows RUN_DIR: every CSV ends with a newline, every row has its header's field count, and
# the tick column never goes back nor repeats a (tick, id).
whole_rows() {
  /usr/bin/python3 - "$1" << 'EOF'
import glob, os, sys
for path in glob.glob(os.path.join(sys.argv[1], "*.csv")):
    text = open(path).read()
    assert text.endswith("\n"), (path, "torn last line", text[-80:])
    lines = text.splitlines()
    header = lines[0].split(",")
    seen = set()
    last = -1
    for line in lines[1:]:
        f = line.split(",")
        assert len(f) == len(header), (path, line)
        [float(x) for i, x in enumerate(f) if header[i] not in ("id", "role", "leader_id", "follower_id", "mode")]
        if header[0] == "tick":
            name = "id" if "id" in header else "follower_id" if "follower_id" in header else None
            key = (int(f[0]), f[header.index(name)] if name else f[1])
            assert key not in seen and key[0] >= last, (path, "repeated or out of order", line)
            seen.add(key)
            last = key[0]
EOF
}

case "$case_name" in
  full-disk)
    # 256 KiB fill up near tick 500 of 5,000: the recorder stops with exit 3 and one line naming
    # the file; what it wrote is whole rows.
    scenario 5
    mkdir -p "$tmp/disk" && mount -t tmpfs -o size=256k tmpfs "$tmp/disk" || { echo "cannot mount a tmpfs"; exit 1; }
    start_all_but_recorder
    start recorder upwash-recorder --out "$tmp/disk/run"
    wait_for recorder; rc=$?
    check "recorder exits 3 (kExitFatal)" test "$rc" -eq 3
    check "one line names the file and the error" \
      grep -qE "upwash-recorder recorder: $tmp/disk/run/[a-z_]+\.(csv|json|yaml): (write|fsync) failed: No space left on device; stopping" \
      "$tmp/logs/recorder.log"
    check "every file holds whole rows" whole_rows "$tmp/disk/run"
    check "the run folder got past tick 100" test "$(wc -l < "$tmp/disk/run/poses.csv")" -gt 300
    ;;
  kill-and-resume)
    # kill -9 of the recorder at 10 moments, each time restarted with the same argv plus --resume:
    # the final folder equals the in-process run's, and an uninterrupted run's, byte for byte.
    # 30 s: long enough on Cyclone (about 2,500 ticks/s here) for the 10 kills.
    scenario 30
    "$bin/upwash-lab" sim --scenario "$tmp/scenario.yaml" --out "$tmp/lab" --no-plot > /dev/null
    start_all_but_recorder
    start recorder upwash-recorder --out "$tmp/run"
    rows() { cat "$tmp/run/poses.csv" 2> /dev/null | wc -l; }
    kills=0
    for delay in 0.4 0.9 0.2 1.3 0.05 0.7 0.3 1.1 0.6 0.15; do
      # Each recorder (the first, or a restarted one once it has matched its peers) records 10
      # ticks or more, then lives DELAY seconds more: killed at 10 different ticks.
      from=$(rows)
      for ((i = 0; i < 300; i++)); do [ "$(rows)" -gt $((from + 30)) ] && break; sleep 0.1; done
      sleep "$delay"
      kill -0 "${pid_of[clock]}" 2> /dev/null || break
      kill -9 "${pid_of[recorder]}"; wait "${pid_of[recorder]}" 2> /dev/null
      kills=$((kills + 1))
      start recorder upwash-recorder --out "$tmp/run" --resume
    done
    wait_for recorder; rc=$?
    [ "$rc" -eq 0 ] || tail -n 5 "$tmp"/logs/*.log
    check "the last recorder exits 0" test "$rc" -eq 0
    check "the clock exits 0" wait_for clock
    check "killed 10 times while the run went on" test "$kills" -eq 10
    grep -h "resuming" "$tmp/logs/recorder.log"
    check "resumed at 10 different ticks" test "$(grep -o "at tick [0-9]*" "$tmp/logs/recorder.log" | sort -u | wc -l)" -eq 10
    check "every file holds whole rows" whole_rows "$tmp/run"
    check "same poses, samples, commands, states as the in-process run" \
      /usr/bin/python3 "$src/tests/integration/compare_runs.py" "$tmp/lab" "$tmp/run"
    check "same summary as the in-process run" /usr/bin/python3 -c "
import json; a=json.load(open('$tmp/lab/summary.json')); b=json.load(open('$tmp/run/summary.json'))
for key in ('followers', 'closest_approach'): assert a[key] == b[key], (key, a[key], b[key])"
    for f in poses.csv drag_samples.csv esc_commands.csv esc_state.csv; do
      check "$f byte-identical to the in-process run's" cmp -s "$tmp/lab/$f" "$tmp/run/$f"
    done
    ;;
  *) echo "unknown case $case_name"; exit 2 ;;
esac
finish
