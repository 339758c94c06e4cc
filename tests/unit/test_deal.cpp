// Unit tests of the deal of a neighbour list's atoms to threads (sph_deal.h).

#include "sph_deal.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

using namespace LAMMPS_NS::SPHSoil;

namespace {

// a list as a half list sorted by bins holds it: the first atoms are the base's and the soil
// rows above it (kind 1), the rest soil; the pairs per atom vary as a half list's do
struct List {
  std::vector<int> ilist, numneigh;
  std::vector<unsigned char> kind;
};

List mould_like_list(int n, int nwall)
{
  List list;
  list.ilist.resize(n);
  list.numneigh.resize(n);
  list.kind.resize(n);
  for (int ii = 0; ii < n; ii++) {
    list.ilist[ii] = (ii * 7919) % n;    // the atoms' indices in some other order
    list.numneigh[list.ilist[ii]] = 5 + (ii * 37) % 41;
    list.kind[ii] = ii < nwall ? 1 : 0;
  }
  return list;
}

struct Deal {
  std::vector<int> thread, next, first, atoms;
};

Deal deal(const List &list, int nthreads)
{
  Deal d;
  deal_by_kind(static_cast<int>(list.ilist.size()), list.ilist.data(), list.numneigh.data(),
               list.kind.data(), nthreads, d.thread, d.next, d.first, d.atoms);
  return d;
}

}    // namespace

TEST(Deal, EveryAtomGoesToExactlyOneThread)
{
  const List list = mould_like_list(1000, 260);
  for (int nthreads : {1, 2, 3, 8}) {
    const Deal d = deal(list, nthreads);
    ASSERT_EQ(d.first.size(), (size_t) nthreads + 1);
    EXPECT_EQ(d.first.front(), 0);
    EXPECT_EQ(d.first.back(), 1000);
    EXPECT_TRUE(std::is_sorted(d.first.begin(), d.first.end()));
    std::vector<int> dealt = d.atoms, listed = list.ilist;
    std::sort(dealt.begin(), dealt.end());
    std::sort(listed.begin(), listed.end());
    EXPECT_EQ(dealt, listed);
  }
}

TEST(Deal, EachThreadTakesAnEqualShareOfEachKindsWork)
{
  // within one atom's work of an equal share, for each kind apart; an equal split of all
  // the pairs would give the first thread all of kind 1 (26 % of the atoms here)
  const List list = mould_like_list(1000, 260);
  std::vector<int> kind_of(1000);
  for (int ii = 0; ii < 1000; ii++) kind_of[list.ilist[ii]] = list.kind[ii];
  const int largest = 1 + *std::max_element(list.numneigh.begin(), list.numneigh.end());
  for (int nthreads : {2, 3, 8}) {
    const Deal d = deal(list, nthreads);
    int64_t total[2] = {0, 0};
    for (int ii = 0; ii < 1000; ii++) total[list.kind[ii]] += list.numneigh[list.ilist[ii]] + 1;
    for (int t = 0; t < nthreads; t++) {
      int64_t work[2] = {0, 0};
      for (int a = d.first[t]; a < d.first[t + 1]; a++)
        work[kind_of[d.atoms[a]]] += list.numneigh[d.atoms[a]] + 1;
      for (int k : {0, 1})
        EXPECT_LE(std::abs(work[k] * nthreads - total[k]), (int64_t) largest * nthreads)
            << "thread " << t << " of " << nthreads << ", kind " << k;
    }
  }
}

TEST(Deal, ThreadsRunTheirWallAtomsFirstAndEachKindInListOrder)
{
  const List list = mould_like_list(1000, 260);
  std::vector<int> position(1000), kind_of(1000);
  for (int ii = 0; ii < 1000; ii++) {
    position[list.ilist[ii]] = ii;
    kind_of[list.ilist[ii]] = list.kind[ii];
  }
  const Deal d = deal(list, 3);
  for (int t = 0; t < 3; t++)
    for (int a = d.first[t] + 1; a < d.first[t + 1]; a++) {
      const int before = d.atoms[a - 1], here = d.atoms[a];
      EXPECT_GE(kind_of[before], kind_of[here]);
      if (kind_of[before] == kind_of[here]) {
        EXPECT_LT(position[before], position[here]);
      }
    }
}

TEST(Deal, OneKindIsSplitIntoContiguousRangesOfTheList)
{
  // with no wall the deal is the split by pairs of earlier versions: thread t runs a range
  List list = mould_like_list(999, 0);
  const Deal d = deal(list, 4);
  for (int a = 0; a < 999; a++) EXPECT_EQ(d.atoms[a], list.ilist[a]);
  // and all of one kind 1 the same
  std::fill(list.kind.begin(), list.kind.end(), 1);
  const Deal all_wall = deal(list, 4);
  EXPECT_EQ(all_wall.atoms, d.atoms);
  EXPECT_EQ(all_wall.first, d.first);
}

TEST(Deal, MoreThreadsThanAtomsLeavesSomeIdle)
{
  const List list = mould_like_list(3, 1);
  const Deal d = deal(list, 8);
  EXPECT_EQ(d.first.back(), 3);
  int busy = 0;
  for (int t = 0; t < 8; t++) busy += d.first[t + 1] > d.first[t];
  EXPECT_LE(busy, 3);
  EXPECT_GE(busy, 2);
}
