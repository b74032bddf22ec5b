#!/usr/bin/env bash
# Multi-process runs, as upwash-launch starts them: the paper scenario, and the shipped formations.
# Runs inside tests/netns-run (a private network namespace with only lo), on its own DDS domain.
# usage: distributed_run_test.sh BUILD_DIR SOURCE_DIR CASE DOMAIN
#   CASE: same-as-in-process | reverse-and-late | two-shards | wall-clock | invalid-data | process-dies
#         | kill-each | kill-two | freeze | stall | two-runs | fail-safe | wall-clock-restart | identity
#         | mixed-vendors
#         | formation-NAME (deploy/scenarios/NAME.yaml, e.g. formation-v5)
set -uo pipefail
build="$1"; src="$2"; case_name="$3"; domain="$4"
lab="$build/services/lab/upwash-lab"
launch="$build/services/launch/upwash-launch"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
passed=0; failed=0
check() {  # check NAME COMMAND...: passes when COMMAND succeeds
  local name="$1"; shift
  if "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: $name"; fi
}
finish() { echo "$passed passed, $failed failed"; [ "$failed" -eq 0 ]; exit; }
# scenario DURATION_S CLOCK [DT_S [NAME]]: a shipped scenario (paper-3uav), shortened where the case allows.
scenario() {
  sed -e "s/^duration_s: .*/duration_s: $1/" -e "s/^clock: .*/clock: $2/" -e "s/^dt_s: .*/dt_s: ${3:-0.001}/" \
    "$src/deploy/scenarios/${4:-paper-3uav}.yaml" > "$tmp/scenario.yaml"
}
launch_run() {  # launch_run OUT [launcher flags...]: exit code of upwash-launch (its stderr's end when not 0)
  local out="$1" rc; shift
  "$launch" --scenario "$tmp/scenario.yaml" --out "$out" --domain "$domain" "$@" > "$out.stdout" 2> "$out.stderr"
  rc=$?
  if [ "$rc" -ne 0 ]; then
    echo "upwash-launch exited $rc; the end of its stderr:"
    grep -v '^\[launch\] tick ' "$out.stderr" | tail -n 12 | sed 's/^/  | /'
  fi
  return "$rc"
}
converged() {  # converged RUN_DIR: every follower in summary.json converged
  /usr/bin/python3 -c "
import json,sys; s=json.load(open('$1/summary.json'))
f=s['followers']; assert len(f)==2 and all(v['converged'] for v in f.values()), f" 
}
same_as_lab() {  # same_as_lab RUN_DIR: poses, samples, commands and ESC states byte-identical to the in-process run's
  [ -d "$tmp/lab" ] || "$lab" sim --scenario "$tmp/scenario.yaml" --out "$tmp/lab" --no-plot > /dev/null
  /usr/bin/python3 "$src/tests/integration/compare_runs.py" "$tmp/lab" "$1"
}
restarted() {  # restarted RUN_DIR NAME SIGNAL: summary.json says NAME died by SIGNAL once and was restarted once
  /usr/bin/python3 -c "
import json; s=json.load(open('$1/summary.json')); p=[p for p in s['processes'] if p['name']=='$2'][0]
assert p['restarts']==1 and len(p['deaths'])==1 and p['deaths'][0]['signal']=='$3' and p['exit_code']==0, p"
}
same_summary_as_lab() {  # same_summary_as_lab RUN_DIR: summary.json's followers equal the in-process run's
  /usr/bin/python3 -c "
import json; a=json.load(open('$tmp/lab/summary.json')); b=json.load(open('$1/summary.json'))
for key in ('followers', 'closest_approach'): assert a[key] == b[key], (key, a[key], b[key])"
}

case "$case_name" in
  same-as-in-process)
    scenario 20 lockstep
    launch_run "$tmp/run"; rc=$?
    check "launch exits 0" test "$rc" -eq 0
    check "poses equal the in-process run" same_as_lab "$tmp/run"
    check "summary equals the in-process run's" same_summary_as_lab "$tmp/run"
    check "both followers converge" converged "$tmp/run"
    check "summary names vendor and processes" /usr/bin/python3 -c "
