"""The quasi-static control of fix sph/shrink: what each law withholds of the ramp's rate, the
coarse 2D mould cracked alike under load/hold and under the scaled rate, and, with the
hourglass control, under two ramps; the steady measure, blind to a drift and not to
ringing; and the hold while a crack runs at a bounded speed."""

import numpy as np
import pytest

from sphsoil.lammps_output import dump_frames, last_crack_positions, thermo_runs
from test_desiccation import MOULD_2D

RATIO, EVERY, RAMP_STEPS, STRAIN = 0.01, 5, 2000, 1.0e-3
RAMP_STEP = STRAIN / RAMP_STEPS

# a 2D strip on a no-slip base, periodic along x, let go under gravity: it rings, and the
# control sees kinetic over strain energy well above its ratio and then below it
STRIP = f"""
units           si
dimension       2
atom_style      sph/solid
atom_modify     map array
comm_modify     vel yes
boundary        p s p
variable        dx equal 0.5e-3
lattice         sq ${{dx}} origin 0.5 0.5 0
region          box block 0 $(8*v_dx) $(-3*v_dx) $(8*v_dx) -0.5 0.5 units box
create_box      2 box
region          soil block EDGE EDGE 0.0 $(8*v_dx) EDGE EDGE units box
region          base block EDGE EDGE EDGE 0.0 EDGE EDGE units box
create_atoms    1 region soil
create_atoms    2 region base
group           soil type 1
group           base type 2
set             group all mass $(1330*v_dx^2)
set             group all sph/rho 1330
pair_style      sph/solid ${{dx}}
neighbor        $(0.3*v_dx) bin
neigh_modify    every 1 delay 0 check yes
pair_coeff      * * file mining_waste.sphsoil mining_waste
neigh_modify    exclude group base base
fix             integrate soil sph/solid
fix             base base sph/wall ylo 0.0
fix             weight soil gravity 9.81 vector 0 -1 0
fix             dry soil sph/shrink ramp steps {RAMP_STEPS} strain {STRAIN} &
                control kinetic {RATIO} every {EVERY} law @LAW@
timestep        $(0.9*f_integrate)
thermo_style    custom step f_dry f_dry[2] f_dry[3]
thermo_modify   format float %.17g
thermo          {EVERY}
run             600
"""


def strip_run(lmp_run, law):
    lmp_run.script(STRIP.replace("@LAW@", law), name=f"in.{law}", log=f"log.{law}")
    return thermo_runs(lmp_run.workdir / f"log.{law}")[0]


@pytest.mark.parametrize("law", ["hold", "scale"])
def test_each_law_withholds_what_it_says(lmp_run, law):
    """Between two checks the shrinkage grows by EVERY ramp steps times the share the last
    check left: all or nothing under hold, min(1, R / ratio) under scale; and the reported
    share withheld is what the ramp's rate would have given minus what was applied."""
    thermo = strip_run(lmp_run, law)
    applied, ratio, withheld = thermo["f_dry"], thermo["f_dry[2]"], thermo["f_dry[3]"]
    checked = ratio[1:-1]    # the checks that set the rate of the intervals after them
    if law == "hold":
        left = np.where(checked > RATIO, 0.0, 1.0)
    else:
        left = np.minimum(1.0, RATIO / checked)
    # the run's first interval loads at the full rate: nothing was checked before it
    expected = EVERY * RAMP_STEP * np.concatenate(([1.0], left))
    grown = np.diff(applied)
    print(f"law {law}: ratio from {ratio.min():.2e} to {ratio.max():.2e}, "
          f"{np.sum(left < 1.0)} of {left.size} intervals slowed, applied {applied[-1]:.3e}")
    # the strip must test both branches of the law
    assert np.any(checked > RATIO) and np.any(checked < RATIO)
    np.testing.assert_allclose(grown, expected, rtol=1e-9, atol=1e-20)
    steps = thermo["Step"][1:]
    np.testing.assert_allclose(withheld[1:], 1.0 - applied[1:] / (steps * RAMP_STEP), rtol=1e-9,
                               atol=1e-12)


