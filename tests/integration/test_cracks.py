"""compute sph/cracks on synthetic damage fields whose cracks are known: counted exactly."""

import numpy as np
import pytest

LAYER = """
units si
atom_style sph/solid
atom_modify map array
comm_modify vel yes
dimension {dim}
boundary s s {zb}
lattice {lattice} 0.001 origin 0.5 0.5 {oz}
region box block 0 40 0 {ny} {zrange}
create_box 1 box
create_atoms 1 box
set group all mass {mass}
set group all sph/rho 1330
pair_style sph/solid 0.001
pair_coeff * * 4e6 0.2 1330 4000 0.1
fix integrate all sph/solid
{extra}
compute cracks all sph/cracks {keywords}
thermo_style custom step c_cracks[*]
{outputs}
"""

ROWS = 8    # particles through the thickness
LANES = 5   # in 3D, particles across the width
NVALUES = 18


def measure(dim, columns_and_depths, debonded_columns=(), keywords="", cells=(), extra="",
            damage_value=1.0, fix_cracked=False, outputs="", lifted_columns=(), lanes=(),
            lane_cells=()):
    """Cracks of given depths (rows from the top) in given columns of a 40-column layer,
    columns whose bottom row is cracked, and single cells (column, row from the top), all
    given the damage damage_value, and whole columns lifted by 0.3 of a spacing; returns
    the compute's vector and array, and with fix_cracked the cracked particles that fix
    sph/damage "damage" of extra counts and the compute's per-atom share of strength lost of
    the particles given damage; outputs: commands after the compute; lanes (3D): cracks of
    given depths in one lane only, (column, lane, rows from the top); lane_cells (3D): single
    cells of one lane, (column, lane, row from the top)."""
    from lammps import lammps
    lmp = lammps(cmdargs=["-screen", "none", "-log", "none", "-nocite"])
    if dim == 2:
        text = LAYER.format(dim=2, zb="p", lattice="sq", oz=0.0, ny=ROWS, zrange="-0.5 0.5",
                            mass=1330e-6, keywords=keywords, extra=extra, outputs=outputs)
    else:
        text = LAYER.format(dim=3, zb="s", lattice="sc", oz=0.5, ny=LANES, zrange=f"0 {ROWS}",
                            mass=1330e-9, keywords=keywords, extra=extra, outputs=outputs)
    lmp.commands_string(text)
    n = lmp.extract_global("nlocal")
    x = lmp.numpy.extract_atom("x", nelem=n, dim=3)
    damage = lmp.numpy.extract_atom("damage", nelem=n)
    up = dim - 1
    column = np.rint((x[:, 0] - 0.0005) / 0.001).astype(int)
    row_from_top = ROWS - 1 - np.rint((x[:, up] - 0.0005) / 0.001).astype(int)
    for c, rows in columns_and_depths:
        damage[(column == c) & (row_from_top < rows)] = damage_value
    for c in debonded_columns:
        damage[(column == c) & (row_from_top == ROWS - 1)] = damage_value
    for c, r in cells:
        damage[(column == c) & (row_from_top == r)] = damage_value
    lane = np.rint((x[:, 1] - 0.0005) / 0.001).astype(int)
    for c, ln, rows in lanes:
        damage[(column == c) & (lane == ln) & (row_from_top < rows)] = damage_value
    for c, ln, r in lane_cells:
        damage[(column == c) & (lane == ln) & (row_from_top == r)] = damage_value
    for c in lifted_columns:
        x[column == c, up] += 0.3e-3
    lmp.command("run 0")
    vector = np.array([lmp.extract_compute("cracks", 0, 1)[k] for k in range(NVALUES)])
    array = lmp.numpy.extract_compute("cracks", 0, 2).copy()
    if not fix_cracked:
        lmp.close()
        return vector, array
    counted = lmp.extract_fix("damage", 0, 1, 2)
    damaged = damage > 0.0
    lost = lmp.numpy.extract_compute("cracks", 1, 1)[:n][damaged].copy()
    lmp.close()
    return vector, array, counted, lost


