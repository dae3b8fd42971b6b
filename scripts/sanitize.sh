#!/usr/bin/env bash
# AddressSanitizer + UndefinedBehaviorSanitizer over what takes hostile input: builds a separate
# tree (build-sanitize/, -DAEROCOSIM_SANITIZE=ON, -O1 -g) with only the targets those tests need,
# then runs the tests labelled `sanitize` (tests/CMakeLists.txt): the scenario/YAML, bus, lockstep
# and plant-component unit tests, the udpm garbage test, and one short multi-process run with the
# log readers on cut and corrupted logs. A sanitizer report in any process fails its test.
# Called by `bootstrap.sh test`; run it alone after scripts/setup.sh.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
dir=${AEROCOSIM_SANITIZE_DIR:-build-sanitize}
start=$(date +%s)
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Debug -DAEROCOSIM_SANITIZE=ON > /dev/null
cmake --build "$dir" -j2 --target test_cosim test_bus_hostile test_plant test_bus_udpm \
  aerocosim aerocosim-plant aerocosim-sensor aerocosim-controller aerocosim-logger
built=$(date +%s)
(cd "$dir" && ctest -L sanitize --output-on-failure)
echo "sanitize: build $((built - start)) s, tests $(($(date +%s) - built)) s"
