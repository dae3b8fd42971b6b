#!/usr/bin/env bash
# The installed SDK (cmake/sdk.cmake): `cmake --install` into a temporary prefix, then
# examples/cpp_controller, a separate CMake project, finds it (find_package(aerocosim)), builds a
# controller of its own against it, and flies it in the C++ controller's place in real time, in
# lockstep (identical payloads) and in a sweep (external_controller_run.sh). First, any process
# built on processMain takes a component's place as it is: the shipped aerocosim-controller as
# --controller-cmd gives the payloads of the run without it, byte for byte.
# Usage: sdk_builds_a_controller.sh BUILD_DIR SOURCE_DIR CMAKE PYTHON3
set -euo pipefail
build=$1
source_dir=$2
cmake=$3
python=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
bin=$build/bin

run() {  # OUT FLAGS...
  local out=$1
  shift
  "$bin/aerocosim" run rc_hover --set duration_s=0.5 --netns --no-progress --out "$work/$out" "$@" > "$work/$out.txt" 2>&1 ||
    { cat "$work/$out.txt"; fail "the $out run failed"; }
}
run own
run as-command --controller-cmd "$bin/aerocosim-controller"
"$bin/aerocosim" diff "$work/own" "$work/as-command" || fail "aerocosim-controller as --controller-cmd changed the payloads"

"$cmake" --install "$build" --prefix "$work/prefix" > "$work/install.txt" 2>&1 || { cat "$work/install.txt"; fail "cmake --install"; }
for f in include/aerocosim/cosim/lockstep.h include/aerocosim/aerocosim/tick_t.hpp lib/cmake/aerocosim/aerocosimConfig.cmake; do
  [ -e "$work/prefix/$f" ] || fail "the install has no $f"
done
[ ! -e "$work/prefix/include/aerocosim/vehicles/pvtol_arm/cli" ] || fail "the tool's cli/ headers are in the SDK"
"$cmake" -S "$source_dir/examples/cpp_controller" -B "$work/example" -DCMAKE_PREFIX_PATH="$work/prefix" \
  > "$work/configure.txt" 2>&1 || { cat "$work/configure.txt"; fail "the example does not configure against the SDK"; }
"$cmake" --build "$work/example" -j2 > "$work/build.txt" 2>&1 || { cat "$work/build.txt"; fail "the example does not build"; }
"$work/example/hover_controller" --help | grep -q -- "--skip-one-in" || fail "the example's own options are not in its --help"
if "$work/example/hover_controller" > "$work/alone.txt" 2>&1; then fail "started alone, it did not refuse"; fi
grep -q "AEROCOSIM_SCENARIO" "$work/alone.txt" || { cat "$work/alone.txt"; fail "started alone, it does not say what it needs"; }
bash "$source_dir/tests/integration/external_controller_run.sh" "$bin" "$python" "$work/example/hover_controller"
echo "the SDK installs, a controller of its own builds against it and flies"