import json; s=json.load(open('$tmp/run/summary.json'))
assert s['vendor'] in [l.strip() for l in open('$src/common/dds/VENDORS') if not l.startswith('#')], s['vendor']
names=[p['name'] for p in s['processes']]; assert len(names)==8 and all(p['exit_code']==0 and p['pid']>0 for p in s['processes']), s['processes']
# each process's build, as its participant announced it (docs/PROTOCOL.md, Identity)
assert all(p['vendor']==s['vendor'] and p['vendor_version'] and p['git_revision'] for p in s['processes']), s['processes']"
    for f in scenario.yaml poses.csv drag_samples.csv esc_commands.csv esc_state.csv summary.json; do
      check "run folder has $f" test -s "$tmp/run/$f"
    done
    ;;
  reverse-and-late)
    scenario 3 lockstep
    launch_run "$tmp/rev" --reverse-order; rc=$?
    check "reverse order exits 0" test "$rc" -eq 0
    check "reverse order: same poses" same_as_lab "$tmp/rev"
    launch_run "$tmp/late" --late uav/follower1=2.0; rc=$?
    check "late start exits 0" test "$rc" -eq 0
    check "late start: same poses" same_as_lab "$tmp/late"
    ;;
  two-shards)
    scenario 3 lockstep
    launch_run "$tmp/run" --shards 2; rc=$?
    check "two shards exit 0" test "$rc" -eq 0
    check "two shards: same poses" same_as_lab "$tmp/run"
    check "two shards: same summary" same_summary_as_lab "$tmp/run"
    check "both shards answered" /usr/bin/python3 -c "
