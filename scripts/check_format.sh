#!/usr/bin/env bash
# Fails, naming the files, where a C++ source of the repository differs from what .clang-format
# makes of it. Fix with: clang-format -i FILE... (or this script with --fix, for every file).
#   scripts/check_format.sh [--fix] [SOURCE_DIR]
set -euo pipefail
fix=0
[ "${1:-}" = --fix ] && { fix=1; shift; }
cd "${1:-$(dirname "$0")/..}"
command -v clang-format > /dev/null || { echo "check_format: clang-format is missing (scripts/setup.sh installs it)" >&2; exit 1; }
# The repository's own C++ (generated headers live in build trees; examples/cpp_controller included).
mapfile -t files < <(find cosim models controller integrators plant sensors logger vehicles tools tests bench examples \
                       \( -name '*.h' -o -name '*.cpp' \) -type f | sort)
if [ "$fix" = 1 ]; then
  clang-format -i "${files[@]}"
  echo "check_format: formatted ${#files[@]} files"
  exit 0
fi
bad=()
for f in "${files[@]}"; do
  clang-format --dry-run -Werror "$f" > /dev/null 2>&1 || bad+=("$f")
done
if [ ${#bad[@]} -gt 0 ]; then
  echo "check_format: ${#bad[@]} of ${#files[@]} files are not as .clang-format makes them:" >&2
  printf '  %s\n' "${bad[@]}" >&2
  echo "fix: clang-format -i ${bad[*]:0:3}${bad[3]:+ ...}   (or scripts/check_format.sh --fix)" >&2
  exit 1
fi
echo "check_format: ${#files[@]} files formatted"
