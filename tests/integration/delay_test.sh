#!/usr/bin/env bash
# Link delay between two test hosts (tests/integration/hosts.sh, hosts_delay: upwash-test-delay,
# tests/tools/nfq_delay.c, behind an NFQUEUE rule on each host's UDP input; no netem in this
# kernel). Host a sends 200 UDP datagrams, one at a time, to an echo on host b and times each
# round trip, which crosses two hosts' inputs (b's, then a's), so it gets the delay twice:
#   none       no delay: median < 2 ms, nothing lost (an echo later than the 0.5 s a datagram
#              waits for it counts as late, not lost: the machine may be busy);
#   delay      hosts_delay 5 2: median 8-14 ms, min >= 2 * (5 - 2) - 0.5 ms, the jitter seen
#              (p90 - p10 >= 2 ms), each host's rule queued exactly the datagrams it received;
#   stop       a datagram held by a 1 s delay comes through at once when the shims stop (they
#              accept what they hold on SIGTERM, and exit 0);
#   delay+loss hosts_delay 5 2 and hosts_loss 10: the loss is seen (5-40 % of the round trips,
#              about 19 % expected), every lost one dropped by a loss rule, no dropped datagram
#              delayed (the loss rule runs first), the survivors still 8-14 ms.
# Runs inside tests/netns-run.
# usage: delay_test.sh UPWASH_TEST_DELAY SOURCE_DIR
set -uo pipefail
export UPWASH_TEST_DELAY="$1"; src="$2"
source "$src/tests/integration/hosts.sh"
py=/usr/bin/python3
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
passed=0; failed=0
check() {  # check NAME COMMAND...: passes when COMMAND succeeds
  local name="$1"; shift
  if "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: $name"; fi
}
# holds PHASE EXPR: EXPR (Python, over the phase's figures d and the shell's figures n) is true
counts='{}'
holds() {
  "$py" -c "import json, sys; d = json.load(open('$tmp/$1.json')); n = json.loads(sys.argv[1]); sys.exit(0 if ($2) else 1)" \
    "$counts"
}

cat > "$tmp/echo.py" <<'EOF'
import socket, sys
s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
s.bind((sys.argv[1], int(sys.argv[2])))
while True:
    data, peer = s.recvfrom(2048)
    s.sendto(data, peer)
EOF
cat > "$tmp/ping.py" <<'EOF'
# ping.py ADDR PORT COUNT TIMEOUT_S: COUNT datagrams one at a time, each waiting up to TIMEOUT_S for
# its echo; then 0.3 s more for late echoes. Prints the figures (ms) as JSON.
import json, socket, statistics, struct, sys, time
addr, port, count, timeout = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4])
s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
rtts, lost, late = [], 0, 0
def wait_for(seq, deadline):
    global late
    while True:
        left = deadline - time.perf_counter()
        if left <= 0:
            return None
        s.settimeout(left)
        try:
            data, _ = s.recvfrom(2048)
        except socket.timeout:
            return None
        got = struct.unpack("!Q", data[:8])[0]
        if got == seq:
            return time.perf_counter()
        late += 1  # the echo of an earlier datagram, given up on
for seq in range(count):
    sent = time.perf_counter()
    s.sendto(struct.pack("!Q", seq) + b"x" * 56, (addr, port))
    back = wait_for(seq, sent + timeout)
    if back is None:
        lost += 1
    else:
        rtts.append((back - sent) * 1e3)
wait_for(-1, time.perf_counter() + 0.3)
out = {"sent": count, "received": len(rtts), "lost": lost, "late": late}
if rtts:
    q = statistics.quantiles(rtts, n=10) if len(rtts) > 1 else [rtts[0]] * 9
    out.update(min=min(rtts), p10=q[0], median=statistics.median(rtts), p90=q[8], max=max(rtts))
print(json.dumps(out))
EOF

# rtt PHASE COUNT TIMEOUT_S: host a pings host b's echo; the figures in $tmp/PHASE.json.
rtt() {
  on_host a "$py" "$tmp/ping.py" 10.231.0.2 7000 "$2" "$3" > "$tmp/$1.json"
  "$py" -c "
import json; d = json.load(open('$tmp/$1.json'))
print('$1: sent %d, received %d, lost %d, late %d' % (d['sent'], d['received'], d['lost'], d['late'])
      + (', rtt min %.3f p10 %.3f median %.3f p90 %.3f max %.3f ms' % (d['min'], d['p10'], d['median'], d['p90'], d['max'])
         if d['received'] else ''))"
}

