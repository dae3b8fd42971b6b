#!/usr/bin/env bash
# The README's recipes as a newcomer types them: every line of its "Using it" block, in order,
# from a clean directory that holds only what a clone and its build have (build/, scenarios/,
# examples/), each line finding what an earlier one made; runs made shorter
# (readme_recipes.py). In a private network namespace with loopback multicast where one can be
# made (the host's loopback otherwise, ttl=0).
# Usage: readme_recipes_run_in_order.sh BUILD_DIR SOURCE_DIR PYTHON3
set -euo pipefail
build=$1
source_dir=$2
python=$3
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
source "$here/netns_helpers.sh"
make_netns "aerocosim-readme-$$"
fail() { echo "FAIL: $*"; exit 1; }
# `python3` in a recipe is the one the build found (Debian's, with numpy), as on a fresh machine.
PATH="$(dirname "$python"):$PATH"
ln -s "$build" "$work/build"
ln -s "$source_dir/scenarios" "$work/scenarios"
ln -s "$source_dir/examples" "$work/examples"
"$python" "$here/readme_recipes.py" "$source_dir/README.md" > "$work/recipes.sh"
count=$(wc -l < "$work/recipes.sh")
[ "$count" -ge 30 ] || fail "only $count recipes found in the README"
n=0
while IFS= read -r line; do
  n=$((n + 1))
  echo "[$n/$count] $line"
  start=$(date +%s%N)
  if ! (cd "$work" && inns bash -c "$line") < /dev/null > "$work/out.txt" 2>&1; then
    tail -30 "$work/out.txt"
    fail "README recipe $n of $count exits with an error: $line"
  fi
  echo "    ok, $((($(date +%s%N) - start) / 1000000)) ms"
done < "$work/recipes.sh"
echo "all $count README recipes ran in order from a clean directory"
