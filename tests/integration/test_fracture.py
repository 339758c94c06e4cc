"""Fracture that converges: the crack band of fix sph/damage against its fracture energy on
a bar pulled apart at three resolutions, the paper's brittle rule whose energy scales with
the particle spacing, and cracks that cut the pair interactions."""

import itertools
import os
import sys

import numpy as np
import pytest

from conftest import EXAMPLES, MOVING_BLOCK
from sphsoil.lammps_output import last_frame, thermo_runs

BAR = EXAMPLES / "bar" / "in.bar"
E, NU, SIGMA_T = 4.0e6, 0.2, 4.0e3    # the paper's soil
WEAK = 3900.0                          # the bar's weak layer
G_F = 0.1                              # the bar's fracture energy (J/m^2)
SECTION = 4                            # particles across each side of the bar
RESOLUTIONS = (1e-3, 0.5e-3, 0.25e-3)


def pull(lmp_run, dx, **variables):
    folder = lmp_run.workdir / f"dx{dx:g}-{'-'.join(f'{k}{v}' for k, v in variables.items())}"
    folder.mkdir()
    lmp_run(BAR, variables=dict(dx=dx, out=folder, **variables), log=f"{folder}/log.lammps")
    t = thermo_runs(folder / "log.lammps")[0]
    area = (SECTION * dx) ** 2
    kinetic = t["KinEng"] - t["KinEng"][0]
    # what the grips did less what the bar stores and its motion: the energy dissipated
    dissipated = t["v_work"] - t["PotEng"] - kinetic
    return {"t": t, "area": area, "dissipated": dissipated[-1] / area,
            "model": t["f_damage[4]"][-1] / area,
            "kinetic": np.max(kinetic[5:] / np.maximum(t["v_work"][5:], 1e-30)),
            "cracked": t["f_damage[3]"][-1]}


def post_peak_elongations(t, fractions=(0.7, 0.5, 0.3)):
    """Elongation at which the stress has fallen to each fraction of its peak."""
    sigma, elong = t["v_sigma"], t["v_elong"]
    peak = sigma.argmax()
    out = []
    for q in fractions:
        after = np.where((np.arange(len(sigma)) > peak) & (sigma < q * sigma[peak]))[0]
        out.append(elong[after[0]] if len(after) else np.nan)
    return np.array(out)


@pytest.fixture(scope="module")
def crack_band_bars(tmp_path_factory):
    from conftest import LammpsRun
    run = LammpsRun(tmp_path_factory.mktemp("bars"))
    return {dx: pull(run, dx) for dx in RESOLUTIONS}


def test_crack_band_peak_at_the_strength(crack_band_bars):
    for dx, r in crack_band_bars.items():
        peak = r["t"]["v_sigma"].max()
        print(f"dx {dx:g}: peak {peak:.1f} Pa")
        assert peak == pytest.approx(WEAK, rel=0.01)    # the soil's own 4000 Pa lies 2.6 % above


def test_crack_band_energy_is_the_same_at_every_resolution(crack_band_bars):
    """The crack band's purpose: the energy a crack takes does not depend on the particle
    spacing (the brittle rule's halves with dx, test below)."""
    energies = []
    for dx, r in crack_band_bars.items():
        print(f"dx {dx:g}: dissipated {r['dissipated']:.4f} J/m^2 (crack band's own account "
              f"{r['model']:.4f}), G_f {G_F}, kinetic/work {r['kinetic']:.2e}, "
              f"cracked particles {r['cracked']:.0f}")
        assert r["kinetic"] < 0.01, "the pull is not quasi-static"
        # broken through: the bar no longer carries load
        assert abs(r["t"]["v_sigma"][-1]) < 0.05 * WEAK
        energies.append(r["dissipated"])
    assert max(energies) / min(energies) < 1.05


def test_crack_band_dissipates_the_fracture_energy_at_every_resolution(crack_band_bars):
    """Under the default cut through the crack opens to the end, between the two weaker
    layers that bound the bar's middle plane, and softens both (band 2.0 dx)."""
    for dx, r in crack_band_bars.items():
        print(f"dx {dx:g}: dissipated {r['dissipated'] / G_F:.3f} G_f, still stored "
              f"{r['t']['PotEng'][-1] / r['area'] / G_F:.3f} G_f")
    for dx, r in crack_band_bars.items():
        assert r["dissipated"] == pytest.approx(G_F, rel=0.05), dx


