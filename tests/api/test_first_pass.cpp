/* ----------------------------------------------------------------------
   SPH-SOIL package for LAMMPS: SPH solid mechanics with tensile damage.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// The first pass's velocity gradients share their storage with the force pass's terms:
// pair sph/solid hands them out only between the first pass and the force pass, and a
// reader outside that window gets an error instead of the force terms.

#include "exceptions.h"
#include "force.h"
#include "input.h"
#include "lammps.h"
#include "pair_sph_solid.h"
#include "update.h"

#include "gtest/gtest.h"
#include <algorithm>
#include <cmath>
#include <mpi.h>

using LAMMPS_NS::LAMMPS;
using LAMMPS_NS::PairSPHSolid;

namespace {

class FirstPassLifetime : public ::testing::Test {
 protected:
  void SetUp() override
  {
    const char *args[] = {"first_pass", "-log", "none", "-screen", "none", "-nocite"};
    lmp = new LAMMPS(6, const_cast<char **>(args), MPI_COMM_WORLD);
    for (const char *line :
         {"units si", "atom_style sph/solid", "comm_modify vel yes", "atom_modify map array",
          "lattice sc 0.001", "region box block 0 6 0 6 0 6", "create_box 1 box",
          "create_atoms 1 box", "set group all mass 1.33e-6", "set group all sph/rho 1330",
          "pair_style sph/solid 0.001", "pair_coeff 1 1 4e6 0.2 1330",
          "fix advance all sph/solid", "velocity all create 1e-3 4928459", "timestep 1e-7"})
      lmp->input->one(line);
    pair = dynamic_cast<PairSPHSolid *>(lmp->force->pair);
  }
  void TearDown() override { delete lmp; }

  LAMMPS *lmp = nullptr;
  PairSPHSolid *pair = nullptr;
};

TEST_F(FirstPassLifetime, GradientOfTheStepBeforeTheForcePass)
{
  ASSERT_NE(pair, nullptr);
  lmp->input->one("run 1");
  // the first pass of the next step, as fix sph/solid's pre_force runs it
  lmp->update->ntimestep++;
  pair->compute_velocity_gradient();
  const double *const *gradients = pair->velocity_gradients();
  ASSERT_NE(gradients, nullptr);
  // a random velocity field has a non-zero gradient somewhere
  double largest = 0.0;
  for (int k = 0; k < 9; k++) largest = std::max(largest, std::fabs(gradients[0][k]));
  EXPECT_GT(largest, 0.0);
  lmp->update->ntimestep--;
}

TEST_F(FirstPassLifetime, ErrorAfterTheForcePass)
{
  ASSERT_NE(pair, nullptr);
  lmp->input->one("run 1");
  // run 1 ended with a force pass: the rows hold its terms now
  EXPECT_THROW(pair->velocity_gradients(), LAMMPS_NS::LAMMPSException);
}

TEST_F(FirstPassLifetime, ErrorBeforeTheFirstPassOfTheStep)
{
  ASSERT_NE(pair, nullptr);
  lmp->input->one("run 1");
  pair->compute_velocity_gradient();
  lmp->update->ntimestep++;
  EXPECT_THROW(pair->velocity_gradients(), LAMMPS_NS::LAMMPSException);
  lmp->update->ntimestep--;
}

}    // namespace

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  const int failed = RUN_ALL_TESTS();
  MPI_Finalize();
  return failed;
}
