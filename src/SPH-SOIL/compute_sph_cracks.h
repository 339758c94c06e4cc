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
  int across;             // the horizontal axis across the length in 3D; -1 in 2D
  double bin_width;       // 0: the pair style's particle spacing
  double threshold;       // cracked share of a cell's particles that makes it cracked
  double open_share;      // share of its strength lost that makes a particle cracked
  double min_depth;       // a run of columns cracked at the top is a crack from this depth
  double min_piece;       // a piece counts from a slice of the layer this long; < 0: a bin
  double lo, hi;          // reference extent of the group along the length
  double bottom, top;     // and in height
  double side;            // its lower reference extent across (3D)
  int ncolumns, nrows;    // cells of the reference configuration: columns x rows
  int nlanes;             // and lanes across the width, each a bin wide (1 in 2D)
  int max_cracks;
  // per cell, PER_CELL sums: lane_cells of columns x lanes x rows, cells of columns x rows
  // (each column's cells summed over its lanes, all of the width)
  std::vector<double> local_cells, lane_cells, cells;
  std::vector<int> cluster;          // per cell: its cluster of cracked cells or piece, or -1
  std::vector<int> cluster_depth;    // per cluster: rows it reaches down from the top
  std::vector<int> pending;          // cells still to visit while labelling
  std::vector<double> positions;     // of the cracks counted
  std::vector<double> gaps;          // between neighbouring cracks
  struct Crack {
    double position;    // the middle of its run of columns cracked at the top
    int depth;          // rows its cluster reaches down from the top
    bool interior;      // touches neither end column
  };
  std::vector<Crack> found;    // along one lane, as deep as asked
  std::vector<class FixSPHDamage *> damage_fixes;
  int nmax;                 // atoms strength_lost has room for
  double *strength_lost;    // per atom: the share of its strength it has lost
  bigint counted_step;

  void find_extent();
  void count();
  double lost_share(int) const;
  bool cracked_cell(const std::vector<double> &, int) const;
  void label_clusters(const std::vector<double> &, int);
  void find_cracks(int, int);
  int count_pieces(double, int &);
  template <typename Member, typename Visit> void fill_cluster(int, int, Member, Visit);
  void find_damage_fixes();
  int column_of(double) const;
  int row_of(double) const;
  int lane_of(double) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