def softening_law_elongations(peak, fractions=(0.7, 0.5, 0.3)):
    """The grips' elongation at each fraction q of the peak under the linear law: the
    24 mm between the grips stretched elastically at q times the peak, plus the crack's
    opening (1 - q) w_c, with w_c = 2 G_f / sigma_t of the weak layers."""
    between_grips = 0.024
    q = np.array(fractions)
    return q * peak * between_grips / E + (1 - q) * 2 * G_F / WEAK


def test_crack_band_post_peak_curve_follows_the_softening_law(crack_band_bars):
    for dx, r in crack_band_bars.items():
        e = post_peak_elongations(r["t"])
        theory = softening_law_elongations(r["t"]["v_sigma"].max())
        print(f"dx {dx:g}: elongation at 70/50/30 % of the peak {1e6 * e} um, the linear "
              f"law's {1e6 * theory} um")
        assert np.allclose(e, theory, rtol=0.05), dx


@pytest.mark.xfail(strict=True, raises=AssertionError, reason="at 30 % of the peak the bar "
                   "at dx = 0.25 mm has stretched 42.5 um, 5.3 % short of dx = 1 mm's 44.9 "
                   "(the linear law's 42.9: the coarse bar is the farther from it; "
                   "doc/fracture.md, issue 10)")
def test_crack_band_post_peak_curves_agree_across_resolutions(crack_band_bars):
    curves = {dx: post_peak_elongations(r["t"]) for dx, r in crack_band_bars.items()}
    for dx, e in curves.items():
        print(f"dx {dx:g}: elongation at 70/50/30 % of the peak {1e6 * e} um")
    reference = curves[RESOLUTIONS[0]]
    for dx, e in curves.items():
        assert np.allclose(e, reference, rtol=0.05), dx


def test_brittle_rule_energy_scales_with_the_spacing(lmp_run):
    """The paper's rule takes away the elastic energy of the particles that fail: a band of
    a few particles, so an energy per crack area proportional to dx (the pathology the crack
    band removes), and far below a drying soil's fracture energy."""
    energies = {}
    for dx in RESOLUTIONS[:2]:
        r = pull(lmp_run, dx, model="brittle", time=0.04)
        energies[dx] = r["model"]
        print(f"brittle dx {dx:g}: energy per crack area {r['model']:.5f} J/m^2, "
              f"cracked particles {r['cracked']:.0f}")
    assert energies[RESOLUTIONS[1]] / energies[RESOLUTIONS[0]] == pytest.approx(0.5, rel=0.2)
    assert energies[RESOLUTIONS[0]] < 0.1 * G_F


def test_crack_speed_delays_the_softening_and_never_the_strength(lmp_run):
    """fix sph/damage's speed v bounds the softening, d growing by at most v dt / l_c a step
    past the damage at which a particle carries its strength (the unit test checks the
    steps), so the stress a particle carries never passes its strength (checked here on the
    bar's peak, which stays the unbounded bar's within 0.2 %). On the bar at
    dx = 1 mm: at 1 m/s, faster than its crack, it peaks and dissipates as the unbounded bar
    (G_f within 5 %); at 0.1 m/s, slower, particles stay cracking for tens of outputs, the
    bar holds its peak longer (down to 70 % of it at 39.4 against 30.3 um of elongation),
    and takes G_f within 5 % or more. Its peak stays the unbounded bar's, where a bound on the damage
    alone let it pass the strength by 24 % and take twice G_f."""
    free = pull(lmp_run, 1e-3, time=0.04)
    free_70 = post_peak_elongations(free["t"])[0]
    for speed in (1.0, 0.1):
        r = pull(lmp_run, 1e-3, time=0.04, crack=speed)
        t = r["t"]
        outputs = int(np.sum(t["f_damage[5]"] > 0))
        at_70 = post_peak_elongations(t)[0]
        print(f"crack speed {speed} m/s: peak {t['v_sigma'].max():.1f} Pa (unbounded "
              f"{free['t']['v_sigma'].max():.1f}), dissipated {r['dissipated'] / G_F:.3f} G_f, "
              f"cracking at {outputs} outputs, 70 % of the peak at {1e6 * at_70:.1f} um "
              f"(unbounded {1e6 * free_70:.1f})")
        assert t["v_sigma"].max() == pytest.approx(free["t"]["v_sigma"].max(), rel=2e-3)
        assert abs(t["v_sigma"][-1]) < 0.05 * WEAK, "the bar is not broken"
        assert outputs > 0 and t["f_damage[5]"][-1] == 0
        assert free["t"]["f_damage[5]"].max() == 0
        if speed == 1.0:
            assert r["dissipated"] == pytest.approx(G_F, rel=0.05)
        else:
            assert outputs >= 10
            assert r["dissipated"] > 0.95 * G_F
            assert at_70 > free_70 + 5e-6


