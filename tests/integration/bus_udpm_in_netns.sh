#!/usr/bin/env bash
# The bus's udpm checks (test_bus_udpm) in a private network namespace (or on the host's
# loopback multicast, on a group and port of their own): garbage datagrams and a
# failing handler must neither throw through liblcm nor make it abort (ringbuffer assert).
set -euo pipefail
exe=$1
here=$(dirname "$0")
. "$here/netns_helpers.sh"
make_netns aerocosim-busudpm-$$
AEROCOSIM_TEST_UDPM_URL="udpm://$lcm_group:$lcm_port?ttl=0" inns "$exe"
