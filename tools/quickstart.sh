#!/usr/bin/env bash
# From a fresh Debian 12 machine to a running main job: install the Debian packages, fetch
# LAMMPS 4Feb2025, build it with the SPH-SOIL package, run the main example.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

sph_soil_install_packages
sph_soil_build

# the main job: the paper's 4 mm mould drying to 5 % shrinkage, at the coarse default
example=${SPH_SOIL_EXAMPLE:-desiccation}
out="$sph_soil_root/examples/$example/out"
mkdir -p "$out"
ranks=$(nproc)
echo "Running examples/$example/in.$example on $ranks MPI ranks (output in $out) ..."
cd "$out"
mpirun -np "$ranks" --oversubscribe "$sph_soil_build/lmp" -in "../in.$example" -log log.lammps
echo
echo "Done.  LAMMPS with SPH-SOIL: $sph_soil_build/lmp"
echo "Output of the run in $out:"
echo "  log.lammps   thermo: shrinkage, cracks, spacing, damaged fraction, tip uplift"
echo "  cracks.dat   the same measures over time"
echo "  crack_positions.dat   each crack's position, depth and whether it runs through"
echo "  soil.dump    particles with damage, stress and displacement (opens in OVITO)"
echo "  top_*.png, side_*.png   damage on the top surface and a side view, start/middle/end"
