#!/usr/bin/env bash
# aerocosim_bus (python/aerocosim_bus, pure Python) speaks LCM's udpm datagrams as liblcm does,
# on a private bus (a network namespace with loopback multicast, or the host's loopback at a
# group of the test's own): a run's log with two messages longer than a datagram (LC03
# fragments) is
#  - published by Python and recorded by a liblcm listener (aerocosim-test-listener),
#  - published by liblcm (lcm-logplayer) and recorded by Python,
# both byte for byte, every message in order.
# Usage: python_bus_speaks_lcm.sh BIN_DIR PYTHON3 LISTENER
set -euo pipefail
bin=$1
python=$2
listener=$3
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
source "$here/netns_helpers.sh"
make_netns "aerocosim-pybus-$$"
export PYTHONPATH="$bin/../python"
fail() { echo "FAIL: $*"; exit 1; }
command -v lcm-logplayer > /dev/null || { echo "skipped: no lcm-logplayer (apt install liblcm-bin)"; exit 77; }

"$bin/aerocosim" run rc_tracking --inprocess --no-progress --set duration_s=0.2 --out "$work/run" > /dev/null 2>&1 ||
  fail "the run whose log is sent"
"$python" "$here/python_bus_peer.py" with-long-message "$work/run/log.lcm" "$work/sent.lcm"

# Python -> liblcm
"${netns_exec[@]}" "$listener" "$lcm_url" "$work/by_liblcm.lcm" 2> "$work/listener.txt" &
listener_pid=$!
for _ in $(seq 100); do grep -qs listening "$work/listener.txt" && break; sleep 0.05; done
inns "$python" "$here/python_bus_peer.py" publish "$lcm_url" "$work/sent.lcm" || fail "the Python publisher"
sleep 0.5
kill -INT "$listener_pid"
wait "$listener_pid" || true
"$python" "$here/events_equal.py" "$work/sent.lcm" "$work/by_liblcm.lcm" ||
  fail "liblcm did not hear what Python published, byte for byte"

# liblcm -> Python
"${netns_exec[@]}" "$python" "$here/python_bus_peer.py" listen "$lcm_url" "$work/by_python.lcm" 1.0 > "$work/peer.txt" &
peer_pid=$!
for _ in $(seq 100); do grep -qs listening "$work/peer.txt" && break; sleep 0.05; done
inns lcm-logplayer -s 0.5 -l "$lcm_url" "$work/sent.lcm" || fail "lcm-logplayer"
wait "$peer_pid" || fail "the Python listener"
cat "$work/peer.txt"
"$python" "$here/events_equal.py" "$work/sent.lcm" "$work/by_python.lcm" ||
  fail "Python did not hear what liblcm published, byte for byte"
echo "aerocosim_bus and liblcm hear each other byte for byte, long messages included"
