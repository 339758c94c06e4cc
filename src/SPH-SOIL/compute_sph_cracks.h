/* -*- c++ -*- ----------------------------------------------------------
   SPH-SOIL package for LAMMPS: SPH solid mechanics with tensile damage.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(sph/cracks,ComputeSPHCracks);
// clang-format on
#else

#ifndef LMP_COMPUTE_SPH_CRACKS_H
#define LMP_COMPUTE_SPH_CRACKS_H

#include "compute.h"

#include <vector>

namespace LAMMPS_NS {

class ComputeSPHCracks : public Compute {
 public:
  ComputeSPHCracks(class LAMMPS *, int, char **);
  ~ComputeSPHCracks() override;

  void init() override;
  void compute_vector() override;
  void compute_array() override;
  void compute_peratom() override;
  int lock_length() override { return size_array_rows; }
  double memory_usage() override;

 private:
  int along;              // axis along the layer's length: 0 or 1
  int up;                 // vertical axis: z in 3D, y in 2D
  double bin_width;       // 0: the pair style's particle spacing
  double threshold;       // cracked share of a cell's particles that makes it cracked
  double open_share;      // share of its strength lost that makes a particle cracked
  double min_depth;       // a run of columns cracked at the top is a crack from this depth
  double lo, hi;          // reference extent of the group along the length
  double bottom, top;     // and in height
  int ncolumns, nrows;    // cells of the reference configuration: columns x rows
  int max_cracks;
  std::vector<double> local_cells, cells;
  std::vector<int> cluster;               // per cell: its cluster of cracked cells, or -1
  std::vector<int> cluster_depth;         // per cluster: rows it reaches down from the top
  std::vector<int> pending;               // cells still to visit while labelling
  std::vector<double> positions;          // of the cracks counted
  std::vector<class FixSPHDamage *> damage_fixes;
  int nmax;                               // atoms strength_lost has room for
  double *strength_lost;                  // per atom: the share of its strength it has lost
  bigint counted_step;

  void find_extent();
  void count();
  double lost_share(int) const;
  bool cracked_cell(int, int) const;
  void label_clusters();
  void find_damage_fixes();
  int column_of(double) const;
  int row_of(double) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