def test_broken_bar_pulled_on_dissipates_nothing_more(lmp_run):
    """Once the crack is open the bar carries nothing, so pulling its pieces further apart
    does no work and softens nothing: both accounts of the energy stay where they are.
    Under cut through a cracked particle sees the opening past its own cut, and its current
    volume grows with it; a band account per current volume grew by 6 % of G_f over the last
    half of this pull, while the grips did no work."""
    r = pull(lmp_run, 1e-3, time=0.12)
    t, area = r["t"], r["area"]
    sigma = t["v_sigma"]
    half = len(sigma) // 2
    assert np.all(np.abs(sigma[half:]) < 0.01 * WEAK), "the bar is not broken by mid-pull"
    balance = (t["v_work"] - t["PotEng"] - (t["KinEng"] - t["KinEng"][0])) / area
    band = t["f_damage[4]"] / area
    print(f"over the last half of the pull: grips' balance {balance[half]:.5f} -> "
          f"{balance[-1]:.5f}, the band's account {band[half]:.5f} -> {band[-1]:.5f} J/m^2")
    assert balance[-1] - balance[half] == pytest.approx(0.0, abs=0.005 * G_F)
    assert band[-1] - band[half] == pytest.approx(0.0, abs=0.005 * G_F)


def test_fixed_split_dissipates_the_fracture_energy(lmp_run):
    """Under split fixed the bar's crack fixes its frame on the pull's axis and opens across
    it by the band's law, whatever the lateral constraint: the fix's own account, summed over
    the planes of each frame, is G_f per crack area (within 2 %; an account that missed a
    plane, or counted one twice, would not be, nor was it while the split damaged the
    effective stress: 1.052 G_f, its Poisson tension cracking 16 second planes). The grips'
    balance holds that and the artificial viscosity's share of the waves the crack sends
    out, which is positive: 1.049 G_f at dx = 1 mm (1.031 with the viscosity off)."""
    r = pull(lmp_run, 1e-3, split="fixed")
    t = r["t"]
    print(f"split fixed: peak {t['v_sigma'].max():.1f} Pa, dissipated {r['dissipated'] / G_F:.3f} "
          f"G_f, the fix's account {r['model'] / G_F:.3f} G_f, kinetic/work {r['kinetic']:.2e}")
    assert t["v_sigma"].max() == pytest.approx(WEAK, rel=0.01)
    assert abs(t["v_sigma"][-1]) < 0.05 * WEAK, "the bar is not broken"
    assert r["kinetic"] < 0.01
    assert r["model"] == pytest.approx(G_F, rel=0.02)
    assert r["model"] < r["dissipated"] < 1.1 * G_F


# --- cracks that cut pairs: a cracked layer in a stressed block, forces from one pass ----

CRACKED_BLOCK = """
units si
atom_style sph/solid
atom_modify map array
comm_modify vel yes
dimension {dim}
boundary s p p
lattice {lattice} 0.001 origin 0.5 0.5 {oz}
region box block 0 20 0 6 {zrange}
create_box 1 box
create_atoms 1 box
set group all mass {mass}
set group all sph/rho 1330
pair_style sph/solid 0.001
pair_coeff * * 4e6 0.2 1330 4000 0.1
neighbor 0.0003 bin
fix integrate all sph/solid
fix damage all sph/damage cut {cut}
"""


def traction_across_crack(dim, cut, sigma, cracked=True, nprocs=1):
    """Force on the half x > 10 mm of a block with a uniform effective stress sigma_xx and
    (cracked) a fully damaged layer at x = 10.5 mm, per unit area: the traction the layer
    passes on."""
    from lammps import lammps
    lmp = lammps(cmdargs=["-screen", "none", "-log", "none", "-nocite"])
    lmp.commands_string(CRACKED_BLOCK.format(
        dim=dim, lattice="sc" if dim == 3 else "sq", oz=0.5 if dim == 3 else 0.0,
        zrange="0 6" if dim == 3 else "-0.5 0.5", cut=cut,
        mass=1330 * 1e-9 if dim == 3 else 1330 * 1e-6))
    n = lmp.extract_global("nlocal")
    stress = lmp.numpy.extract_atom("smd_stress", nelem=n, dim=6)
    damage = lmp.numpy.extract_atom("damage", nelem=n)
    x = lmp.numpy.extract_atom("x", nelem=n, dim=3)
    stress[:, 0] = sigma
    if cracked:
        damage[np.abs(x[:, 0] - 0.0105) < 1e-6] = 1.0
    lmp.command("run 0")
    f = lmp.numpy.extract_atom("f", nelem=n, dim=3)
    force = f[x[:, 0] > 0.010, 0].sum()
    lmp.close()
    return force / (36e-6 if dim == 3 else 6e-3)    # the 6 x 6 (or 6) mm cross-section