import csv; shards={}
for r in csv.DictReader(open('$tmp/run/drag_replies.csv')): shards.setdefault(r['follower_id'], set()).add(r['shard'])
assert len(shards)==2 and set().union(*shards.values())=={'0','1'} and all(len(s)==1 for s in shards.values()), shards"
    ;;
  wall-clock)
    # The paper's 1 kHz. Measured with 12 s runs: 1-1.6 % of ticks without a reply in time on an
    # idle machine (convergence 6.4-7.3 s, both vendors), 16.5 % with a lockstep run of 8 more
    # processes beside it (Fast DDS; convergence 9.1-9.9 s). 16 s leaves room for a loaded machine.
    scenario 16 wall
    launch_run "$tmp/run"; rc=$?
    check "wall-clock run exits 0" test "$rc" -eq 0
    check "wall-clock run converges" converged "$tmp/run"
    ;;
  invalid-data)
    scenario 12 lockstep
    launch_run "$tmp/run" --fault uav/follower2=garbage; rc=$?
    check "run with a follower sending garbage exits 0" test "$rc" -eq 0
    check "garbage is ignored: same poses as the clean in-process run" same_as_lab "$tmp/run"
    check "garbage is ignored: same summary" same_summary_as_lab "$tmp/run"
    check "run still converges" converged "$tmp/run"
    check "garbage was seen and counted" bash -c "cat '$tmp'/run/logs/*.log | grep -qi 'dropped'"
    ;;
  process-dies)
    # With `restart: never` a lost process ends the run: non-zero, named, nothing left running.
    scenario 3 lockstep
    printf 'recovery:\n  restart: never\n' >> "$tmp/scenario.yaml"
    launch_run "$tmp/run" --fault uav/follower1=crash-at=500; rc=$?
    check "launch exits non-zero" test "$rc" -ne 0
    check "launch names the process" grep -q "uav/follower1" "$tmp/run.stderr"
    # The regex cannot match its own pgrep command line ('[' follows 'upwash-' there).
    check "nothing left running" bash -c "! pgrep -f 'upwash-[a-z]* .*--domain $domain( |\$)' > /dev/null"
    # By default it is restarted and resumes: the run is the same as one without the crash.
    scenario 3 lockstep
    launch_run "$tmp/restarted" --fault uav/follower1=crash-at=500; rc=$?
    check "a crash is restarted: exit 0" test "$rc" -eq 0
    check "a crash is restarted: same poses" same_as_lab "$tmp/restarted"
    check "a crash is restarted: recorded" restarted "$tmp/restarted" uav/follower1 Aborted
    ;;
  kill-each|kill-two)
    # kill -9 mid-run, at a random tick, of each process kind in turn (kill-two: two at once); the
    # launcher restarts it, it resumes from its journal, and the run is the in-process one, every
    # column of every CSV and the summary. Ticks are drawn anew each time and printed.
    scenario 5 lockstep
    if [ "$case_name" = kill-each ]; then
      kills=(uav/leader uav/follower1 uav/follower2 esc/follower1 esc/follower2 wake/0 clock recorder)
    else
      kills=("uav/follower1 esc/follower1" "wake/0 recorder")
    fi
    for names in "${kills[@]}"; do
      tick=$((800 + RANDOM % 2400)); flags=(); for n in $names; do flags+=(--kill "$n@$tick"); done
      out="$tmp/kill-${names//[\/ ]/_}"
      echo "kill -9 of $names at tick $tick"
      launch_run "$out" "${flags[@]}"; rc=$?
      check "kill $names at $tick: exit 0" test "$rc" -eq 0
      check "kill $names at $tick: same poses" same_as_lab "$out"
      check "kill $names at $tick: same summary" same_summary_as_lab "$out"
      for n in $names; do check "kill $n at $tick: restart recorded" restarted "$out" "$n" Killed; done
    done
    ;;
  freeze)
    # A process frozen (SIGSTOP) for 3 s and continued: the clock notices it missing after 1 s,
    # pauses the run, goes on when it is back; nothing else gives up; the run is unchanged.
    scenario 5 lockstep
    launch_run "$tmp/run" --freeze uav/follower2@1500:3; rc=$?
    check "freeze: exit 0" test "$rc" -eq 0
    check "freeze: same poses" same_as_lab "$tmp/run"
    check "freeze: the clock saw it missing" grep -q "uav/follower2 is missing" "$tmp/run/logs/clock.log"
    check "freeze: and back" grep -q "uav/follower2 is back" "$tmp/run/logs/clock.log"
    ;;
  stall)
    # Everyone alive, nothing advancing (the leader stops publishing at tick 1000): the clock fails
    # the run after recovery.stall_timeout_s (5 s), naming who waits for what; no hang.
    scenario 5 lockstep
    start=$(date +%s)
    launch_run "$tmp/run" --fault uav/leader=stall-at=1000; rc=$?
    took=$(( $(date +%s) - start ))
    check "stall: exit non-zero" test "$rc" -ne 0
    check "stall: the clock names the wait" grep -q "stalled.*waits for Pose(leader, tick 1000)" "$tmp/run/logs/clock.log"
    check "stall: not restarted (a restart cannot mend it)" bash -c "! grep -q 'restarting clock' '$tmp/run.stderr'"
    check "stall: over within 30 s ($took s)" test "$took" -le 30
    ;;
  fail-safe)
    # Wall clock at 1 kHz, two shards (follower2 on the other): follower1's ESC killed at 3 s and
    # its wake shard at 11 s, each back after the 2.5 s back-off; follower1 holds, stands off,
    # rejoins and converges again; follower2 is undisturbed (check_fail_safe.py says how).
    scenario 28 wall
    printf 'recovery:\n  restart_backoff_s: 2.5\n  stand_off_outboard_b: 0.5\n' >> "$tmp/scenario.yaml"
    launch_run "$tmp/run" --shards 2 --kill esc/follower1@3000 --kill wake/0@11000; rc=$?
    check "fail-safe: exit 0" test "$rc" -eq 0
    check "fail-safe: hold, stand-off, rejoin; keep-out; follower2 undisturbed" \
      /usr/bin/python3 "$src/tests/integration/check_fail_safe.py" "$tmp/run" 0.25 2.5
    ;;
  wall-clock-restart)
    # The wall clock killed mid-run and restarted: it resumes at the furthest tick anyone has done,
    # so the run goes on to its end with no tick recorded twice.
    scenario 6 wall
    launch_run "$tmp/run" --kill clock@2500; rc=$?
    check "wall clock restart: exit 0" test "$rc" -eq 0
    check "wall clock restart: recorded" restarted "$tmp/run" clock Killed
    check "wall clock restart: resumed, not from tick 0" grep -q "resuming the wall clock at tick [1-9]" "$tmp/run/logs/clock.log"
    # (A wall-clock aircraft may skip ticks to catch up, so not every tick need be there; none may
    # come twice, as they would had the clock started again at tick 0.)
    check "wall clock restart: no tick twice, on to the last one" /usr/bin/python3 -c "
