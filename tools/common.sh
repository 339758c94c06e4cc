# Shared steps of the README's commands (sourced, not run).
# SPH_SOIL_BUILD: build folder (default <clone>/build); SPH_SOIL_JOBS: parallel jobs.

sph_soil_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
sph_soil_build=${SPH_SOIL_BUILD:-$sph_soil_root/build}
sph_soil_jobs=${SPH_SOIL_JOBS:-$(nproc)}

# Debian 12 packages for building LAMMPS with the package, running it under MPI, the tests
# (GoogleTest, pytest, NumPy, SciPy, clang-format for the sources' format) and the plots
# (matplotlib).
sph_soil_packages=(
  build-essential cmake ccache dpkg-dev xz-utils
  libopenmpi-dev openmpi-bin libeigen3-dev
  libpng-dev libjpeg-dev zlib1g-dev
  libgtest-dev libgmock-dev googletest libyaml-dev pkg-config clang-format
  python3 python3-dev python3-numpy python3-scipy python3-pytest python3-matplotlib
)

sph_soil_install_packages() {
  local missing=()
  for p in "${sph_soil_packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "Installing Debian packages: ${missing[*]}"
  local sudo=""
  [ "$(id -u)" = 0 ] || sudo=sudo
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

sph_soil_build() {
  # configure once (fetches LAMMPS into the cache if needed), then build incrementally
  if [ ! -f "$sph_soil_build/CMakeCache.txt" ]; then
    # tuned for the CPU it runs on (AVX2/AVX-512 SIMD in the pair loops); a portable build
    # is the CMake default
    cmake -S "$sph_soil_root" -B "$sph_soil_build" -DCMAKE_BUILD_TYPE=Release -DSPH_SOIL_NATIVE=ON "$@"
  fi
  cmake --build "$sph_soil_build" -j "$sph_soil_jobs"
}

# Open MPI refuses to start as root without these
if [ "$(id -u)" = 0 ]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi

# material files of the package, found by pair_coeff ... file <name> from any folder
export LAMMPS_POTENTIALS=${LAMMPS_POTENTIALS:-$sph_soil_root/potentials}