@pytest.mark.parametrize("rule", ["yes", "through"])
@pytest.mark.parametrize("dim", [3, 2])
def test_open_crack_carries_no_tension(dim, rule):
    intact = traction_across_crack(dim, rule, SIGMA_T, cracked=False)
    assert intact == pytest.approx(-SIGMA_T, rel=1e-6)
    cut = traction_across_crack(dim, rule, SIGMA_T)
    uncut = traction_across_crack(dim, "no", SIGMA_T)
    print(f"{dim}D: a cracked layer passes on {cut / intact:.2e} of the intact traction when "
          f"cracks cut pairs, {uncut / intact:.3f} when they do not")
    assert abs(cut / intact) < 0.01
    assert uncut / intact > 0.3    # the pathology: damage per particle alone leaves half


@pytest.mark.parametrize("rule", ["yes", "through"])
@pytest.mark.parametrize("dim", [3, 2])
def test_closed_crack_carries_compression(dim, rule):
    intact = traction_across_crack(dim, rule, -SIGMA_T, cracked=False)
    cracked = traction_across_crack(dim, rule, -SIGMA_T)
    print(f"{dim}D: a closed cracked layer passes on {cracked / intact:.4f} of the compression")
    assert cracked / intact == pytest.approx(1.0, abs=0.05)


def test_fixes_that_cut_pairs_agree_on_cut_through(lmp_run):
    script = CRACKED_BLOCK.format(dim=2, lattice="sq", oz=0.0, zrange="-0.5 0.5", cut="yes",
                                  mass=1330 * 1e-6)
    script = script.replace("fix damage all sph/damage cut yes",
                            "region left block EDGE 0.01 EDGE EDGE EDGE EDGE units box\n"
                            "group left region left\ngroup right subtract all left\n"
                            "fix damage right sph/damage cut yes\n"
                            "fix damage2 left sph/damage cut through\nrun 0")
    output = lmp_run.script(script, expect_error=True)
    assert "must all give cut through, or none" in output


# --- the nonlocal onset: a loaded band over a weaker-loaded base, one step ----------------

LOADED_BAND = """
units si
atom_style sph/solid
atom_modify map array
comm_modify vel yes cutoff 0.004
dimension {dim}
boundary p s p
lattice {lattice} 0.0005 origin 0.5 0.5 {oz}
region box block 0 16 0 24 {zrange}
create_box 1 box
create_atoms 1 box
set group all mass {mass}
set group all sph/rho 1330
pair_style sph/solid 0.0005
pair_coeff * * 4e6 0.2 1330 4000 0.1
neighbor 0.00015 bin
fix integrate all sph/solid
fix damage all sph/damage {onset}
timestep 1e-7
"""
BAND_BOTTOM = 0.006    # the band loaded past the strength: y from 6 to 12 mm, the top free
ONSET_RADIUS = 0.002


def band_damage(dim, nonlocal_radius, model=""):
    """Damage after one step of a block whose top 6 mm carry sigma_xx = 1.2 sigma_t and the
    6 mm below 0.5 sigma_t; the y of each particle."""
    from lammps import lammps
    lmp = lammps(cmdargs=["-screen", "none", "-log", "none", "-nocite"])
    lmp.commands_string(LOADED_BAND.format(
        dim=dim, lattice="sc" if dim == 3 else "sq", oz=0.5 if dim == 3 else 0.0,
        zrange="0 8" if dim == 3 else "-0.5 0.5",
        mass=1330 * 0.5e-3 ** 3 if dim == 3 else 1330 * 0.5e-3 ** 2,
        onset=model + (f" nonlocal {nonlocal_radius}" if nonlocal_radius else "")))
    n = lmp.extract_global("nlocal")
    stress = lmp.numpy.extract_atom("smd_stress", nelem=n, dim=6)
    x = lmp.numpy.extract_atom("x", nelem=n, dim=3)
    y = x[:, 1].copy()
    stress[:, 0] = np.where(y > BAND_BOTTOM, 1.2 * SIGMA_T, 0.5 * SIGMA_T)
    lmp.command("run 1")
    damage = lmp.numpy.extract_atom("damage", nelem=n).copy()
    y = lmp.numpy.extract_atom("x", nelem=n, dim=3)[:, 1].copy()
    lmp.close()
    return y, damage