import csv, collections; rows=list(csv.DictReader(open('$tmp/run/poses.csv')))
seen=collections.Counter((int(r['tick']), r['id']) for r in rows)
assert max(seen.values()) == 1, [k for k, n in seen.items() if n > 1][:5]
assert max(t for t, _ in seen) == 5999, max(t for t, _ in seen)
print('wall clock restart: %d of 6000 ticks recorded' % len({t for t, _ in seen}))"
    ;;
  identity)
    # A process of the same run id started with another scenario is refused (exit 3, named by the
    # clock) and the run goes on unchanged.
    scenario 6 lockstep
    sed -e "s/^dt_s: .*/dt_s: 0.002/" "$tmp/scenario.yaml" > "$tmp/other.yaml"
    run_id=feedc0ffee01
    launch_run "$tmp/run" --run-id "$run_id" & launcher=$!
    for _ in $(seq 200); do [ -s "$tmp/run/poses.csv" ] && break; sleep 0.1; done
    timeout 30 "$build/services/uav/upwash-uav" --id follower1 --scenario "$tmp/other.yaml" --domain "$domain" \
      --run-id "$run_id" > "$tmp/stray.stdout" 2> "$tmp/stray.stderr"; stray_rc=$?
    wait "$launcher"; rc=$?
    check "identity: the stray process exits 3 ($stray_rc)" test "$stray_rc" -eq 3
    check "identity: it says why" grep -q "refused by run $run_id: its clock announces scenario digest" "$tmp/stray.stderr"
    check "identity: the clock names it" grep -q "refusing uav/follower1 (pid" "$tmp/run/logs/clock.log"
    check "identity: the run exits 0" test "$rc" -eq 0
    check "identity: the run is unchanged" same_as_lab "$tmp/run"
    ;;
  mixed-vendors)
    # The aircraft on the other vendor's build and everything else on this one's, then the reverse:
    # each identical to the in-process run. The other build is build/test-OTHER of the source tree
    # (tests/run builds every vendor before it tests); without it the case is skipped (77).
    source "$src/tests/integration/other_build.sh"
    other_vendor_build "$launch" "$src"
    scenario 4 lockstep
    launch_run "$tmp/aircraft" --bin-dir-of "uav/*=$other_build"; rc=$?
    check "aircraft on $other, the rest on $own: exit 0" test "$rc" -eq 0
    check "aircraft on $other: same as in-process" same_as_lab "$tmp/aircraft"
    launch_run "$tmp/rest" --bin-dir-of "esc/*=$other_build" --bin-dir-of "wake/*=$other_build" \
      --bin-dir-of "clock=$other_build" --bin-dir-of "recorder=$other_build"; rc=$?
    check "aircraft on $own, the rest on $other: exit 0" test "$rc" -eq 0
    check "the rest on $other: same as in-process" same_as_lab "$tmp/rest"
    check "summary.json names each process's vendor" /usr/bin/python3 -c "
