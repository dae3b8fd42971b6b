# Sourced by the integration scripts: a private network namespace with loopback multicast
# (traffic cannot leave it), removed on exit. Where none can be made (not root, an unprivileged
# container, a chroot), the same fallback as `aerocosim run --netns`: the host's loopback
# multicast on a group and port of this test's own (ttl=0: never off the host), said in one line.
# Usage: make_netns NAME; then `inns CMD...` runs CMD inside it (or on the host), "${netns_exec[@]}"
# prefixes a command that must be exec'd directly (so $! is the program itself), and every
# program the test starts is given the test's bus: $lcm_url (or $lcm_group and $lcm_port).
netns_cleanup() {  # never fails (under set -e a failing command would end the trap early)
  if [ -n "${ns:-}" ]; then ip netns del "$ns" 2> /dev/null || true; fi
  if [ -n "${work:-}" ]; then rm -rf "$work"; fi
}
make_netns() {
  ns=$1
  trap netns_cleanup EXIT
  lcm_group=239.255.76.67
  lcm_port=7667
  local why=""
  if [ "$(id -u)" -ne 0 ]; then
    why="not root"
  elif ! ip netns add "$ns" 2> /dev/null; then
    why="ip netns add failed"
  elif ! { ip netns exec "$ns" ip link set lo up && ip netns exec "$ns" ip link set lo multicast on &&
           ip netns exec "$ns" ip route add 224.0.0.0/4 dev lo; }; then
    why="cannot set up loopback multicast in $ns"
  fi
  if [ -z "$why" ]; then
    netns_exec=(ip netns exec "$ns")
  else
    [ "$why" = "not root" ] || [ "$why" = "ip netns add failed" ] || ip netns del "$ns" 2> /dev/null
    ns=""
    netns_exec=()
    lcm_group=239.255.$((RANDOM % 200 + 20)).$((RANDOM % 200 + 20))
    lcm_port=$((RANDOM % 20000 + 30000))
    echo "no private network namespace ($why); using this host's loopback multicast at $lcm_group:$lcm_port"
  fi
  lcm_url="udpm://$lcm_group:$lcm_port?ttl=0&recv_buf_size=4194304"
}
inns() { "${netns_exec[@]}" "$@"; }