@pytest.mark.parametrize("model", ["", "model brittle"])
@pytest.mark.parametrize("dim", [2, 3])
def test_nonlocal_onset_waits_for_a_loaded_volume(dim, model):
    """Every particle of the band is loaded past its strength. Under the local rule all of
    them start to crack; with the nonlocal onset only those whose whole radius R lies in the
    band (averaged stress 1.2 sigma_t exactly, the free top included: the average is over
    the material there is), and not the band's lowest row, half of whose radius lies in the
    base at 0.5 sigma_t. The same for the crack band and for the paper's brittle rule."""
    y, local = band_damage(dim, 0.0, model)
    band = y > BAND_BOTTOM
    assert np.all(local[band] > 0.0) and np.all(local[~band] == 0.0)
    y, damage = band_damage(dim, ONSET_RADIUS, model)
    deep = y > BAND_BOTTOM + ONSET_RADIUS
    lowest = band & (y < BAND_BOTTOM + 0.0005)
    print(f"{dim}D {model or 'crack band'}: {np.count_nonzero(damage > 0)} particles start to crack of "
          f"{np.count_nonzero(band)} loaded past the strength; {np.count_nonzero(deep)} lie "
          f"a radius inside the band")
    assert np.all(damage[deep] > 0.0)
    assert np.all(damage[lowest] == 0.0)
    assert np.all(damage[~band] == 0.0)
    # a particle that has started goes on by its own strain: the same damage as the local rule
    assert np.allclose(damage[deep], local[deep], rtol=1e-12)


# --- fixed cracks (fix sph/damage split fixed) ----------------------------------------------

# the moving block of test_mpi.py, cracked by a low strength, its cracks fixed
FIXED_CRACKS = ("fix damage soil sph/damage strength 1 1000 energy 1 1e-3 "
                "split fixed @RETENTION@ friction @FRICTION@")
FIXED_CRACK_BLOCK = MOVING_BLOCK.replace("@PAIR_EXTRA@", "").replace("${damage}", FIXED_CRACKS) + """
compute         s soil property/atom sxx syy szz sxy sxz syz &
                sxx_eff syy_eff szz_eff sxy_eff sxz_eff syz_eff damage
dump            out soil custom 200 final.dump id c_s[*] f_damage[*]
dump_modify     out sort id format float %.17g
run             200
"""


def crack_openings(local, damage, lame, p_wave, youngs):
    """The openings e_k >= 0 across the cracked planes of a frame, from the complementarity
    that doc/fix_sph_damage.rst states: an open plane (e_k > 0) carries its secant's
    (1 - d) E / d e_k, which equals sigma_eff_kk - lambda sum e - 2 G e_k; a shut one (e_k = 0)
    carries no tension. Solved by trying every set of open planes with a linear solve, not
    by the package's sweeps."""
    cracked = [k for k in range(3) if damage[k] > 0.0]
    for count in range(len(cracked), -1, -1):
        for subset in itertools.combinations(cracked, count):
            e = np.zeros(3)
            if subset:
                a = np.full((count, count), lame)
                for i, k in enumerate(subset):
                    secant = 0.0 if damage[k] >= 1.0 else (1.0 - damage[k]) * youngs / damage[k]
                    a[i, i] = p_wave + secant
                e[list(subset)] = np.linalg.solve(a, [local[k, k] for k in subset])
            if np.any(e < 0.0):
                continue
            shut = [k for k in cracked if k not in subset]
            if all(local[k, k] - lame * e.sum() <= 0.0 for k in shut):
                return e
    raise AssertionError("no set of open planes satisfies the complementarity")


