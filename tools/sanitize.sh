#!/usr/bin/env bash
# AddressSanitizer and UndefinedBehaviorSanitizer run: a separate build (build-sanitize/)
# of LAMMPS with the package, its unit tests, and small runs of the elastic solid, the
# bonded layer with damage and the 2D mould, on 1 and 2 MPI ranks.  Any report fails it.
#   bash tools/sanitize.sh
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

sph_soil_install_packages
build=${SPH_SOIL_SANITIZE_BUILD:-$sph_soil_root/build-sanitize}
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$sph_soil_root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSPH_SOIL_SANITIZE=ON
fi
cmake --build "$build" -j "$sph_soil_jobs" --target lmp sph_soil_unit_tests

# Open MPI's own allocations at start-up are not ours to report: leak checks stay off
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:halt_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

echo "== unit tests"
"$build/tests/sph_soil_unit_tests"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
run() {
  echo "== $*"
  "$@" -log none -screen none -nocite
}
ex="$sph_soil_root/examples"
run "$build/lmp" -in "$ex/layer/in.layer" -var damage yes -var strain 2e-3 -var ramp 0.004 -var settle 0.001
run "$build/lmp" -in "$ex/desiccation/in.desiccation2d" -var dx 1e-3 -var ramp 0.004 -var settle 0.001 -var strain 0.005
run mpirun -np 2 --oversubscribe "$build/lmp" -in "$ex/desiccation/in.desiccation2d" -var dx 1e-3 -var ramp 0.004 -var settle 0.001 -var strain 0.005
run "$build/lmp" -in "$ex/plate/in.plate" -var resolution 5 -var periods 0.1
run "$build/lmp" -in "$ex/plate/in.plate" -var resolution 5 -var periods 0.05 -var dim 3 -var clamp rigid
run "$build/lmp" -sf omp -pk omp 2 -in "$ex/plate/in.plate" -var resolution 5 -var periods 0.05
echo "sanitizer run clean"
