# shellcheck shell=bash
# Test hosts on one machine: source this inside tests/netns-run (a private network namespace).
#
#   hosts_up a=10.231.0.1 b=10.231.0.2 c=10.231.0.3   # one network namespace per host
#   on_host a CMD [ARG...]                           # runs CMD on host a (its network, its /dev/shm)
#   on_host_bg a CMD [ARG...]                        # the same in the background; $! is its pid
#   hosts_loss 10                                    # every host drops 10 % of the UDP it receives
#   hosts_delay 5 2                                  # every host's UDP input waits 5 +- 2 ms
#   hosts_delay_off                                  # ends the delay (shims stopped, their counts shown)
#   hosts_down                                       # stops what hosts_up started (also on EXIT)
#
# Each host is a network namespace and a mount namespace with its own tmpfs /dev/shm (so Fast DDS
# shared memory cannot join two hosts), held open by a `sleep` this script starts. Its only
# interfaces are lo and eth0, one end of a veth pair whose other end is a port of the bridge
# upwash-br in the namespace that sourced this (netns-run's private one). Addresses come from the
# test range 10.231.0.0/24 (docs/PROTOCOL.md, "Several hosts"): nothing here routes anywhere
# else, and the machine's own eth0 is in another namespace altogether.
#
# Loss is an nftables rule on each host's input from eth0 (`meta l4proto udp numgen random mod
# 100 < P drop`), so every link between hosts loses P % of the datagrams in each direction, and a
# host's own loopback nothing; this kernel has no netem. (On output, a dropped datagram fails the
# sender's sendto with EPERM: not what a lossy link does.)
#
# Delay (hosts_delay D J) needs UPWASH_TEST_DELAY, the path of upwash-test-delay (tests/tools,
# nfq_delay.c; the build's $<TARGET_FILE:upwash-test-delay>). Without netem, each host's UDP input
# from eth0 goes through NFQUEUE to one such program running inside that host, which accepts each
# datagram D +- J ms (uniform) after it arrives; with jitter, datagrams can overtake each other.
# Delay is on input only, like loss, so a link A -> B gets D once (at B) and a round trip A -> B ->
# A gets it twice. This kernel has no nftables `queue` expression (CONFIG_NFT_QUEUE off), so the
# rule is iptables' NFQUEUE target (x_tables, through nft_compat) in the security table: its input
# hook (priority 150 with iptables-nft, 50 with iptables-legacy) runs after the loss table's
# (priority 0; lower runs first), so a datagram the loss rule drops is never delayed. The rule
# has no `bypass`: the shim is started and has bound its queue (it says "ready") before the rule
# goes in, and if it died the host would receive no UDP at all rather than silently undelayed UDP.
# Its kernel queue holds at most 8192 datagrams per host (beyond, dropped). IPv4 and IPv6 alike
# (iptables and ip6tables).

declare -A UPWASH_HOST_PID=()
declare -A UPWASH_DELAY_PID=() UPWASH_DELAY_QUEUE=() UPWASH_DELAY_LOG=()
UPWASH_DELAY_DIR=""

hosts_up() {
  ip link add upwash-br type bridge
  ip link set upwash-br up
  local spec name addr pid i=0
  for spec in "$@"; do
    name="${spec%%=*}"; addr="${spec#*=}"; i=$((i + 1))
    # The holder: its own network and mount namespaces, a private /dev/shm, then sleep.
    unshare --net --mount --propagation private -- bash -c \
      'mount -t tmpfs -o mode=1777,size=256m upwash-host-shm /dev/shm && exec sleep 100000' &
    pid=$!
    for _ in $(seq 100); do  # until the namespace exists (the mount has been made)
      [ "$(readlink "/proc/$pid/ns/net")" != "$(readlink /proc/self/ns/net)" ] && \
        nsenter -t "$pid" -m -- mountpoint -q /dev/shm 2>/dev/null && break
      sleep 0.02
    done
    UPWASH_HOST_PID[$name]=$pid
    ip link add "uh$i" type veth peer name eth0 netns "$pid"
    ip link set "uh$i" master upwash-br up
    nsenter -t "$pid" -n -- ip link set lo up
    nsenter -t "$pid" -n -- ip addr add "$addr/24" dev eth0
    nsenter -t "$pid" -n -- ip link set eth0 up
  done
  trap hosts_down EXIT
}

on_host() {
  local name="$1"; shift
  nsenter -t "${UPWASH_HOST_PID[$name]}" -n -m -- "$@"
}

on_host_bg() {
  local name="$1"; shift
  nsenter -t "${UPWASH_HOST_PID[$name]}" -n -m -- "$@" &
}

