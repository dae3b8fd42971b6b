# Sourced by the integration scripts that run on the host's loopback multicast: a group and port
# of this test's own ($url; LCM's default ttl is 0, so nothing leaves the host), a work
# directory ($work), and on exit every process of the test's bus killed and the directory gone.
# fail MESSAGE ends the test; left says whether a process of the test's bus is still running.
work=$(mktemp -d)
url="udpm://239.255.$((RANDOM % 200 + 20)).$((RANDOM % 200 + 20)):$((RANDOM % 20000 + 30000))"
cleanup() { pkill -KILL -f "lcm-url $url" 2> /dev/null || true; rm -rf "$work"; }
trap cleanup EXIT
fail() { echo "FAIL: $*"; exit 1; }
left() { pgrep -f "lcm-url $url" > /dev/null; }
