# shellcheck shell=bash
# Test hosts on one machine: source this inside tests/netns-run (a private network namespace).
#
#   hosts_up a=10.231.0.1 b=10.231.0.2 c=10.231.0.3   # one network namespace per host
#   on_host a CMD [ARG...]                           # runs CMD on host a (its network, its /dev/shm)
#   on_host_bg a CMD [ARG...]                        # the same in the background; $! is its pid
#   hosts_loss 10                                    # every host drops 10 % of the UDP it receives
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

declare -A UPWASH_HOST_PID=()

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

hosts_down() {
  local pid
  for pid in "${UPWASH_HOST_PID[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${UPWASH_HOST_PID[@]}"; do wait "$pid" 2>/dev/null || true; done
  UPWASH_HOST_PID=()
  ip link del upwash-br 2>/dev/null || true
}