@pytest.mark.parametrize("dim", [2, 3])
def test_known_cracks_are_counted_exactly(dim):
    # through at column 10, a top crack 3 rows deep at 25, through over columns 32-33, the
    # base cracked under columns 0-2, and columns 2-3 and 38 lifted off it
    cracks = [(10, ROWS), (25, 3), (32, ROWS), (33, ROWS)]
    vector, array = measure(dim, cracks, debonded_columns=(0, 1, 2), lifted_columns=(2, 3, 38))
    positions = np.array([10.5, 25.5, 33.0]) * 1e-3    # reference x of the run's middle
    gaps = np.diff(positions)
    print(f"{dim}D: vector {vector}\narray {array[:4]}")
    assert vector[0] == 3                                        # cracks
    assert vector[1] == pytest.approx(0.040 / 4, rel=1e-12)      # length / pieces
    assert vector[4] == 2                                        # through the thickness
    assert vector[5] == pytest.approx(gaps.mean(), rel=1e-12)    # mean gap
    assert vector[6] == pytest.approx(gaps.std(), rel=1e-12)     # spread of the gaps
    assert vector[7] == pytest.approx(8e-3, rel=1e-12)     # columns 0-3, 10, 32, 33, 38
    assert vector[8] == pytest.approx(gaps.max(), rel=1e-12)     # longest gap
    assert vector[9] == pytest.approx(6e-3, rel=1e-12)     # cracked at the base: 0-2, 10, 32, 33
    assert vector[10] == pytest.approx(3e-3, rel=1e-12)    # lifted: 2, 3, 38
    assert np.allclose(array[:3, 0], positions, rtol=1e-12)
    assert np.allclose(array[:3, 1], [1.0, 3 / ROWS, 1.0])
    assert np.array_equal(array[:3, 2], [1.0, 0.0, 1.0])
    assert np.all(array[3:] == 0.0)
    # cracks straight across the width cross every lane alike: the count along the lanes
    # (values 12 to 16) is the whole width's
    assert vector[11] == 3 and vector[13] == 2
    assert vector[12] == pytest.approx(0.040 / 4, rel=1e-12)
    assert vector[14] == pytest.approx(gaps.mean(), rel=1e-12)
    assert vector[15] == pytest.approx(gaps.std(), rel=1e-12)
    # the through cracks cut the layer into columns 0-9, 11-31 and 34-39; the partial crack
    # and the cracked base leave each piece whole
    assert vector[16] == 3
    assert vector[17] == pytest.approx(6e-3, rel=1e-12)


@pytest.mark.parametrize("dim", [2, 3])
def test_pieces_are_what_the_cracks_cut_off(dim):
    """Through cracks at columns 10 and 13 cut a sliver of 2 columns between them: three
    pieces, the shortest 2 mm long, or two from `piece 3e-3` (a sliver holding less than a
    3 mm slice's particles is debris).  A cracked run along the base that meets a through
    crack cuts nothing more: the soil above it still touches its piece by faces.  The whole
    layer cracked is no piece at all."""
    vector, _ = measure(dim, [(10, ROWS), (13, ROWS)])
    assert vector[16] == 3
    assert vector[17] == pytest.approx(2e-3, rel=1e-12)
    vector, _ = measure(dim, [(10, ROWS), (13, ROWS)], keywords="piece 3e-3")
    assert vector[16] == 2
    assert vector[17] == pytest.approx(10e-3, rel=1e-12)    # columns 0-9
    # the sliver holds exactly a 2 mm slice's particles: it counts from piece 2e-3, not from
    # a slice 2.05 mm long (16 particles of 16.4 in 2D, 80 of 82 in 3D)
    vector, _ = measure(dim, [(10, ROWS), (13, ROWS)], keywords="piece 2e-3")
    assert vector[16] == 3
    vector, _ = measure(dim, [(10, ROWS), (13, ROWS)], keywords="piece 2.05e-3")
    assert vector[16] == 2
    vector, _ = measure(dim, [(20, ROWS)], debonded_columns=range(15, 26))
    assert vector[16] == 2
    vector, _ = measure(dim, [(c, ROWS) for c in range(40)])
    assert vector[16] == 0 and vector[17] == 0.0


