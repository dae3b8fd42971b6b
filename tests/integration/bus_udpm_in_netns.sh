#!/usr/bin/env bash
# The bus's udpm checks (test_bus_udpm) in a private network namespace: garbage datagrams and a
# failing handler must neither throw through liblcm nor make it abort (ringbuffer assert).
set -euo pipefail
exe=$1
here=$(dirname "$0")
. "$here/netns_helpers.sh"
make_netns aerocosim-busudpm-$$
inns "$exe"
