#!/usr/bin/env bash
# The planar quadrotor was added as one folder per layer plus two lists: every file outside its
# folders that names it is the build list (cmake/vehicles.cmake), the registry
# (vehicles/builtin_vehicles.cpp), its scenario, or documentation. A file elsewhere that names it
# means the runtime, a host or a tool learnt about one vehicle: the seam leaked.
#   only_its_folders_name_it.sh SOURCE_DIR
set -euo pipefail
cd "$1"
vehicle=planar_quadrotor
allowed="^(models|controller|vehicles)/$vehicle/|^tests/(models|controller|vehicles)/$vehicle/|^scenarios/pq_[a-z_]*\.yaml$|^docs/|^README\.md$|^cmake/vehicles\.cmake$|^vehicles/builtin_vehicles\.cpp$"
naming=$(grep -rlI -e "$vehicle" -e "PlanarQuadrotor" --exclude-dir=.git --exclude-dir='build*' --exclude-dir=runs . |
         sed 's|^\./||' | sort)
leaks=$(echo "$naming" | grep -Ev "$allowed" || true)
outside=$(echo "$naming" | grep -Ev "^(models|controller|vehicles)/$vehicle/|^tests/(models|controller|vehicles)/$vehicle/|^docs/|^README\.md$" || true)
echo "files outside the vehicle's folders that name it:"
echo "$outside" | sed 's/^/  /'
if [ -n "$leaks" ]; then
  echo "FAIL: these name the planar quadrotor but are neither its folders, the build list nor the registry:" >&2
  echo "$leaks" | sed 's/^/  /' >&2
  exit 1
fi
for f in cmake/vehicles.cmake vehicles/builtin_vehicles.cpp; do
  grep -q "$vehicle" "$f" || { echo "FAIL: $f does not name $vehicle: is it registered?" >&2; exit 1; }
done
echo "ok: only the build list and the registry line"