def carried_by_fixed_cracks(effective, frames, retention, friction, dim=3, youngs=4e6,
                            poisson=0.2):
    """The carried stress of doc/fix_sph_damage.rst's split fixed, written apart from the
    package: per atom, the effective stress in the frame (n1, n2, n1 x n2), the openings'
    strains taken off it (sigma_ll - lambda sum e - 2 G e_l); between two planes the shear
    that both let through, each plane of damage d letting through tau - d ((1 - beta) tau -
    h), h the part of (1 - beta) tau its faces hold by friction, |h| <= mu p with p the
    pressure across it (0 when open); back to the lab."""
    lame = youngs * poisson / ((1 + poisson) * (1 - 2 * poisson))
    shear = youngs / (2 * (1 + poisson))
    out = np.empty_like(effective)
    for a, (s, f) in enumerate(zip(effective, frames)):
        if not np.any(f[6:9] > 0.0):    # no crack yet: no frame
            out[a] = s
            continue
        sigma = np.array([[s[0], s[3], s[4]], [s[3], s[1], s[5]], [s[4], s[5], s[2]]])
        n = np.array([f[0:3], f[3:6], np.cross(f[0:3], f[3:6])])
        local = n @ sigma @ n.T
        damage = np.where(np.arange(3) < dim, f[6:9], 0.0)
        e = crack_openings(local, damage, lame, lame + 2 * shear, youngs)
        carried = local.copy()
        carried[np.diag_indices(3)] = np.diag(local) - lame * e.sum() - 2 * shear * e
        pressure = np.maximum(-np.diag(carried), 0.0)
        for p, q in ((0, 1), (0, 2), (1, 2)):
            tau = local[p, q]
            let_through = []
            for k in (p, q):
                sliding = (1.0 - retention) * tau
                grip = friction * pressure[k]
                let_through.append(tau - damage[k] * (sliding - np.clip(sliding, -grip, grip)))
            carried[p, q] = carried[q, p] = min(let_through, key=abs)
        carried = n.T @ carried @ n
        out[a] = [carried[0, 0], carried[1, 1], carried[2, 2], carried[0, 1], carried[0, 2],
                  carried[1, 2]]
    return out


@pytest.mark.parametrize("retention,friction", [(0.0, 0.0), (0.4, 0.0), (0.0, 0.6)])
def test_fixed_cracks_carry_the_stress_of_their_frames(lmp_run, retention, friction):
    """Under split fixed the stress a particle carries (the sxx ... syz outputs, the stress
    the pair uses) is its effective stress split in its crack frame, as the doc page writes
    it; the frames (f_damage[1..9]) are orthonormal, their damages in [0, 1], and a
    particle's damage is that of its most damaged plane."""
    lmp_run.script(FIXED_CRACK_BLOCK.replace("@RETENTION@", str(retention))
                   .replace("@FRICTION@", str(friction)),
                   variables={"newton": "on", "px": "*", "py": "*", "pz": "*", "correction": "yes"})
    _, _, data = last_frame(lmp_run.workdir / "final.dump")
    carried = np.column_stack([data[f"c_s[{k}]"] for k in range(1, 7)])
    effective = np.column_stack([data[f"c_s[{k}]"] for k in range(7, 13)])
    damage = data["c_s[13]"]
    frames = np.column_stack([data[f"f_damage[{k}]"] for k in range(1, 10)])
    cracked = damage > 0.0
    print(f"{cracked.sum()} of {len(damage)} particles cracked, "
          f"{(frames[:, 7] > 0).sum()} across a second plane")
    assert cracked.sum() > 10 and (damage >= 0.99).sum() > 0
    assert np.all(frames[~cracked] == 0.0)
    n1, n2 = frames[cracked, 0:3], frames[cracked, 3:6]
    assert np.allclose(np.linalg.norm(n1, axis=1), 1.0, atol=1e-12)
    assert np.allclose(np.linalg.norm(n2, axis=1), 1.0, atol=1e-12)
    assert np.abs(np.einsum("ij,ij->i", n1, n2)).max() < 1e-12
    assert np.all((frames[:, 6:9] >= 0.0) & (frames[:, 6:9] <= 1.0))
    assert np.array_equal(damage, frames[:, 6:9].max(axis=1))
    reference = carried_by_fixed_cracks(effective, frames, retention, friction)
    assert np.abs(carried - reference).max() <= 1e-9 * np.abs(effective).max()
    if friction > 0.0:
        # cracks pressed shut in the block: their friction holds shear that slides without it
        frictionless = carried_by_fixed_cracks(effective, frames, retention, 0.0)
        held = np.abs(reference - frictionless).max(axis=1)
        print(f"friction holds shear in {(held > 0.0).sum()} particles, at most {held.max():.3g}")
        assert held.max() > 1e-3 * np.abs(effective).max()
    # the split changed something: cracked particles carry less than their effective stress
    assert np.abs(carried - effective)[cracked].max() > 0.1 * np.abs(effective).max()
