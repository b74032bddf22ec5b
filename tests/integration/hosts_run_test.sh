#!/usr/bin/env bash
# One run across three test hosts (tests/integration/hosts.sh: network namespaces joined by a
# bridge, addresses 10.231.0.0/24), each host's upwash-launch starting its share of
# deploy/deployments/three-hosts.yaml. Runs inside tests/netns-run.
# usage: hosts_run_test.sh BUILD_DIR SOURCE_DIR CASE DOMAIN
#   CASE: lockstep (4 s of the paper scenario) | lossy (2 s, 10 % of the UDP datagrams into every
#         host dropped) | mixed (4 s, host c on the other DDS vendor's build, build/test-OTHER of
#         the source tree; skipped, 77, without it); each must equal the in-process run byte for byte.
#   wall: the wall clock at 1 kHz, 16 s, with 5 % of the UDP datagrams into every host dropped and
#         each delayed 2 ms (hosts_delay: needs UPWASH_TEST_DELAY); every follower must converge,
#         and measure most ticks (docs/PROTOCOL.md, "Late data": replies measured when they come,
#         the leader dead-reckoned at the wake shard, commands older than max_age_s dropped).
set -uo pipefail
build="$1"; src="$2"; case_name="$3"; domain="$4"
source "$src/tests/integration/hosts.sh"
lab="$build/services/lab/upwash-lab"
launch="$build/services/launch/upwash-launch"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
passed=0; failed=0
check() {  # check NAME COMMAND...: passes when COMMAND succeeds
  local name="$1"; shift
  if "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: $name"; fi
}

declare -A launcher=([a]="$launch" [b]="$launch" [c]="$launch")
clock=lockstep; delay_ms=0
case "$case_name" in
  lockstep) duration=4; loss=0 ;;
  lossy) duration=2; loss=10 ;;
  wall) duration=16; loss=5; delay_ms=2; clock=wall ;;
  mixed)
    duration=4; loss=0
    source "$src/tests/integration/other_build.sh"
    other_vendor_build "$launch" "$src"
    launcher[c]="$other_build/services/launch/upwash-launch"
    echo "host c on $other, hosts a and b on $own" ;;
  *) echo "hosts_run_test.sh: unknown case $case_name" >&2; exit 2 ;;
esac
sed -e "s/^duration_s: .*/duration_s: $duration/" -e "s/^clock: .*/clock: $clock/" \
  "$src/deploy/scenarios/paper-3uav.yaml" > "$tmp/scenario.yaml"
run_id="$(od -An -N6 -tx1 /dev/urandom | tr -d ' \n')"
sed -e "s/^domain: .*/domain: $domain/" -e "s/^run_id: .*/run_id: $run_id/" \
  "$src/deploy/deployments/three-hosts.yaml" > "$tmp/deployment.yaml"

hosts_up a=10.231.0.1 b=10.231.0.2 c=10.231.0.3
trap 'hosts_down; rm -rf "$tmp"' EXIT
[ "$loss" -gt 0 ] && hosts_loss "$loss"
[ "$delay_ms" -gt 0 ] && hosts_delay "$delay_ms" 0

declare -A pid
for h in a b c; do
  on_host_bg "$h" "${launcher[$h]}" --scenario "$tmp/scenario.yaml" --deployment "$tmp/deployment.yaml" --host "$h" \
    --out "$tmp/$h" > "$tmp/$h.stdout" 2> "$tmp/$h.stderr"
  pid[$h]=$!
done
for h in a b c; do
  wait "${pid[$h]}"; rc=$?
  check "host $h: upwash-launch exits 0 ($rc)" test "$rc" -eq 0
  [ "$rc" -eq 0 ] || tail -5 "$tmp/$h.stderr"
done

if [ "$clock" = wall ]; then
  # Not tick-for-tick comparable: every follower converges, and measured most of its ticks.
  check "wall clock across lossy, delayed links: every follower converges" /usr/bin/python3 -c "
import json; s=json.load(open('$tmp/a/summary.json'))
bad={k: (v['final_error_b'], v['t_converge_s']) for k, v in s['followers'].items() if not v['converged']}
assert not bad, bad"
  for h in b c; do
    line=$(grep -h "ticks measured" "$tmp/$h/logs/"uav_*.log)
    echo "host $h: $line"
    [[ "$line" =~ ([0-9]+)\ of\ ([0-9]+)\ ticks\ measured ]] || BASH_REMATCH=(x 0 1)
    check "host $h: the follower measured over half of its ticks" test $((2 * BASH_REMATCH[1])) -gt "${BASH_REMATCH[2]}"
    line=$(grep -h "answers, " "$tmp/$h/logs/"wake_*.log)
    echo "host $h: $line"
    [[ "$line" =~ ([0-9]+)\ answers,\ ([0-9]+)\ of\ them ]] || BASH_REMATCH=(x 0 0)
    check "host $h: the shard dead-reckoned the delayed leader" test "${BASH_REMATCH[2]}" -gt 0
  done
else
  "$lab" sim --scenario "$tmp/scenario.yaml" --out "$tmp/lab" --no-plot > /dev/null
  check "across hosts: the run folder equals the in-process run" \
    /usr/bin/python3 "$src/tests/integration/compare_runs.py" "$tmp/lab" "$tmp/a"
fi
check "across hosts: summary.json lists all 9 processes with their hosts" /usr/bin/python3 -c "
import json; s=json.load(open('$tmp/a/summary.json')); p={x['name']: x for x in s['processes']}
assert len(p)==9 and s['run_id']=='$run_id', s['processes']
assert p['uav/follower1']['host']=='b' and p['wake/1']['host']=='c' and p['clock']['host']=='a', p
assert all(x.get('vendor') and x.get('pid') for x in p.values()), p"
if [ "$case_name" = mixed ]; then
  check "mixed: host c's processes on $other, the others on $own" /usr/bin/python3 -c "
import json; s=json.load(open('$tmp/a/summary.json')); assert s['vendor']=='mixed', s['vendor']
for x in s['processes']: assert x['vendor']==('$other' if x['host']=='c' else '$own'), x"
fi
for h in b c; do
  check "host $h reports its share" /usr/bin/python3 -c "
import json; r=json.load(open('$tmp/$h/host-$h.json')); assert r['host']=='$h' and len(r['processes'])==3, r
assert all(p['exit_code']==0 for p in r['processes']), r"
done
grep -h "ticks in" "$tmp/a/logs/clock.log" | tail -1
if [ "$loss" -gt 0 ]; then
  for h in a b c; do
    n=$(hosts_dropped "$h")
    echo "host $h dropped $n datagrams"
    check "host $h's link lost datagrams" test "${n:-0}" -gt 0
  done
fi
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