@pytest.mark.parametrize("law", ["hold", "scale"])
def test_smoothed_rate_falls_at_once_and_recovers_along_a_lag(lmp_run, law):
    """Under 'smooth S' the share withheld rises to the law's share at once and falls to it
    by EVERY dt / S of the way at each check (here S = 40 dt, an eighth of the way), so the
    rate no longer jumps up with each check's ratio; the ratios the run reports give the
    shrinkage it must apply."""
    text = STRIP.replace("law @LAW@", f"law {law} smooth $(36*f_integrate)")
    lmp_run.script(text, name=f"in.smooth_{law}", log=f"log.smooth_{law}")
    thermo = thermo_runs(lmp_run.workdir / f"log.smooth_{law}")[0]
    applied, ratio = thermo["f_dry"], thermo["f_dry[2]"]
    checked = ratio[1:-1]
    if law == "hold":
        asked = np.where(checked > RATIO, 1.0, 0.0)
    else:
        asked = 1.0 - np.minimum(1.0, RATIO / checked)
    weight = EVERY / 40.0    # N dt / S with S = 40 dt (0.9 f_integrate is the step)
    withheld, left = 0.0, [1.0]
    for share in asked:
        withheld = share if share >= withheld else withheld + weight * (share - withheld)
        left.append(1.0 - withheld)
    expected = EVERY * RAMP_STEP * np.array(left)
    unsmoothed = EVERY * RAMP_STEP * np.concatenate(([1.0], 1.0 - asked))
    grown = np.diff(applied)
    full = EVERY * RAMP_STEP
    print(f"law {law} smoothed: ratio from {ratio.min():.2e} to {ratio.max():.2e}, largest "
          f"rise of the rate {np.diff(grown).max() / full:.3f} of the ramp's, largest fall "
          f"{-np.diff(grown).min() / full:.3f}; unsmoothed rise "
          f"{np.diff(unsmoothed).max() / full:.3f}")
    assert np.any(checked > RATIO) and np.any(checked < RATIO)
    np.testing.assert_allclose(grown, expected, rtol=1e-9, atol=1e-20)
    # the rate rises by at most an eighth of the ramp's a check, and falls by more at once
    assert np.diff(grown).max() <= weight * full * (1.0 + 1e-9)
    assert -np.diff(grown).min() > 2.0 * weight * full
    # the lag matters here: the law's own shares would have loaded otherwise
    assert np.abs(grown - unsmoothed).max() > 0.2 * EVERY * RAMP_STEP


@pytest.mark.parametrize("law, smooth", [("hold", False), ("scale", False), ("scale", True)])
def test_control_holds_while_a_crack_runs_at_a_bounded_speed(lmp_run, law, smooth):
    """The strip, shrunk past its strength with the damage's speed bounded: every check that
    finds a particle still cracking (fix sph/damage's output 5) holds the shrinkage until the
    next check, under either law and with the rate smoothed too (the hold is at once); the
    checks that find none and the layer at rest load it at the ramp's rate (unsmoothed)."""
    cracking_strain = 4.0 * STRAIN
    law_text = f"{law} smooth $(36*f_integrate)" if smooth else law
    text = (STRIP.replace("@LAW@", law_text)
            .replace(f"strain {STRAIN}", f"strain {cracking_strain}")
            .replace("fix             weight", "fix             dmg soil sph/damage energy * 0.02 "
                     "speed 0.05\nfix             weight")
            .replace("thermo_style    custom step f_dry f_dry[2] f_dry[3]",
                     "thermo_style    custom step f_dry f_dry[2] f_dry[3] f_dmg[5] f_dmg[1]")
            .replace("run             600", f"run             {RAMP_STEPS}"))
    name = f"cracking_{law}" + ("_smooth" if smooth else "")
    lmp_run.script(text, name=f"in.{name}", log=f"log.{name}")
    thermo = thermo_runs(lmp_run.workdir / f"log.{name}")[0]
    applied, ratio, cracking = thermo["f_dry"], thermo["f_dry[2]"], thermo["f_dmg[5]"]
    grown = np.diff(applied)
    held = cracking[1:-1] > 0
    at_rest = (cracking[1:-1] == 0) & (ratio[1:-1] <= RATIO)
    print(f"law {law}: {np.sum(held)} of {held.size} checks found a crack running, "
          f"{np.sum(at_rest)} the strip at rest; damaged at the end {thermo['f_dmg[1]'][-1]:.0f}")
    assert np.sum(held) >= 5
    # checks the kinetic measure alone would have let load: only the crack holds them
    assert np.sum(held & (ratio[1:-1] <= RATIO)) >= 3
    assert np.all(grown[1:][held] == 0.0)
    assert np.sum(at_rest) >= 5
    ramp_rate = cracking_strain / RAMP_STEPS
    if smooth:
        # the rate rises by an eighth of the ramp's per check at the most (it drops at once
        # where a crack runs), and the first check after a crack's that finds none and the
        # strip at rest resumes it by exactly an eighth
        weight = EVERY / 40.0
        assert np.diff(grown).max() <= weight * EVERY * ramp_rate * (1.0 + 1e-9)
        resumed = held[:-1] & at_rest[1:]
        assert np.sum(resumed) >= 3
        np.testing.assert_allclose(grown[2:][resumed], weight * EVERY * ramp_rate, rtol=1e-9)
    else:
        np.testing.assert_allclose(grown[1:][at_rest], EVERY * ramp_rate, rtol=1e-9)