def test_cracks_that_stop_short_of_a_side_or_pass_unlinked_leave_one_piece():
    """3D, 5 lanes: a crack through the thickness across lanes 0-3 only leaves the layer
    whole; so do two that pass each other, at column 20 across lanes 0-2 and at column 23
    across lanes 2-4, each lane counting one crack but lane 2 two.  Linked by cracked cells
    along lane 2 between them, they cut the layer in two.  A particle cut out by cracks
    around it (debris) is no piece."""
    partial = [(20, ln, ROWS) for ln in range(LANES - 1)]
    vector, _ = measure(3, [], lanes=partial)
    assert vector[11] == pytest.approx((LANES - 1) / LANES, rel=1e-12)
    assert vector[16] == 1
    passing = [(20, ln, ROWS) for ln in range(3)] + [(23, ln, ROWS) for ln in range(2, LANES)]
    vector, _ = measure(3, [], lanes=passing)
    assert vector[11] == pytest.approx((LANES + 1) / LANES, rel=1e-12)
    assert vector[16] == 1
    link = [(c, 2, r) for c in (21, 22) for r in range(ROWS)]
    vector, _ = measure(3, [], lanes=passing, lane_cells=link)
    assert vector[16] == 2
    # the top particle of column 30, lane 2 cut out by its 5 face neighbours below and beside
    around = [(29, 2, 0), (31, 2, 0), (30, 1, 0), (30, 3, 0), (30, 2, 1)]
    vector, _ = measure(3, [], lane_cells=around)
    assert vector[16] == 1
    vector, _ = measure(3, [], lane_cells=around, keywords="piece 0")
    assert vector[16] == 2
    assert vector[17] == pytest.approx(1e-3, rel=1e-12)


def test_a_crack_that_wanders_across_the_width_crosses_every_lane():
    """3D: a straight crack through column 5, and one that steps two columns sideways from
    lane to lane (columns 20, 22 ... 28): no whole-width column of the second is cracked in
    more than one of its 5 lanes, so the whole width counts one crack; along each lane there
    are two, 15, 17 ... 23 mm apart."""
    wandering = [(20 + 2 * ln, ln, ROWS) for ln in range(LANES)]
    vector, array = measure(3, [(5, ROWS)], lanes=wandering)
    gaps = np.array([15.0 + 2 * ln for ln in range(LANES)]) * 1e-3
    assert vector[0] == 1 and vector[4] == 1
    assert array[0, 0] == pytest.approx(5.5e-3, rel=1e-12)
    assert vector[11] == 2                                      # cracks along each lane
    assert vector[12] == pytest.approx(0.040 / 3, rel=1e-12)    # the length over 3 pieces
    assert vector[13] == 2                                      # both through, in every lane
    assert vector[14] == pytest.approx(gaps.mean(), rel=1e-12)
    assert vector[15] == pytest.approx(gaps.std(), rel=1e-12)
    # a crack 3 rows deep in lane 0 at column 33 touches, by an edge, one through the
    # thickness in lane 1 at column 34: in lane 0 it is as deep as that path, through
    vector, _ = measure(3, [(5, ROWS)], lanes=[(33, 0, 3), (34, 1, ROWS)])
    assert vector[0] == 1
    assert vector[11] == pytest.approx((2 + 2 + 1 + 1 + 1) / LANES, rel=1e-12)
    assert vector[13] == pytest.approx((2 + 2 + 1 + 1 + 1) / LANES, rel=1e-12)
    # alone, the crack 3 rows deep in one lane is a partial crack of that lane
    vector, _ = measure(3, [(5, ROWS)], lanes=[(33, 0, 3)])
    assert vector[11] == pytest.approx(6 / LANES, rel=1e-12)
    assert vector[13] == pytest.approx(5 / LANES, rel=1e-12)
    # cells that touch only by a corner join: the crack 3 rows deep in lane 0 at column 33
    # and, from the 4th row down, lane 1 at column 34 (whose top is intact, so no crack of
    # lane 1): lane 0's crack runs through
    below = [(34, 1, r) for r in range(3, ROWS)]
    vector, _ = measure(3, [(5, ROWS)], lanes=[(33, 0, 3)], lane_cells=below)
    assert vector[11] == pytest.approx(6 / LANES, rel=1e-12)
    assert vector[13] == pytest.approx(6 / LANES, rel=1e-12)


