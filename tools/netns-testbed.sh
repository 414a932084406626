#!/usr/bin/env bash
# A testbed of hosts on one machine: network namespaces PREFIX-h1..hN, each with an eth0 of
# address 10.231.0.I/24, joined by veth pairs to a bridge in a namespace of its own
# (PREFIX-br), so nothing touches the machine's own network. `deployment/two-hosts.yaml` and
# `three-hosts.yaml` run on it as they are: `tether deploy deployment/two-hosts.yaml`.
#
#   tools/netns-testbed.sh up N [--block-multicast]   create N hosts (root needed)
#   tools/netns-testbed.sh down N                      remove them (also when half made)
#   tools/netns-testbed.sh block-multicast N           drop multicast leaving each host
#
# The prefix is $TETHER_NETNS_PREFIX (default: tether). --block-multicast installs a tc BPF
# filter on every host's eth0 that drops IPv4 packets to 224.0.0.0/4 (tc netem and the
# gact action are not on every kernel; a direct-action classic BPF filter is).
set -euo pipefail
prefix=${TETHER_NETNS_PREFIX:-tether}
cmd=${1:-}
n=${2:-2}
case "$n" in '' | *[!0-9]*) echo "netns-testbed: N must be a number (got '$n')" >&2; exit 2 ;; esac

# ldh [12]; jeq 0x800 else pass; ldb [30] (first byte of the IPv4 destination);
# and 0xf0; jeq 224 -> return 2 (TC_ACT_SHOT) else return 0 (TC_ACT_OK)
drop_multicast='7,40 0 0 12,21 0 4 2048,48 0 0 30,84 0 0 240,21 0 1 224,6 0 0 2,6 0 0 0'

block() {
  for i in $(seq 1 "$n"); do
    tc -n "$prefix-h$i" qdisc replace dev eth0 clsact
    tc -n "$prefix-h$i" filter add dev eth0 egress bpf da bytecode "$drop_multicast"
  done
}

down() {
  for i in $(seq 1 "$n"); do ip netns del "$prefix-h$i" 2>/dev/null || true; done
  ip netns del "$prefix-br" 2>/dev/null || true
}

case "$cmd" in
  up)
    down
    trap 'down' ERR
    ip netns add "$prefix-br"
    ip -n "$prefix-br" link add br0 type bridge
    ip -n "$prefix-br" link set br0 up
    for i in $(seq 1 "$n"); do
      ns="$prefix-h$i"
      ip netns add "$ns"
      ip -n "$prefix-br" link add "p$i" type veth peer name eth0 netns "$ns"
      ip -n "$prefix-br" link set "p$i" master br0 up
      ip -n "$ns" addr add "10.231.0.$i/24" dev eth0
      ip -n "$ns" link set eth0 up
      ip -n "$ns" link set lo up
      # These hosts have no default route; a real machine's would carry discovery multicast.
      ip -n "$ns" route add 224.0.0.0/4 dev eth0
    done
    if [ "${3:-}" = "--block-multicast" ]; then block; fi
    trap - ERR
    echo "netns-testbed: $n hosts $prefix-h1..$prefix-h$n on 10.231.0.0/24"
    ;;
  down) down ;;
  block-multicast) block ;;
  *)
    echo "usage: $0 up N [--block-multicast] | down N | block-multicast N" >&2
    exit 2
    ;;
esac