hosts_loss() {
  local percent="$1" name
  for name in "${!UPWASH_HOST_PID[@]}"; do
    on_host "$name" nft -f - <<EOF
table inet upwash_loss {
  chain in {
    type filter hook input priority 0;
    iifname "eth0" meta l4proto udp numgen random mod 100 < $percent counter drop
  }
}
EOF
  done
}

# hosts_dropped NAME: how many datagrams host NAME's loss rule has dropped.
hosts_dropped() {
  on_host "$1" nft list chain inet upwash_loss in | sed -n 's/.*counter packets \([0-9]*\).*/\1/p'
}

# hosts_delay D J: every host's UDP input from eth0 waits D +- J ms (J <= D), each host through
# its own upwash-test-delay ($UPWASH_TEST_DELAY) on its own NFQUEUE queue (101, 102, ... in the
# hosts' name order; queue numbers are per network namespace anyway). Replaces an earlier delay.
hosts_delay() {
  local delay="$1" jitter="$2" bin="${UPWASH_TEST_DELAY:-}" name q=100 log ipt
  if [ ! -x "$bin" ]; then
    echo "hosts_delay: UPWASH_TEST_DELAY ('$bin') is not the path of upwash-test-delay" >&2
    return 1
  fi
  bin="$(realpath "$bin")"  # on_host starts in / (nsenter -m)
  hosts_delay_off || return 1
  [ -n "$UPWASH_DELAY_DIR" ] || UPWASH_DELAY_DIR="$(mktemp -d)"
  for name in $(printf '%s\n' "${!UPWASH_HOST_PID[@]}" | sort); do
    q=$((q + 1)); log="$UPWASH_DELAY_DIR/$name.log"
    on_host_bg "$name" "$bin" --queue "$q" --delay-ms "$delay" --jitter-ms "$jitter" 2> "$log"
    UPWASH_DELAY_PID[$name]=$!; UPWASH_DELAY_QUEUE[$name]=$q; UPWASH_DELAY_LOG[$name]=$log
    for _ in $(seq 250); do  # until it has bound the queue (it says so), at most 5 s
      grep -q ' ready' "$log" && break
      kill -0 "${UPWASH_DELAY_PID[$name]}" 2>/dev/null || break
      sleep 0.02
    done
    if ! grep -q ' ready' "$log"; then
      echo "hosts_delay: host $name: upwash-test-delay did not bind queue $q:" >&2
      cat "$log" >&2
      return 1
    fi
    for ipt in iptables ip6tables; do
      on_host "$name" "$ipt" -t security -A INPUT -i eth0 -p udp -j NFQUEUE --queue-num "$q" || return 1
    done
  done
}

# hosts_delayed NAME: how many datagrams host NAME's delay rule has queued to its shim since
# hosts_delay (the rule's counters, IPv4 and IPv6).
hosts_delayed() {
  local ipt
  for ipt in iptables ip6tables; do
    on_host "$1" "$ipt" -t security -L INPUT -v -x -n
  done | awk '$3 == "NFQUEUE" { n += $1 } END { print n + 0 }'
}

# hosts_delay_off: removes every host's delay rules, then stops the shims (SIGTERM: each accepts
# what it still holds) and prints their counts on stderr. Fails when a shim did not exit 0.
hosts_delay_off() {
  local name status rc=0 ipt
  for name in "${!UPWASH_DELAY_PID[@]}"; do
    for ipt in iptables ip6tables; do
      on_host "$name" "$ipt" -t security -D INPUT -i eth0 -p udp -j NFQUEUE \
        --queue-num "${UPWASH_DELAY_QUEUE[$name]}" 2>/dev/null
    done
  done
  for name in "${!UPWASH_DELAY_PID[@]}"; do kill -TERM "${UPWASH_DELAY_PID[$name]}" 2>/dev/null; done
  for name in "${!UPWASH_DELAY_PID[@]}"; do
    wait "${UPWASH_DELAY_PID[$name]}"; status=$?
    grep -v ' ready' "${UPWASH_DELAY_LOG[$name]}" | sed "s/^/host $name: /" >&2
    if [ "$status" -ne 0 ]; then
      echo "hosts_delay_off: host $name: upwash-test-delay exited $status" >&2
      rc=1
    fi
  done
  UPWASH_DELAY_PID=(); UPWASH_DELAY_QUEUE=(); UPWASH_DELAY_LOG=()
  return "$rc"
}

hosts_down() {
  local pid
  hosts_delay_off || true
  [ -n "$UPWASH_DELAY_DIR" ] && rm -rf "$UPWASH_DELAY_DIR"
  UPWASH_DELAY_DIR=""
  for pid in "${UPWASH_HOST_PID[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${UPWASH_HOST_PID[@]}"; do wait "$pid" 2>/dev/null || true; done
  UPWASH_HOST_PID=()
  ip link del upwash-br 2>/dev/null || true
}