def tapered_ramp(steps, length, taper):
    """The strain of the tapered ramp, by its definition: the rate 1 / length until the rate
    starts to fall, taper / 2 before the end of the untapered ramp, then falling linearly to
    zero over taper steps; the strain is that rate's integral."""
    knee = length - taper / 2.0
    before = np.minimum(steps, knee) / length
    into = np.clip(steps - knee, 0.0, taper)
    return STRAIN * (before + (into - into**2 / (2.0 * taper)) / length)


@pytest.mark.parametrize("control", [False, True])
def test_taper_brings_the_rate_to_zero_at_the_ramps_end(lmp_run, control):
    """'taper T' (here 200 steps of a 300-step ramp): the plain ramp follows the tapered
    ramp's definition step for step and reaches its target 100 steps late; under the control
    (law scale) each step's increment is its share of the ramp's rate times the square root
    of the strain left over the taper's reach, rate T / 2, so the rate falls to zero at the
    target there too."""
    length, taper = 300, 200
    ramp = f"ramp steps {length} strain {STRAIN} taper {taper}"
    text = STRIP.replace(f"ramp steps {RAMP_STEPS} strain {STRAIN}", ramp)
    if control:
        text = text.replace("law @LAW@", "law scale")
    else:
        text = text.replace(" &\n                control kinetic {RATIO} every {EVERY} law @LAW@"
                            .format(RATIO=RATIO, EVERY=EVERY), "")
    assert ramp in text and "@LAW@" not in text
    name = "taper_control" if control else "taper"
    lmp_run.script(text, name=f"in.{name}", log=f"log.{name}")
    thermo = thermo_runs(lmp_run.workdir / f"log.{name}")[0]
    steps, applied = thermo["Step"], thermo["f_dry"]
    rate_step = STRAIN / length
    if not control:
        expected = tapered_ramp(steps, length, taper)
        np.testing.assert_allclose(applied, expected, rtol=1e-12, atol=1e-20)
        assert applied[steps == length + taper // 2][0] == STRAIN
        assert applied[steps == length + taper // 2 - EVERY][0] < STRAIN
        return
    ratio = thermo["f_dry[2]"]
    reach = 0.5 * rate_step * taper
    strain, expected, left = 0.0, [0.0], 1.0
    for step in range(1, int(steps[-1]) + 1):
        remaining = STRAIN - strain
        share = np.sqrt(remaining / reach) if remaining < reach else 1.0
        strain = min(STRAIN, strain + left * share * rate_step)
        if step % EVERY == 0:
            expected.append(strain)
            left = min(1.0, RATIO / ratio[step // EVERY])
    expected = np.array(expected)
    print(f"control: reaches its target at step {steps[np.argmax(applied >= STRAIN)]:.0f}; "
          f"{np.sum(ratio[1:-1] > RATIO)} of {ratio.size - 2} checks slowed the rate")
    assert np.any(ratio[1:-1] > RATIO)
    np.testing.assert_allclose(applied, expected, rtol=1e-9, atol=1e-20)
    assert applied[-1] == STRAIN
    # the last interval's growth before the target is a small share of the ramp's rate
    grown = np.diff(applied)
    last = np.flatnonzero(grown > 0)[-1]
    assert grown[last] < 0.2 * EVERY * rate_step


def mould(lmp_run, law, name=None, **settings):
    folder = lmp_run.workdir / (name or law)
    folder.mkdir()
    variables = {"h": 0.008, "dx": 1e-3, "tau": 1000, "control": 0.0005, "law": law,
                 "hourglass": 0, "images": "no", "out": folder, **settings}
    lmp_run(MOULD_2D, variables=variables, log=f"{folder}/log.lammps")
    # time shrinkage cracks spacing cracked uplift through mean_gap spread debonded KE/SE
    return np.loadtxt(folder / "cracks.dat")


def test_scaled_rate_cracks_the_mould_as_load_hold_does(lmp_run):
    """The 1000 Pa mould (h = 8 mm, dx = 1 mm) under the ratio that converges it: the scaled
    rate gives the count of load/hold within 1 and its mean gap within 10 %, cracks one after
    another, stays near equilibrium once cracked (at cracks.dat's 20 records; at 80, those
    that fall while the first crack runs read 4.4 and 1.9 %: doc/desiccation.md), and dries in
    less simulated time, since it loads while the layer settles."""
    series = {law: mould(lmp_run, law) for law in ("hold", "scale")}
    for law, d in series.items():
        first = np.argmax(d[:, 4] > 0)
        done = np.argmax(d[:, 1] >= 0.05 * (1.0 - 1e-9))
        print(f"law {law}: {d[-1, 2]:.0f} cracks ({d[-1, 6]:.0f} through), mean gap "
              f"{1e3 * d[-1, 7]:.2f} mm, dried at t = {d[done, 0]:.4f} s, largest kinetic/strain "
              f"energy after the first crack {d[first:, 10].max():.2e}, "
              f"counts {sorted(set(d[:, 2].astype(int)))}")
        assert d[-1, 1] == pytest.approx(0.05)
        assert d[first:, 10].max() < 0.01
        assert len(set(d[:, 2].astype(int))) >= 3
    hold, scale = series["hold"], series["scale"]
    assert hold[-1, 2] >= 3
    assert abs(hold[-1, 2] - scale[-1, 2]) <= 1
    assert scale[-1, 7] == pytest.approx(hold[-1, 7], rel=0.10)
    dried = {law: d[np.argmax(d[:, 1] >= 0.05 * (1.0 - 1e-9)), 0] for law, d in series.items()}
    assert dried["scale"] < dried["hold"]


def two_ramp_moulds(lmp_run):
    """The 2D example's default drying on the coarse 500 Pa mould (h = 4 mm, dx = 1 mm) and
    the strength field (seed 1, 1 mm cells) under ramps 0.05 and 0.2 s: cracks.dat's rows and
    the sorted crack positions of each."""
    series, positions = {}, {}
    for ramp in (0.05, 0.2):
        name = f"ramp{ramp}"
        series[ramp] = mould(lmp_run, "scale", name=name, h=0.004, tau=500, hourglass=0.3,
                             weibull=10, seed=1, ramp=ramp, dumps="no")
        positions[ramp] = np.sort(last_crack_positions(
            lmp_run.workdir / name / "crack_positions.dat")[:, 0])
    return series, positions


def test_held_mode_and_scaled_rate_crack_alike_under_two_ramps(lmp_run):
    """The 2D example's default drying (the hourglass control, the scaled rate at 0.0005, the
    500 Pa interface) on the coarse mould (h = 4 mm, dx = 1 mm) and the strength field (seed
    1, 1 mm cells) under ramps a factor 4 apart: it dries to the end, the count is within 1,
    every crack of the slow ramp is a crack of the fast one (within 1 mm), and the base stays
    bonded under the middle of the pieces (under 20 % of the length debonded).  The slow ramp
    may lose a crack that the fast ramp's overshoot adds (here 2 against 1, so the spacing
    differs): on 500 Pa it does so on two fields of four (doc/desiccation.md), and the
    spacing's 10 % is checked on 1000 Pa (test_desiccation, every crack within 1 mm).  On the
    uniform field the count follows round-off; under the plain ramp (control 0) this field
    gives 4 against 2 cracks."""
    series, positions = two_ramp_moulds(lmp_run)
    for ramp, d in series.items():
        print(f"ramp {ramp} s: {d[-1, 2]:.0f} cracks at {np.round(1e3 * positions[ramp], 2)} mm, "
              f"debonded {1e3 * d[-1, 9]:.1f} mm")
        assert d[-1, 1] == pytest.approx(0.05)
        assert d[-1, 9] < 0.2 * 0.1
    fast, slow = positions[0.05], positions[0.2]
    assert len(fast) >= 1 and abs(len(fast) - len(slow)) <= 1
    for crack in slow:
        assert np.min(np.abs(fast - crack)) <= 1e-3, f"slow-ramp crack at {crack} not in {fast}"


@pytest.mark.xfail(strict=True, reason="the issue's rate target on 500 Pa, missed: the slow "
                   "ramp keeps one crack of two (spacing 50 against 33 mm), as on two fields of "
                   "four (doc/desiccation.md); met on 1000 Pa (test_desiccation)")
def test_two_ramps_space_the_cracks_alike_on_500_pa(lmp_run):
    """The issue's rate target on the same two moulds: the spacing (length over pieces) within
    10 %.  Kept as strict as it was, and known to miss: should it start to pass, the test
    fails and the documented miss must be revisited."""
    series, _ = two_ramp_moulds(lmp_run)
    fast, slow = series[0.05][-1], series[0.2][-1]
    assert slow[3] == pytest.approx(fast[3], rel=0.10)


def test_cracks_at_a_bounded_speed_keep_the_drying_near_equilibrium(lmp_run):
    """With a crack speed (fix sph/damage speed 0.3 m/s), under which the control holds the
    shrinkage while a crack runs, the 1000 Pa mould (h = 8 mm, dx = 1 mm, the strength field
    of seed 1, the 2D example's hourglass control and scaled rate) stays
    near equilibrium at each of 80 records after the first crack (kinetic under 1 % of
    the strain energy: 0.43 % measured), where the unbounded crack band reads 1.8 % as its
    first cracks run; and it cracks as the unbounded drying does under a ramp 4 times
    slower: the same count, each crack within 1.5 mm."""
    common = dict(weibull=10, seed=1, hourglass=0.3, records=80, dumps="no")
    runs = {"bounded": dict(speed=0.3), "unbounded": dict(speed=0),
            "slow ramp": dict(speed=0, ramp=0.2)}
    found = {}
    for name, settings in runs.items():
        folder = name.replace(" ", "_")
        d = mould(lmp_run, "scale", name=folder, **common, **settings)
        first = np.argmax(d[:, 4] > 0)
        where = np.sort(last_crack_positions(lmp_run.workdir / folder / "crack_positions.dat")[:, 0])
        found[name] = (d[first:, 10].max(), where)
        print(f"{name}: {d[-1, 2]:.0f} cracks at {np.round(1e3 * where, 2)} mm, largest kinetic/"
              f"strain energy after the first damage {found[name][0]:.2e}, dried at "
              f"t = {d[np.argmax(d[:, 1] >= 0.05 * (1.0 - 1e-9)), 0]:.4f} s")
        assert d[-1, 1] == pytest.approx(0.05)
    assert found["unbounded"][0] > 0.01, "the unbounded run shows no transient to remove"
    assert found["bounded"][0] < 0.01
    bounded, slow = found["bounded"][1], found["slow ramp"][1]
    assert len(bounded) == len(slow) >= 2
    np.testing.assert_allclose(bounded, slow, atol=1.5e-3)


# a free 2D block, no base, no gravity, no damping: it shrinks and rings alike whether it
# drifts or not, since every force of pair sph/solid depends on relative positions and
# velocities only
DRIFT_RATIO, DRIFT_EVERY = 0.01, 5
DRIFTING_BLOCK = f"""
units           si
dimension       2
atom_style      sph/solid
atom_modify     map array
comm_modify     vel yes
boundary        s s p
variable        dx equal 0.5e-3
lattice         sq ${{dx}} origin 0.5 0.5 0
region          box block 0 $(10*v_dx) 0 $(10*v_dx) -0.5 0.5 units box
create_box      1 box
create_atoms    1 box
set             group all mass $(1330*v_dx^2)
set             group all sph/rho 1330
pair_style      sph/solid ${{dx}}
neighbor        $(0.3*v_dx) bin
neigh_modify    every 1 delay 0 check yes
pair_coeff      * * file mining_waste.sphsoil mining_waste
fix             integrate all sph/solid
fix             dry all sph/shrink ramp steps 2000 strain 1e-3 &
                control kinetic {DRIFT_RATIO} every {DRIFT_EVERY} law scale @STEADY@
velocity        all set @VX@ @VY@ 0.0 units box
timestep        $(0.9*f_integrate)
thermo_style    custom step f_dry f_dry[2]
thermo_modify   format float %.17g
thermo          {DRIFT_EVERY}
@DUMP@
run             600
"""


def drifting_block_run(lmp_run, drift, steady):
    name = f"drift{drift[0]}_steady{steady}"
    # the running means, per atom, at the end
    dump = (f"dump means all custom 600 means.{name} id f_dry[1] f_dry[2]\n"
            "dump_modify means sort id format float %.17g") if steady else ""
    text = (DRIFTING_BLOCK.replace("@VX@", repr(drift[0])).replace("@VY@", repr(drift[1]))
            .replace("@STEADY@", f"steady {steady}" if steady else "").replace("@DUMP@", dump))
    lmp_run.script(text, name=f"in.{name}", log=f"log.{name}")
    thermo = thermo_runs(lmp_run.workdir / f"log.{name}")[0]
    means = list(dump_frames(lmp_run.workdir / f"means.{name}"))[-1][2] if steady else None
    return thermo, means


def test_steady_measure_does_not_count_a_drift(lmp_run):
    """Under 'steady M' the control measures each atom's departure from its running mean
    velocity, so a block drifting at 1 cm/s reads as the same block at rest: the same ratio
    at every check and the same shrinkage applied, and the mean velocities the fix dumps
    are those at rest plus the drift.  Without it the drift's kinetic energy reads as
    moving and slows the drying."""
    drift = (0.01, -0.004)
    rest, rest_means = drifting_block_run(lmp_run, (0.0, 0.0), 1e-3)
    drifting, drifting_means = drifting_block_run(lmp_run, drift, 1e-3)
    plain, _ = drifting_block_run(lmp_run, drift, 0)
    print(f"ratio at rest up to {rest['f_dry[2]'].max():.3e}, drifting {drifting['f_dry[2]'].max():.3e}"
          f", drifting without 'steady' {plain['f_dry[2]'][1:].min():.3e} to "
          f"{plain['f_dry[2]'].max():.3e}; applied {rest['f_dry'][-1]:.4e}, "
          f"{drifting['f_dry'][-1]:.4e}, {plain['f_dry'][-1]:.4e}")
    # the block must load the control: some checks above its ratio, some below
    assert np.any(rest["f_dry[2]"] > DRIFT_RATIO) and np.any(rest["f_dry[2]"][1:] < DRIFT_RATIO)
    np.testing.assert_allclose(drifting["f_dry[2]"], rest["f_dry[2]"], rtol=1e-6, atol=1e-12)
    np.testing.assert_allclose(drifting["f_dry"], rest["f_dry"], rtol=1e-6, atol=1e-15)
    # the means the fix dumps are the block's at rest plus the drift
    for k, column in enumerate(("f_dry[1]", "f_dry[2]")):
        np.testing.assert_allclose(drifting_means[column] - rest_means[column], drift[k],
                                   rtol=1e-6)
    assert np.all(plain["f_dry[2]"][1:] > DRIFT_RATIO)
    assert plain["f_dry"][-1] < 0.5 * rest["f_dry"][-1]


def test_steady_measure_counts_ringing_faster_than_its_memory(lmp_run):
    """The ringing strip under a memory seven times its period (4 h / c = 0.28 ms for a
    4 mm strip): the running mean follows the ringing by a few per cent of its amplitude, so
    the control sees almost all of the kinetic energy and slows as often as without the
    steady measure."""
    text = STRIP.replace("@LAW@", "scale")
    lmp_run.script(text, name="in.plain", log="log.plain")
    lmp_run.script(text.replace("law scale", "law scale steady 2e-3"), name="in.steady",
                   log="log.steady")
    plain = thermo_runs(lmp_run.workdir / "log.plain")[0]
    steady = thermo_runs(lmp_run.workdir / "log.steady")[0]
    slowed = {name: int(np.sum(d["f_dry[2]"][1:-1] > RATIO)) for name, d in
              (("plain", plain), ("steady", steady))}
    print(f"largest ratio {plain['f_dry[2]'].max():.3e} and {steady['f_dry[2]'].max():.3e} with "
          f"'steady'; intervals slowed {slowed}; applied {plain['f_dry'][-1]:.4e} and "
          f"{steady['f_dry'][-1]:.4e}")
    assert steady["f_dry[2]"].max() == pytest.approx(plain["f_dry[2]"].max(), rel=0.05)
    assert slowed["steady"] >= 0.9 * slowed["plain"]
    assert steady["f_dry"][-1] == pytest.approx(plain["f_dry"][-1], rel=0.1)