import json
for run, uav in (('aircraft', '$other'), ('rest', '$own')):
  s=json.load(open('$tmp/'+run+'/summary.json')); assert s['vendor']=='mixed', s['vendor']
  for p in s['processes']: assert p['vendor']==(uav if p['name'].startswith('uav/') else ({'$own','$other'}-{uav}).pop()), (run, p)"
    for run in aircraft rest; do grep -h "ticks in" "$tmp/$run/logs/clock.log" | sed "s/^/$run: /"; done
    ;;
  two-runs)
    # Two runs on one domain at once stay apart (each its own run id) and each is its in-process run.
    scenario 4 lockstep
    cp "$tmp/scenario.yaml" "$tmp/three.yaml"
    sed -e "s/^duration_s: .*/duration_s: 4/" "$src/deploy/scenarios/paper-single.yaml" > "$tmp/single.yaml"
    "$launch" --scenario "$tmp/three.yaml" --out "$tmp/a" --domain "$domain" > "$tmp/a.stdout" 2> "$tmp/a.stderr" &
    pid_a=$!
    "$launch" --scenario "$tmp/single.yaml" --out "$tmp/b" --domain "$domain" > "$tmp/b.stdout" 2> "$tmp/b.stderr"; rc_b=$?
    wait "$pid_a"; rc_a=$?
    check "two runs: first exits 0" test "$rc_a" -eq 0
    check "two runs: second exits 0" test "$rc_b" -eq 0
    "$lab" sim --scenario "$tmp/three.yaml" --out "$tmp/lab-a" --no-plot > /dev/null
    "$lab" sim --scenario "$tmp/single.yaml" --out "$tmp/lab-b" --no-plot > /dev/null
    check "two runs: first is its in-process run" /usr/bin/python3 "$src/tests/integration/compare_runs.py" "$tmp/lab-a" "$tmp/a"
    check "two runs: second is its in-process run" /usr/bin/python3 "$src/tests/integration/compare_runs.py" "$tmp/lab-b" "$tmp/b"
    # Had the runs mixed, paper-single's processes would see follower2 (not in their scenario), and
    # both would see AircraftInfo and ticks that disagree. (Repeats of a run's own samples while it
    # waits are dropped as "tick from the past", so that kind says nothing here.)
    check "two runs: nothing of the other was seen" bash -c "! grep -hE 'id not in the scenario|disagrees with the scenario|tick too far ahead|reply to a request never sent' '$tmp'/a/logs/*.log '$tmp'/b/logs/*.log"
    ;;
  formation-*)
    # A shipped formation, every aircraft its own process, two wake shards; 4 s keeps the 16-aircraft
    # case near a minute (its ticks are the slowest). The closest approach is checked in both runs.
    name="${case_name#formation-}"
    scenario 4 lockstep 0.001 "$name"
    aircraft=$(/usr/bin/python3 -c "
import re; t=open('$tmp/scenario.yaml').read(); print(len(re.findall(r'^  - id:', t, re.M)))")
    launch_run "$tmp/run" --shards 2; rc=$?
    check "$name: launch exits 0" test "$rc" -eq 0
    check "$name: byte-identical to the in-process run" same_as_lab "$tmp/run"
    check "$name: same summary" same_summary_as_lab "$tmp/run"
    check "$name: one uav process per aircraft ($aircraft)" /usr/bin/python3 -c "
import json; s=json.load(open('$tmp/run/summary.json'))
uav=[p for p in s['processes'] if p['name'].startswith('uav/')]; assert len(uav)==$aircraft, len(uav)"
    check "$name: every pair kept its minimum separation" /usr/bin/python3 -c "
import json; c=json.load(open('$tmp/run/summary.json'))['closest_approach']
assert c['distance_m'] >= 9.144, c"
    ;;
  *) echo "unknown case $case_name"; exit 2 ;;
esac
finish
