#!/usr/bin/env bash
# AddressSanitizer + UndefinedBehaviorSanitizer over what takes hostile input: builds a separate
# tree (build-sanitize/, -DAEROCOSIM_SANITIZE=ON, -O0 -g) with only the targets those tests need,
# linking the pure-math and vehicle libraries of the Release tree (build/, built first if it is
# not) instead of compiling them again (see CMakeLists.txt), then runs the tests labelled
# `sanitize` (tests/CMakeLists.txt): the scenario/YAML, bus, lockstep and plant-component unit
# tests, the udpm garbage test, and one short multi-process run with the log readers on cut and
# corrupted logs. A sanitizer report in any process fails its test.
# Called by `bootstrap.sh test` (after the Release build); run it alone after scripts/setup.sh.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
dir=${AEROCOSIM_SANITIZE_DIR:-build-sanitize}
release=${AEROCOSIM_RELEASE_DIR:-build}
start=$(date +%s)
[ -f "$release/CMakeCache.txt" ] || cmake -S . -B "$release" -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$release" -j2 --target aerocosim_vehicles
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Debug -DAEROCOSIM_SANITIZE=ON -DAEROCOSIM_SANITIZE_REUSE="$root/$release" > /dev/null
cmake --build "$dir" -j2 --target sanitize_tests
built=$(date +%s)
(cd "$dir" && ctest -L sanitize --output-on-failure)
echo "sanitize: build $((built - start)) s, tests $(($(date +%s) - built)) s"