hosts_up a=10.231.0.1 b=10.231.0.2
trap 'hosts_down; rm -rf "$tmp"' EXIT
on_host_bg b "$py" "$tmp/echo.py" 10.231.0.2 7000
echo_pid=$!
trap 'kill "$echo_pid" 2>/dev/null; hosts_down; rm -rf "$tmp"' EXIT
for _ in $(seq 50); do  # until the echo answers
  rtt warmup 1 0.1 > /dev/null
  holds warmup 'd["received"] == 1' && break
done
check "the echo on host b answers" holds warmup 'd["received"] == 1'

rtt none 200 0.5
check "no delay: all 200 echoed" holds none 'd["received"] + d["late"] == 200'
check "no delay: median < 2 ms" holds none 'd["received"] and d["median"] < 2'

check "hosts_delay 5 2 starts" hosts_delay 5 2
rtt delay 200 0.5
counts="{\"a\": $(hosts_delayed a), \"b\": $(hosts_delayed b)}"
echo "delay: datagrams queued to the shims: $counts"
check "5 +- 2 ms: all 200 echoed" holds delay 'd["received"] + d["late"] == 200'
check "5 +- 2 ms: median in [8, 14] ms" holds delay 'd["received"] and 8 <= d["median"] <= 14'
check "5 +- 2 ms: min >= 5.5 ms" holds delay 'd["received"] and d["min"] >= 2 * (5 - 2) - 0.5'
check "5 +- 2 ms: jitter seen (p90 - p10 >= 2 ms)" holds delay 'd["received"] and d["p90"] - d["p10"] >= 2'
check "5 +- 2 ms: b's rule queued the 200 requests, a's the 200 echoes" holds delay \
  'n["b"] == 200 and n["a"] == 200'
counts='{}'

# The stop: a request held for 1 s at b must come through when the shims stop.
check "hosts_delay 1000 0 starts" hosts_delay 1000 0
on_host a "$py" "$tmp/ping.py" 10.231.0.2 7000 1 5 > "$tmp/stop.json" &
ping_pid=$!
for _ in $(seq 150); do  # until b's shim holds the request
  [ "$(hosts_delayed b)" -eq 1 ] && break
  sleep 0.02
done
check "stop: b's shim holds the request" test "$(hosts_delayed b)" -eq 1
sleep 0.2  # so it has been held 0.2 s at least
check "hosts_delay_off: the shims exit 0" hosts_delay_off
wait "$ping_pid"
"$py" -c "import json; d = json.load(open('$tmp/stop.json')); print('stop: received %d, rtt %s ms' % (d['received'], '%.1f' % d['min'] if d['received'] else '-'))"
check "stop: the held request is accepted at the stop, not dropped" holds stop 'd["received"] == 1'
check "stop: ... held until the stop, then at once, not after its 1 s (rtt 200-950 ms)" holds stop \
  'd["received"] and 200 <= d["min"] < 950'

check "hosts_delay 5 2 starts again" hosts_delay 5 2
hosts_loss 10
rtt lossy 200 0.2
counts="{\"a\": $(hosts_delayed a), \"b\": $(hosts_delayed b), \"da\": $(hosts_dropped a), \"db\": $(hosts_dropped b)}"
echo "delay+loss: queued to the shims and dropped by the loss rules: $counts"
check "5 +- 2 ms, 10 % loss: the loss is seen (5-40 % of the round trips)" holds lossy \
  '10 <= d["lost"] <= 80'
check "5 +- 2 ms, 10 % loss: every lost round trip is a loss rule's drop" holds lossy \
  'd["lost"] - d["late"] == n["da"] + n["db"]'
check "5 +- 2 ms, 10 % loss: no dropped datagram delayed (b queued 200 - b's drops, a b's echoes - a's)" \
  holds lossy 'n["b"] == 200 - n["db"] and n["a"] == 200 - n["db"] - n["da"]'
check "5 +- 2 ms, 10 % loss: the survivors' median in [8, 14] ms" holds lossy \
  'd["received"] and 8 <= d["median"] <= 14'
counts='{}'

echo "delay_test: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
