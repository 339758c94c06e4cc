"""Bad input ends in a clear LAMMPS error naming the style and what is wrong."""

import re

import pytest

from conftest import POTENTIALS, lammps_error

BASE = """
units           si
dimension       {dimension}
boundary        s s {zboundary}
atom_style      {atom_style}
atom_modify     map array
comm_modify     vel yes
lattice         {lattice} 0.001
region          box block 0 4 0 4 {zlo} {nz}
create_box      1 box
create_atoms    1 box
{set_lines}
pair_style      {pair_style}
{pair_coeff}
fix             integrate all {fix_style}
{extra}
timestep        1e-7
run             2
"""

GOOD = dict(dimension=3, zboundary="s", atom_style="sph/solid", lattice="sc", zlo=0, nz=4,
            set_lines="set group all mass 1e-6\nset group all sph/rho 1000",
            pair_style="sph/solid 0.001", pair_coeff="pair_coeff 1 1 4e6 0.2 1330",
            fix_style="sph/solid", extra="")

# a water content for fix sph/moisture's cases
WATER = "fix water all property/atom d_w\nset group all d_w 0.3\n"

CASES = {
    "poisson ratio 0.5": (dict(pair_coeff="pair_coeff 1 1 4e6 0.5 1330"),
                          r"Pair coeff sph/solid: Poisson's ratio 0\.5 must lie in \(-1, 0\.5\)"),
    "poisson ratio above 0.5": (dict(pair_coeff="pair_coeff 1 1 4e6 0.7 1330"),
                                r"Poisson's ratio 0\.7 must lie in"),
    "zero Young's modulus": (dict(pair_coeff="pair_coeff 1 1 0 0.2 1330"),
                             r"Pair coeff sph/solid: Young's modulus 0 must be > 0"),
    "negative Young's modulus": (dict(pair_coeff="pair_coeff 1 1 -4e6 0.2 1330"),
                                 r"Young's modulus -4000000 must be > 0"),
    "negative density": (dict(pair_coeff="pair_coeff 1 1 4e6 0.2 -1"),
                         r"reference density -1 must be > 0"),
    "non-numeric modulus": (dict(pair_coeff="pair_coeff 1 1 stiff 0.2 1330"),
                            r"Expected floating point parameter instead of 'stiff'"),
    "wrong atom style for pair": (dict(atom_style="atomic", set_lines="mass 1 1e-6"),
                                  r"Pair style sph/solid requires atom_style sph/solid"),
    "missing pair coefficients": (dict(pair_coeff=""),
                                  r"(All pair coeffs are not set|no material for atom type 1)"),
    "too few pair coefficients": (dict(pair_coeff="pair_coeff 1 1 4e6 0.2"),
                                  r"Pair coeff sph/solid: expected 'pair_coeff I I E nu rho0"),
    "unknown pair keyword": (dict(pair_style="sph/solid 0.001 viscousity 1 1"),
                             r"Pair style sph/solid: unknown keyword viscousity"),
    "missing pair spacing": (dict(pair_style="sph/solid"),
                             r"Illegal pair_style sph/solid command: missing argument"),
    "zero spacing": (dict(pair_style="sph/solid 0"), r"particle spacing 0 must be > 0"),
    "missing viscosity beta": (dict(pair_style="sph/solid 0.001 viscosity 1"),
                               r"pair_style sph/solid viscosity"),
    "negative viscosity": (dict(pair_style="sph/solid 0.001 viscosity -1 0"),
                           r"viscosity alpha -1 and beta 0 must be >= 0"),
    "artificial stress exponent 0": (dict(pair_style="sph/solid 0.001 artificial_stress 0.3 0"),
                                     r"artificial_stress exponent 0 must be 1 to 16"),
    "hourglass above one": (dict(pair_style="sph/solid 0.001 hourglass 1.5"),
                            r"Pair style sph/solid: hourglass alpha 1.5 must lie in \[0, 1\]"),
    "hourglass without the gradient correction": (
        dict(pair_style="sph/solid 0.001 hourglass 0.3 gradient_correction no"),
        r"Pair style sph/solid: hourglass needs gradient_correction yes"),
    "unknown fix keyword": (dict(fix_style="sph/solid clf 0.3"),
                            r"Fix sph/solid: unknown keyword clf"),
    "cfl above one": (dict(fix_style="sph/solid cfl 2"), r"Fix sph/solid: cfl 2 must lie in"),
    "mass not set": (dict(set_lines="set group all sph/rho 1000"),
                     r"Pair style sph/solid: atom 1 has no positive mass"),
    "density not set": (dict(set_lines="set group all mass 1e-6"),
                         r"Pair style sph/solid: atom 1 has no positive density"),
    "time step above the stable one": (dict(extra="timestep 1e-4"),
                                       r"Fix sph/solid integrate: timestep 0\.0001 exceeds the "
                                       r"stable timestep"),
    "off-diagonal pair coefficients": (dict(pair_coeff="pair_coeff 1 1 4e6 0.2 1330\n"
                                                       "pair_coeff 1 2 4e6 0.2 1330"),
                                       r"(Numeric index 2 is out of bounds|must name the same types)"),
    "no ghost velocities": (dict(extra="comm_modify vel no"),
                            r"requires ghost velocities: use 'comm_modify vel yes'"),
    "run without fix sph/solid": (dict(fix_style="nve"),
                                  r"a run needs fix sph/solid to advance density and stress"),
    "material not in file": (dict(pair_coeff="pair_coeff 1 1 file {potentials}/mining_waste.sphsoil clay"),
                             r"material clay not found in file"),
    # fix sph/shrink
    "shrink without a ramp": (dict(extra="fix dry all sph/shrink strain 0.05"),
                              r"Fix sph/shrink: the ramp is required"),
    "shrink ramp of zero steps": (dict(extra="fix dry all sph/shrink ramp steps 0"),
                                  r"Fix sph/shrink: ramp length 0 must be > 0"),
    "shrink ramp unit": (dict(extra="fix dry all sph/shrink ramp hours 3"),
                         r"ramp hours must be 'steps' or 'time'"),
    "shrink strain above one": (dict(extra="fix dry all sph/shrink ramp steps 10 strain 1.5"),
                                r"Fix sph/shrink: strain 1.5 must lie in \(0, 1\)"),
    "shrink rule unknown": (dict(extra="fix dry all sph/shrink ramp steps 10 rule moisture"),
                            r"rule moisture must be 'paper' or 'eigenstrain'"),
    "shrink unknown keyword": (dict(extra="fix dry all sph/shrink ramp steps 10 rate 2"),
                               r"Fix sph/shrink: unknown keyword rate"),
    "shrink control law unknown": (dict(extra="fix dry all sph/shrink ramp steps 10 control kinetic "
                                              "0.01 law slow"),
                                   r"Fix sph/shrink: control law slow must be 'hold' or 'scale'"),
    "shrink control law missing": (dict(extra="fix dry all sph/shrink ramp steps 10 control kinetic "
                                              "0.01 law"),
                                   r"Illegal fix sph/shrink control law command: missing argument"),
    "shrink control steady negative": (dict(extra="fix dry all sph/shrink ramp steps 10 control "
                                                  "kinetic 0.01 steady -1e-3"),
                                       r"Fix sph/shrink: control steady -1e-3 must be > 0"),
    "shrink control smooth negative": (dict(extra="fix dry all sph/shrink ramp steps 10 control "
                                                  "kinetic 0.01 smooth -1e-3"),
                                       r"Fix sph/shrink: control smooth -1e-3 must be >= 0"),
    "shrink control smooth not a number": (dict(extra="fix dry all sph/shrink ramp steps 10 "
                                                      "control kinetic 0.01 smooth nan"),
                                           r"Expected floating point parameter instead of 'nan'"),
    "shrink taper negative": (dict(extra="fix dry all sph/shrink ramp steps 10 taper -2"),
                              r"Fix sph/shrink: taper -2 must be >= 0"),
    "shrink taper longer than the ramp": (dict(extra="fix dry all sph/shrink ramp steps 10 "
                                                     "taper 12"),
                                          r"Fix sph/shrink: taper 12 must be no longer than the "
                                          r"ramp \(10 steps\)"),
    "shrink without fix sph/solid": (dict(fix_style="nve", extra="fix dry all sph/shrink ramp steps 10"),
                                     r"(requires fix sph/solid|a run needs fix sph/solid)"),
    # fix sph/damage
    "damage without strength": (dict(extra="fix dmg all sph/damage"),
                                r"Fix sph/damage dmg: no tensile strength for atom type 1"),
    "damage negative strength": (dict(extra="fix dmg all sph/damage strength 1 -4000"),
                                 r"Fix sph/damage: strength -4000 must be > 0"),
    "damage strength of a missing type": (dict(extra="fix dmg all sph/damage strength 3 4000"),
                                          r"Numeric index 3 is out of bounds"),
    "damage residual unknown": (dict(extra="fix dmg all sph/damage strength 1 4000 residual half"),
                                r"residual half must be 'keep' or 'release'"),
    "damage without fracture energy": (dict(extra="fix dmg all sph/damage strength 1 4000"),
                                       r"Fix sph/damage dmg: no fracture energy for atom type 1"),
    "damage band that snaps back": (dict(extra="fix dmg all sph/damage strength 1 4000 energy 1 1e-6"),
                                    r"crack band of atom type 1 would snap back: its width l_c = "
                                    r"0\.002 \(band 2 x dp\) must be below 2 l_ch"),
    "damage energy with the paper's rule": (dict(extra="fix dmg all sph/damage model brittle "
                                                        "strength 1 4000 energy 1 0.5"),
                                            r"'energy' belongs to model softening"),
    "damage band with the paper's rule": (dict(extra="fix dmg all sph/damage model brittle "
                                                      "strength 1 4000 band 3"),
                                          r"'band' belongs to model softening"),
    "damage law with the paper's rule": (dict(extra="fix dmg all sph/damage model brittle "
                                                     "strength 1 4000 law linear"),
                                         r"'law' belongs to model softening"),
    "damage residual with the crack band": (dict(extra="fix dmg all sph/damage strength 1 4000 "
                                                       "energy 1 0.5 residual keep"),
                                            r"'residual' belongs to model brittle"),
    "damage two models": (dict(extra="group a id 1:10\ngroup b id 11:20\n"
                                     "fix d1 a sph/damage model brittle strength 1 4000\n"
                                     "fix d2 b sph/damage strength 1 4000 energy 1 0.5"),
                          r"Fix sph/damage d2: fix sph/damage d1 runs the other model"),
    "damage nonlocal negative": (dict(extra="fix dmg all sph/damage strength 1 4000 energy 1 0.5 "
                                            "nonlocal -1e-3"),
                                 r"Fix sph/damage: nonlocal -1e-3 must be a radius >= 0"),
    "damage nonlocal beyond the ghosts": (dict(extra="fix dmg all sph/damage strength 1 4000 "
                                                     "energy 1 0.5 nonlocal 5e-3"),
                                          r"Fix sph/damage dmg: nonlocal radius 0\.005 needs ghost "
                                          r"atoms to 0\.006 .*beyond the communication cutoff 0\.003[0-9]*: add "
                                          r"'comm_modify cutoff 0\.006'"),
    "damage split unknown": (dict(extra="fix dmg all sph/damage strength 1 4000 energy 1 0.5 "
                                        "split sideways"),
                             r"Fix sph/damage: split sideways must be 'rotating' or 'fixed'"),
    "damage split fixed without retention": (dict(extra="fix dmg all sph/damage strength 1 4000 "
                                                        "energy 1 0.5 split fixed"),
                                             r"Illegal fix sph/damage split fixed command: missing "
                                             r"argument"),
    "damage split fixed retention above 1": (dict(extra="fix dmg all sph/damage strength 1 4000 "
                                                        "energy 1 0.5 split fixed 1.5"),
                                             r"Fix sph/damage: split fixed retention 1\.5 must lie "
                                             r"in \[0, 1\]"),
    "damage friction without split fixed": (dict(extra="fix dmg all sph/damage strength 1 4000 "
                                                       "energy 1 0.5 friction 0.5"),
                                             r"Fix sph/damage: 'friction' belongs to split fixed"),
    "damage friction negative": (dict(extra="fix dmg all sph/damage strength 1 4000 "
                                            "energy 1 0.5 split fixed 0 friction -0.5"),
                                 r"Fix sph/damage: friction -0\.5 must be a friction coefficient "
                                 r">= 0"),
    "damage split with the paper's rule": (dict(extra="fix dmg all sph/damage model brittle "
                                                       "strength 1 4000 split fixed 0"),
                                           r"'split' belongs to model softening"),
    "damage crack speed negative": (dict(extra="fix dmg all sph/damage strength 1 4000 energy 1 0.5 "
                                           "speed -1"),
                                    r"Fix sph/damage: speed -1 must be a crack speed >= 0"),
    "damage crack speed under the paper's rule": (dict(extra="fix dmg all sph/damage model brittle "
                                                         "strength 1 4000 speed 1"),
                                                  r"Fix sph/damage: 'speed' belongs to model softening"),
    "damage groups that overlap": (dict(extra="fix d1 all sph/damage model brittle strength 1 4000\n"
                                              "fix d2 all sph/damage model brittle strength 1 4000"),
                                   r"the groups of two sph/damage fixes share atoms"),
    "damage strength field missing": (dict(extra="fix dmg all sph/damage model brittle "
                                                   "strength_field d_none"),
                                      r"strength_field d_none is not a per-atom vector"),
    "damage strength field not positive": (dict(extra="fix p all property/atom d_s\n"
                                                      "fix dmg all sph/damage model brittle "
                                                      "strength_field d_s"),
                                           r"strength_field d_s holds a value that is not > 0"),
    "damage wrong atom style": (dict(atom_style="atomic", set_lines="mass 1 1e-6",
                                     extra="fix dmg all sph/damage strength 1 4000"),
                                r"(Fix sph/damage requires atom_style sph/solid|Pair style sph/solid requires atom_style sph/solid)"),
    # fix sph/wall
    "wall face unknown": (dict(extra="fix w all sph/wall bottom 0.0"),
                          r"Fix sph/wall: face bottom must be one of xlo xhi ylo yhi zlo zhi"),
    "wall face z in 2d": (dict(dimension=2, zboundary="p", lattice="sq", zlo=-0.5, nz=0.5,
                               extra="fix w all sph/wall zlo 0.0"),
                          r"face zlo is not available in a 2d simulation"),
    "wall beta_max below one": (dict(extra="region low block INF INF INF INF INF 0.5\ngroup low region low\n"
                                           "fix w low sph/wall zlo -0.001 beta_max 0.5"),
                                r"Fix sph/wall: beta_max 0.5 must be >= 1"),
    "wall particles also integrated": (dict(extra="region low block INF INF INF INF INF 0.5\ngroup low region low\n"
                                                  "fix w low sph/wall zlo 0.0005"),
                                       r"virtual particles are also integrated by fix sph/solid"),
    "wall particle on the material side": (dict(fix_style="sph/solid", extra="region low block INF INF INF INF INF 0.5\n"
                                                "group low region low\ngroup up subtract all low\n"
                                                "unfix integrate\nfix integrate up sph/solid\n"
                                                "fix w low sph/wall zlo -0.0005"),
                                           r"virtual particle \d+ lies on the material side of the wall plane z = -0.0005"),
    "wall missing coordinate": (dict(extra="fix w all sph/wall zlo"), r"Illegal fix sph/wall command: missing argument"),
    "wall stiffness without strength": (dict(extra="fix w all sph/wall zlo 0.0 shear_stiffness 1e9"),
                                        r"Fix sph/wall: shear_stiffness needs shear_strength"),
    # fix sph/moisture
    "moisture without field": (dict(extra="fix dry all sph/moisture diffusivity * 1e-8 dt 1"),
                               r"Fix sph/moisture: the water content is required \('field d_name'\)"),
    "moisture without dt": (dict(extra=WATER + "fix dry all sph/moisture field d_w diffusivity * 1e-8"),
                            r"Fix sph/moisture: the drying step is required \('dt T'\)"),
    "moisture field not d_": (dict(extra="fix dry all sph/moisture field i_w diffusivity * 1e-8 dt 1"),
                              r"Fix sph/moisture: field i_w must name a per-atom vector d_name"),
    "moisture field missing": (dict(extra="fix dry all sph/moisture field d_none diffusivity * 1e-8 dt 1"),
                               r"Fix sph/moisture dry: field d_none is not a per-atom vector"),
    "moisture surface not d_": (dict(extra=WATER + "fix dry all sph/moisture field d_w diffusivity * 1e-8 "
                                           "dt 1 surface area"),
                                r"Fix sph/moisture: surface area must name a per-atom vector d_name"),
    "moisture surface missing": (dict(extra=WATER + "fix dry all sph/moisture field d_w diffusivity * 1e-8 "
                                            "dt 1 surface d_none"),
                                 r"Fix sph/moisture dry: surface d_none is not a per-atom vector"),
    "moisture surface is the field": (dict(extra=WATER + "fix dry all sph/moisture field d_w diffusivity * 1e-8 "
                                                 "dt 1 surface d_w"),
                                      r"Fix sph/moisture: surface d_w cannot be the water content field"),
    "moisture surface is a property": (dict(extra=WATER + "fix dry all sph/moisture field d_w diffusivity * 1e-8 "
                                                  "dt 1 property d_a 1 0.1 1.0 surface d_a"),
                                       r"Fix sph/moisture: surface d_a is also a property"),
    "moisture without diffusivity": (dict(extra=WATER + "fix dry all sph/moisture field d_w dt 1"),
                                     r"Fix sph/moisture dry: no diffusivity for atom type 1"),
    "moisture negative water": (dict(extra="fix water all property/atom d_w\nset group all d_w -0.1\n"
                                           "fix dry all sph/moisture field d_w diffusivity * 1e-8 dt 1"),
                                r"Fix sph/moisture dry: atom \d+ has a water content d_w that is negative"),
    "moisture unstable drying step": (dict(extra=WATER + "fix dry all sph/moisture field d_w diffusivity * 1e-8 dt 1000"),
                                      r"Fix sph/moisture dry: drying step dt 1000 exceeds the stable step"),
    "moisture factor not increasing": (dict(extra=WATER + "fix dry all sph/moisture field d_w diffusivity * 1e-8 "
                                                  "dt 1 diffusivity_factor 2 0.3 1 0.1 0.5"),
                                       r"Fix sph/moisture: the water contents of diffusivity_factor must increase"),
    "moisture factor negative": (dict(extra=WATER + "fix dry all sph/moisture field d_w diffusivity * 1e-8 "
                                            "dt 1 diffusivity_factor 2 0.1 -1 0.3 1"),
                                 r"Fix sph/moisture: diffusivity_factor point 1 \(0.1 -1\) must have"),
    "moisture factor too few points": (dict(extra=WATER + "fix dry all sph/moisture field d_w diffusivity * 1e-8 "
                                                  "dt 1 diffusivity_factor 3 0.1 1 0.3 1"),
                                       r"Illegal fix sph/moisture diffusivity_factor command: missing argument"),
    "moisture factor no points": (dict(extra=WATER + "fix dry all sph/moisture field d_w diffusivity * 1e-8 "
                                             "dt 1 diffusivity_factor 0"),
                                  r"Fix sph/moisture: diffusivity_factor needs at least one point, not 0"),
    "moisture property zero": (dict(extra=WATER + "fix s all property/atom d_s\nfix dry all sph/moisture field d_w "
                                          "diffusivity * 1e-8 dt 1 property d_s 2 0.1 8000 0.3 0"),
                               r"Fix sph/moisture: property point 2 \(0.3 0\) must have a finite water "
                               r"content and a value > 0"),
    "moisture property field missing": (dict(extra=WATER + "fix dry all sph/moisture field d_w diffusivity * 1e-8 "
                                                   "dt 1 property d_s 1 0.1 8000"),
                                        r"Fix sph/moisture dry: property d_s is not a per-atom vector"),
    "moisture property is the water": (dict(extra=WATER + "fix dry all sph/moisture field d_w diffusivity * 1e-8 "
                                                  "dt 1 property d_w 1 0.1 8000"),
                                       r"Fix sph/moisture: property d_w cannot be the water content field"),
    "moisture property twice": (dict(extra=WATER + "fix s all property/atom d_s\nfix dry all sph/moisture field d_w "
                                           "diffusivity * 1e-8 dt 1 property d_s 1 0.1 8000 property d_s 1 0.1 9000"),
                                r"Fix sph/moisture: property d_s is given twice"),
    "damage energy field with the brittle rule": (dict(extra="fix g all property/atom d_g\nset group all d_g 0.5\n"
                                                         "fix dmg all sph/damage model brittle strength 1 4000 "
                                                         "energy_field d_g"),
                                                  r"Fix sph/damage dmg: energy_field belongs to model softening"),
    "damage energy field not positive": (dict(extra="fix g all property/atom d_g\n"
                                                    "fix dmg all sph/damage strength 1 4000 energy_field d_g"),
                                         r"Fix sph/damage dmg: energy_field d_g holds a value that is not > 0"),
    "damage energy field that snaps back": (dict(extra="fix g all property/atom d_g\nset group all d_g 1e-6\n"
                                                       "fix dmg all sph/damage strength 1 4000 energy_field d_g"),
                                            r"Fix sph/damage dmg: the crack band of atom \d+ .* would snap back"),
    "moisture without fix sph/solid": (dict(fix_style="nve", extra=WATER + "fix dry all sph/moisture "
                                                      "field d_w diffusivity * 1e-8 dt 1 shrinkage 0.2 0.1"),
                                                 r"(Fix sph/moisture requires fix sph/solid|a run needs fix sph/solid)"),
    "moisture fixed group missing": (dict(extra=WATER + "fix dry all sph/moisture field d_w diffusivity * 1e-8 "
                                                "dt 1 fixed nowhere"),
                                     r"Fix sph/moisture: fixed group nowhere does not exist"),
    "moisture wrong atom style": (dict(atom_style="atomic", set_lines="mass 1 1e-6",
                                       extra="fix dry all sph/moisture field d_w diffusivity * 1e-8 dt 1"),
                                  r"(Fix sph/moisture requires atom_style sph/solid|Pair style sph/solid requires atom_style sph/solid)"),
    # compute sph/cracks
    "cracks bin zero": (dict(extra="compute c all sph/cracks bin 0"),
                        r"Compute sph/cracks: bin width 0 must be > 0"),
    "cracks threshold above one": (dict(extra="compute c all sph/cracks threshold 2"),
                                   r"threshold 2 must lie in \(0, 1\]"),
    "cracks open zero": (dict(extra="compute c all sph/cracks open 0"),
                         r"Compute sph/cracks: open 0 must lie in \(0, 1\]"),
    "cracks open above one": (dict(extra="compute c all sph/cracks open 1.5"),
                              r"Compute sph/cracks: open 1.5 must lie in \(0, 1\]"),
    "cracks piece negative": (dict(extra="compute c all sph/cracks piece -1e-3"),
                              r"Compute sph/cracks: piece -1e-3 must be a length >= 0"),
    "cracks axis z": (dict(extra="compute c all sph/cracks axis z"),
                      r"Compute sph/cracks: axis z must be x or y"),
    "cracks wrong atom style": (dict(atom_style="atomic", set_lines="mass 1 1e-6",
                                     extra="compute c all sph/cracks"),
                                r"Compute sph/cracks requires atom_style sph/solid"),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_bad_input_is_a_clear_error(lmp_run, case):
    change, expected = CASES[case]
    settings = dict(GOOD, **change)
    text = BASE.format(**settings).replace("{potentials}", str(POTENTIALS))
    # the 'timestep' line of the base comes after the extra lines: a bad time step goes last
    if "timestep 1e-4" in settings["extra"]:
        text = text.replace("timestep        1e-7\n", "")
    output = lmp_run.script(text, expect_error=True)
    message = lammps_error(output)
    assert re.search(expected, message), f"unexpected error for {case!r}: {message!r}"


def test_good_input_runs(lmp_run):
    """The base input itself is valid, so each case above fails for its own reason."""
    output = lmp_run.script(BASE.format(**GOOD))
    assert "ERROR" not in output


@pytest.mark.parametrize("energy, expected", [
    ("0", r"Pair coeff sph/solid: fracture energy 0 of material soil in file .* must be > 0"),
    ("-0.5", r"fracture energy -0\.5 of material soil"),
    ("0.5 1", r"material soil in file .* has more than the five values")])
def test_bad_material_file_is_a_clear_error(lmp_run, tmp_path, energy, expected):
    """A material file's G_f, where a line gives one, obeys pair_coeff's rule (> 0)."""
    material = tmp_path / "soil.sphsoil"
    material.write_text(f"# name E nu rho0 sigma_t G_f\nsoil 4e6 0.2 1330 4000 {energy}\n")
    settings = dict(GOOD, pair_coeff=f"pair_coeff 1 1 file {material} soil")
    message = lammps_error(lmp_run.script(BASE.format(**settings), expect_error=True))
    assert re.search(expected, message), f"unexpected error for G_f {energy!r}: {message!r}"


def test_material_file_without_fracture_energy_runs(lmp_run, tmp_path):
    """G_f is optional in a material file, as in pair_coeff: a line of four values runs."""
    material = tmp_path / "soil.sphsoil"
    material.write_text("soil 4e6 0.2 1330 4000\n")
    output = lmp_run.script(BASE.format(**dict(GOOD, pair_coeff=f"pair_coeff 1 1 file {material} soil")))
    assert "ERROR" not in output