def test_the_gaps_along_lanes_are_pooled_over_the_lanes():
    """3D: straight cracks at columns 5 and 25 in every lane (gap 20 mm), and in lane 0 two
    more, at column 15 and at the end column 39: lane 0 has gaps of 10, 10 and 14 mm and
    three interior cracks, the others one gap of 20 mm and two.  The gaps are pooled (a mean
    of the lanes' means would read 18.3 mm), and the end crack splits nothing."""
    vector, _ = measure(3, [(5, ROWS), (25, ROWS)], lanes=[(15, 0, ROWS), (39, 0, ROWS)])
    gaps = np.array([10.0, 10.0, 14.0] + [20.0] * (LANES - 1)) * 1e-3
    assert vector[0] == 2
    assert vector[11] == pytest.approx((4 + 2 * (LANES - 1)) / LANES, rel=1e-12)
    assert vector[12] == pytest.approx(0.040 / ((3 + 2 * (LANES - 1)) / LANES + 1), rel=1e-12)
    assert vector[14] == pytest.approx(gaps.mean(), rel=1e-12)
    assert vector[15] == pytest.approx(gaps.std(), rel=1e-12)


def test_fix_ave_time_writes_every_crack_position(tmp_path):
    """The doc's recipe for the cracks' positions: fix ave/time, mode vector, gets the array's
    rows as the compute knows them once the layer is, not the one row it declares before."""
    out = tmp_path / "positions.txt"
    cracks = [(10, ROWS), (25, 3), (32, ROWS), (33, ROWS)]
    measure(2, cracks, outputs="fix positions all ave/time 1 1 1 c_cracks[1] c_cracks[2] "
                               f"c_cracks[3] mode vector file {out}")
    lines = [line.split() for line in open(out) if not line.startswith("#")]
    step, nrows = int(lines[0][0]), int(lines[0][1])
    rows = np.array(lines[1:1 + nrows], dtype=float)
    assert step == 0
    assert nrows == 40 // 2 + 1                      # at most one crack in two columns, plus one
    assert np.allclose(rows[:3, 1], np.array([10.5, 25.5, 33.0]) * 1e-3, rtol=1e-12)
    assert np.allclose(rows[:3, 2], [1.0, 3 / ROWS, 1.0])
    assert np.array_equal(rows[:3, 3], [1.0, 0.0, 1.0])
    assert np.all(rows[3:, 1:] == 0.0)


def test_cracks_at_the_ends_do_not_split_the_layer():
    vector, _ = measure(2, [(0, ROWS), (39, ROWS), (20, ROWS)])
    assert vector[0] == 3 and vector[4] == 3
    assert vector[1] == pytest.approx(0.040 / 2, rel=1e-12)    # one interior crack


@pytest.mark.parametrize("dim", [2, 3])
def test_cracks_shallower_than_the_depth_asked_are_not_counted(dim):
    # 1, 2, 3 and 8 rows deep (of 1 mm) at columns 5, 15, 25 and 35; from 2.5 mm the last two
    vector, array = measure(dim, [(5, 1), (15, 2), (25, 3), (35, ROWS)], keywords="depth 2.5e-3")
    assert vector[0] == 2 and vector[4] == 1
    assert np.allclose(array[:2, 0], [25.5e-3, 35.5e-3], rtol=1e-12)
    assert vector[5] == pytest.approx(10e-3, rel=1e-12)
    # a depth of exactly 2 rows counts the 2-row crack (the cells are 1 mm high)
    vector, _ = measure(dim, [(5, 1), (15, 2), (25, 3), (35, ROWS)], keywords="depth 2e-3")
    assert vector[0] == 3
    vector, _ = measure(dim, [(5, 1), (15, 2), (25, 3), (35, ROWS)])
    assert vector[0] == 4


