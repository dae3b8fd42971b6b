#!/usr/bin/env bash
# One command from a fresh Debian 12 machine: install what is missing, build, then
#   demo  - run the main multi-process demo and print its summary
#   test  - run the tests that take hostile input under ASan + UBSan (scripts/sanitize.sh),
#           then the whole test suite
set -euo pipefail
mode=${1:-demo}
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
bash scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2
case "$mode" in
  demo)
    # A private network namespace keeps the multicast traffic on this host (root only);
    # without root the run uses the host's loopback multicast with ttl=0.
    netns=()
    [ "$(id -u)" -eq 0 ] && netns=(--netns)
    build/bin/aerocosim run scenarios/rc_tracking.yaml --out "runs/demo-$(date +%Y%m%d-%H%M%S)" "${netns[@]}"
    ;;
  test)
    # The sanitizer build and its tests first (scripts/sanitize.sh: it links the math libraries
    # of the Release build above), then the whole suite.
    bash scripts/sanitize.sh
    cd build && ctest --output-on-failure -j2 --timeout 900
    ;;
  *)
    echo "bootstrap: unknown mode '$mode' (use demo or test)" >&2
    exit 2
    ;;
esac
