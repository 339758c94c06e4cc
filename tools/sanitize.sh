#!/usr/bin/env bash
# Memory and undefined-behaviour checks of the package: its unit tests and small runs of the
# elastic solid, the bonded layer with damage and the 2D mould, serial, on 2 MPI ranks and
# on 2 OpenMP threads.  Any report fails it.
#   bash tools/sanitize.sh              AddressSanitizer (with its leak check) +
#                                       UndefinedBehaviorSanitizer: a separate build in
#                                       build-sanitize/ (~40 min cold)
#   bash tools/sanitize.sh --valgrind   valgrind memcheck: a portable build in build-valgrind/
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

mode=${1:-asan}
sph_soil_install_packages
if [ "$mode" = --valgrind ]; then
  if ! command -v valgrind >/dev/null; then
    sudo=""
    [ "$(id -u)" = 0 ] || sudo=sudo
    $sudo apt-get install -y -qq --no-install-recommends valgrind
  fi
  # valgrind does not know AVX-512: a portable build of its own
  build=${SPH_SOIL_VALGRIND_BUILD:-$sph_soil_root/build-valgrind}
  # configured every time (cheap when nothing changed), so a tree built before a new target
  # was added knows it
  cmake -S "$sph_soil_root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSPH_SOIL_NATIVE=OFF
  cmake --build "$build" -j "$sph_soil_jobs" --target lmp sph_soil_unit_tests sph_soil_api_tests
  # Open MPI's own start-up is not ours to report: its suppressions and ours for PMIx
  # (tools/valgrind.supp), and no leak check (the ASan mode checks leaks)
  check=(valgrind -q --error-exitcode=99 --leak-check=no --track-origins=yes
         --suppressions=/usr/share/openmpi/openmpi-valgrind.supp
         --suppressions=$sph_soil_root/tools/valgrind.supp)
  small="-var resolution 4"
else
  build=${SPH_SOIL_SANITIZE_BUILD:-$sph_soil_root/build-sanitize}
  cmake -S "$sph_soil_root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSPH_SOIL_SANITIZE=ON
  cmake --build "$build" -j "$sph_soil_jobs" --target lmp sph_soil_unit_tests sph_soil_api_tests
  # leaks are checked too; Open MPI's own start-up allocations are suppressed (tools/lsan.supp)
  export ASAN_OPTIONS=detect_leaks=1:fast_unwind_on_malloc=0:abort_on_error=1:halt_on_error=1
  export LSAN_OPTIONS=suppressions=$sph_soil_root/tools/lsan.supp:print_suppressions=0
  # Open MPI is built without frame pointers (hence the slow unwinder) and unloads its
  # components at exit: either would hide their names from the suppressions
  export OMPI_MCA_mca_base_component_disable_dlclose=1
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  check=()
  small="-var resolution 5"
fi

echo "== unit tests"
"${check[@]}" "$build/tests/sph_soil_unit_tests" --gtest_brief=1
echo "== interface tests"
OMP_NUM_THREADS=1 "${check[@]}" "$build/tests/sph_soil_api_tests" --gtest_brief=1

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
run() {
  echo "== $*"
  "$@" -log none -screen none -nocite
}
ex="$sph_soil_root/examples"
lmp=("${check[@]}" "$build/lmp")
mpi=(mpirun -np 2 --oversubscribe)
run "${lmp[@]}" -in "$ex/layer/in.layer" -var damage yes -var strain 2e-3 -var ramp 0.002 -var settle 0.0005
run "${lmp[@]}" -in "$ex/desiccation/in.desiccation2d" -var dx 1e-3 -var ramp 0.002 -var settle 0.0005 -var strain 0.005 -var images no -var dumps no
run "${mpi[@]}" "${lmp[@]}" -in "$ex/desiccation/in.desiccation2d" -var dx 1e-3 -var ramp 0.002 -var settle 0.0005 -var strain 0.005 -var images no -var dumps no
run "${lmp[@]}" -in "$ex/drying/in.drying" -var h 0.004 -var hours 1 -var every 5 -var dumps no
run "${mpi[@]}" "${lmp[@]}" -in "$ex/drying/in.drying" -var h 0.004 -var hours 1 -var every 5 -var dumps no
run "${lmp[@]}" -in "$ex/drying/in.drying" -var h 0.004 -var hours 1 -var every 5 -var dumps no -var nonlocal 3.2e-3
run "${mpi[@]}" "${lmp[@]}" -in "$ex/drying/in.drying" -var h 0.004 -var hours 1 -var every 5 -var dumps yes -var nonlocal 3.2e-3
run "${lmp[@]}" -in "$ex/plate/in.plate" $small -var periods 0.02
run "${lmp[@]}" -in "$ex/plate/in.plate" $small -var periods 0.01 -var dim 3 -var clamp rigid
run "${lmp[@]}" -sf omp -pk omp 2 -in "$ex/plate/in.plate" $small -var periods 0.02
echo "sanitizer run clean ($mode)"
