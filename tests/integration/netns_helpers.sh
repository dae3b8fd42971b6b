# Sourced by the integration scripts: a private network namespace with loopback multicast
# (traffic cannot leave it), removed on exit. Exits 77 (skipped) where none can be made.
# Usage: make_netns NAME; then `inns CMD...` runs CMD inside it.
make_netns() {
  ns=$1
  if [ "$(id -u)" -ne 0 ]; then echo "skipped: needs root for a network namespace"; exit 77; fi
  if ! ip netns add "$ns" 2>/dev/null; then echo "skipped: cannot create a network namespace here"; exit 77; fi
  trap 'ip netns del "$ns" 2>/dev/null || true; [ -n "${work:-}" ] && rm -rf "$work"' EXIT
  if ! { ip netns exec "$ns" ip link set lo up && ip netns exec "$ns" ip link set lo multicast on &&
         ip netns exec "$ns" ip route add 224.0.0.0/4 dev lo; }; then
    echo "skipped: cannot set up loopback multicast in a namespace"; exit 77
  fi
}
inns() { ip netns exec "$ns" "$@"; }