@pytest.mark.parametrize("dim", [2, 3])
def test_a_crack_that_wanders_is_as_deep_as_its_path(dim):
    """A crack that steps a column sideways every few rows, as cracks do on a lattice: no
    column is cracked through, but its path of cracked cells (touching by sides or corners)
    reaches the bottom, so it runs through; beside it a crack 2 rows deep that ends in a
    branch of 2 more rows, diagonally, is 4 rows deep."""
    stair = [(10, r) for r in range(3)] + [(11, r) for r in range(3, 6)] + \
        [(12, r) for r in range(6, ROWS)]
    branch = [(25, 0), (25, 1), (26, 2), (27, 3)]
    vector, array = measure(dim, [], cells=stair + branch)
    assert vector[0] == 2
    assert vector[4] == 1
    assert np.allclose(array[:2, 0], [10.5e-3, 25.5e-3], rtol=1e-12)
    assert np.allclose(array[:2, 1], [1.0, 4 / ROWS])
    assert np.array_equal(array[:2, 2], [1.0, 0.0])
    # the stair cuts the layer in two: the intact cells on its two sides touch only by
    # corners (or edges) where it steps, and pieces join by faces; the branch cuts nothing
    assert vector[16] == 2
    # two cracks that do not touch stay apart, however close: columns 30 and 32
    vector, _ = measure(dim, [(30, 3), (32, ROWS)])
    assert vector[0] == 2 and vector[4] == 1


@pytest.mark.parametrize("model, counted", [("brittle", 2), ("softening", 1)])
def test_a_crack_band_is_cracked_once_it_has_lost_its_strength(model, counted):
    """A through crack at d = 1 counts under both models, one at d = 0.995 only under the
    paper's rule (d >= 0.99): under the crack band (G_f = 0.1 J/m^2, the default band of
    2.0 dx = 2 mm) it still carries 11 % of its strength,
    1 - (kappa - kappa_0) / (kappa_f - kappa_0) with
    kappa = kappa_f kappa_0 / (kappa_f - d (kappa_f - kappa_0)).  Fix sph/damage counts its
    cracked particles alike."""
    fix = ("fix damage all sph/damage model brittle" if model == "brittle"
           else "fix damage all sph/damage energy * 0.1")
    kappa0, kappa_f = 4000 / 4e6, 2 * 0.1 / 2.0e-3 / 4000
    kappa = kappa_f * kappa0 / (kappa_f - 0.995 * (kappa_f - kappa0))
    assert 1 - (kappa - kappa0) / (kappa_f - kappa0) == pytest.approx(0.11, abs=0.01)
    full, _, full_particles, full_lost = measure(2, [(10, ROWS)], extra=fix, fix_cracked=True)
    partial, _, partial_particles, partial_lost = measure(2, [(10, ROWS)], extra=fix,
                                                          damage_value=0.995, fix_cracked=True)
    assert full[0] == 1 and full_particles == ROWS
    assert full[0] + partial[0] == counted
    assert full_particles + partial_particles == counted * ROWS
    # the per-atom output: the share of strength lost, d itself under the paper's rule
    expected = 0.995 if model == "brittle" else (kappa - kappa0) / (kappa_f - kappa0)
    assert full_lost.size == ROWS and np.all(full_lost == 1.0)
    assert np.allclose(partial_lost, expected, rtol=1e-9), (partial_lost, expected)
    # open s: cracked from a share s of the strength lost, on both sides of the band's 0.89
    for share, count in ((0.85, 1), (0.9, counted - 1)):
        vector, _ = measure(2, [(10, ROWS)], extra=fix, damage_value=0.995,
                            keywords=f"open {share}")
        assert vector[0] == count, (share, vector[0])
