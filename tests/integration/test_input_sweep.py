"""The bad-input sweep: every argument of every style of the package, wrong in turn.

Each style is described once by a valid command whose tokens carry their domain.  From it the
sweep makes every variant: each argument missing, an extra argument, and each value replaced
by what its domain forbids (negative, zero, out of range, NaN, infinity, a word where a number
belongs, a real where an integer belongs) or by an edge its domain allows.  A forbidden value
must end in a clean LAMMPS error (exit status 1, no signal, no hang) whose ERROR line or
'Last input line' names the style and whose ERROR line names the argument or its value; an
allowed edge must run.  Wrong atom style and wrong dimension are swept for every style too.
"""

import json
import math
import os
import pathlib
import re
import select
import subprocess
import sys
import tempfile

import pytest

from conftest import LMP, POTENTIALS, ROOT, mpirun

HERE = pathlib.Path(__file__).resolve().parent

SETUP = """
units           si
dimension       {dimension}
boundary        s s {zboundary}
atom_style      {atom_style}
atom_modify     map array
comm_modify     vel yes
lattice         {lattice} 0.001
region          box block 0 4 0 4 {zrange}
create_box      1 box
create_atoms    1 box
{masses}
region          low block INF INF INF INF INF 0.5
group           low region low
group           material subtract all low
"""
SETUP_3D = dict(dimension=3, zboundary="s", lattice="sc", zrange="0 4",
                atom_style="sph/solid",
                masses="set group all mass 1e-6\nset group all sph/rho 1000")
SETUP_2D = dict(dimension=2, zboundary="p", lattice="sq", zrange="-0.5 0.5",
                atom_style="sph/solid",
                masses="set group all mass 1e-3\nset group all sph/rho 1000")

PAIR = "pair_style sph/solid 0.001\npair_coeff 1 1 4e6 0.2 1330\n"
INTEGRATE = "fix integrate all sph/solid\n"
RUN = "timestep 1e-7\nrun 2\n"


# --- domains: what a value may be, and the values that probe it --------------------------

class Real:
    """A real number in an interval; lo/hi of None are unbounded, open ends are excluded."""

    def __init__(self, name, lo=None, hi=None, lo_open=True, hi_open=True, optional=False):
        self.name, self.lo, self.hi, self.lo_open, self.hi_open = name, lo, hi, lo_open, hi_open
        self.optional = optional

    def allows(self, text):
        try:
            value = float(text)
        except ValueError:
            return False
        if not math.isfinite(value):
            return False
        if self.lo is not None and (value < self.lo or (self.lo_open and value == self.lo)):
            return False
        if self.hi is not None and (value > self.hi or (self.hi_open and value == self.hi)):
            return False
        return True

    def probes(self):
        values = ["nan", "inf", "-inf", "abc", "1.0.0"]
        for edge in (self.lo, self.hi):
            if edge is not None:
                values.append(repr(float(edge)))
        if self.lo is not None:
            values.append(repr(float(self.lo) - 1.0))
        if self.hi is not None:
            values += [repr(float(self.hi) + 1.0), "1e300"]
        return values


class Integer(Real):
    def allows(self, text):
        return (re.fullmatch(r"[+-]?\d+", text) is not None and abs(int(text)) < 2**63
                and super().allows(text))

    def probes(self):
        values = ["nan", "inf", "abc", "2.5", "1e3", "99999999999999999999"]
        if self.lo is not None:
            values += [str(int(self.lo)), str(int(self.lo) - 1)]
        if self.hi is not None:
            values += [str(int(self.hi)), str(int(self.hi) + 1)]
        return values


class Word:
    """One of a fixed set of words."""

    def __init__(self, name, *choices, optional=False):
        self.name, self.choices, self.optional = name, choices, optional

    def allows(self, text):
        return text in self.choices

    def probes(self):
        return ["maybe", "1"]


class Boolean(Word):
    """yes/no, and any further words the keyword takes."""

    def __init__(self, name, *more):
        super().__init__(name, "yes", "no", "on", "off", "true", "false", "1", "0", *more)

    def probes(self):
        return ["maybe", "2"]


class Types(Word):
    """An atom type or range of the one-type box."""

    def allows(self, text):
        return text in ("1", "*", "1*", "*1", "1*1")

    def probes(self):
        return ["0", "2", "-1", "a", "1.5", "*2"]


class Keyword:
    """A keyword: a misspelt one is an unknown keyword; dropping its values is 'missing'."""

    def __init__(self, word):
        self.name = word


class Fixed:
    """A token the sweep leaves alone (IDs, group names, the style name)."""

    def __init__(self, name):
        self.name = name


# --- the styles -------------------------------------------------------------------------

# fix sph/moisture's two forms share their setup and their first tokens
MOISTURE_SETUP = (PAIR + INTEGRATE + "fix water all property/atom d_w\nset group all d_w 0.3\n"
                  "region top block INF INF INF INF 3 INF\n")
MOISTURE_TOKENS = [("fix", Fixed("command")), ("dry", Fixed("ID")), ("all", Fixed("group")),
                   ("sph/moisture", Fixed("style")),
                   ("field", Keyword("field")), ("d_w", Word("field", "d_w")),
                   ("diffusivity", Keyword("diffusivity")),
                   ("*", Types("types")), ("1e-8", Real("diffusivity", lo=0.0, lo_open=False)),
                   ("dt", Keyword("dt")), ("1e-3", Real("dt", lo=0.0))]

# each entry: style name, the context before and after the command, its annotated tokens,
# and the command word that introduces it
STYLES = {
    "pair_style sph/solid": dict(
        style="sph/solid", before="", after="pair_coeff 1 1 4e6 0.2 1330\n" + INTEGRATE + RUN,
        tokens=[("pair_style", Fixed("command")), ("sph/solid", Fixed("style")),
                ("0.001", Real("particle spacing", lo=0.0)),
                ("hdx", Keyword("hdx")), ("1.3", Real("hdx", 1.0, 3.0, False, False)),
                ("viscosity", Keyword("viscosity")), ("1", Real("viscosity", lo=0.0, lo_open=False)),
                ("1", Real("viscosity", lo=0.0, lo_open=False)),
                ("artificial_stress", Keyword("artificial_stress")),
                ("0.3", Real("epsilon", 0.0, 1.0, True, False)),
                ("4", Integer("exponent", 1, 16, False, False)),
                ("mean_free", Word("form", "mean_free", "gray", optional=True)),
                ("hourglass", Keyword("hourglass")),
                ("0.3", Real("hourglass", 0.0, 1.0, False, False)),
                ("gradient_correction", Keyword("gradient_correction")),
                ("yes", Boolean("gradient_correction")),
                ("continuity", Keyword("continuity")), ("no", Boolean("continuity"))]),
    "pair_coeff sph/solid": dict(
        style=("sph/solid", "pair_coeff"), before="pair_style sph/solid 0.001\n", after=INTEGRATE + RUN,
        tokens=[("pair_coeff", Fixed("command")), ("1", Types("type")), ("1", Types("type")),
                ("4e6", Real("Young's modulus", lo=0.0)),
                ("0.2", Real("Poisson's ratio", -1.0, 0.5)),
                ("1330", Real("reference density", lo=0.0)),
                ("4000", Real("tensile strength", lo=0.0, optional=True)),
                ("0.5", Real("fracture energy", lo=0.0, optional=True))]),
    "pair_coeff sph/solid file": dict(
        style=("sph/solid", "pair_coeff"), before="pair_style sph/solid 0.001\n", after=INTEGRATE + RUN,
        tokens=[("pair_coeff", Fixed("command")), ("1", Types("type")), ("1", Types("type")),
                ("file", Keyword("file")),
                (f"{POTENTIALS}/mining_waste.sphsoil", Word("file", f"{POTENTIALS}/mining_waste.sphsoil")),
                ("mining_waste", Word("material", "mining_waste"))]),
    "fix sph/solid": dict(
        style="sph/solid", before=PAIR, after=RUN,
        tokens=[("fix", Fixed("command")), ("integrate", Fixed("ID")), ("all", Fixed("group")),
                ("sph/solid", Fixed("style")), ("cfl", Keyword("cfl")),
                ("0.3", Real("cfl", 0.0, 1.0, True, False))]),
    "fix sph/shrink steps": dict(
        style="sph/shrink", before=PAIR + INTEGRATE, after=RUN,
        tokens=[("fix", Fixed("command")), ("dry", Fixed("ID")), ("all", Fixed("group")),
                ("sph/shrink", Fixed("style")), ("ramp", Keyword("ramp")),
                ("steps", Word("ramp", "steps", "time")),
                ("10", Integer("ramp length", lo=0.0)),
                ("strain", Keyword("strain")), ("0.05", Real("strain", 0.0, 1.0)),
                ("rule", Keyword("rule")), ("eigenstrain", Word("rule", "paper", "eigenstrain")),
                ("taper", Keyword("taper")),
                ("4", Real("taper", 0.0, 10.0, lo_open=False, hi_open=False))]),
    "fix sph/shrink control": dict(
        style="sph/shrink", before=PAIR + INTEGRATE, after=RUN,
        tokens=[("fix", Fixed("command")), ("dry", Fixed("ID")), ("all", Fixed("group")),
                ("sph/shrink", Fixed("style")), ("ramp", Keyword("ramp")),
                ("time", Word("ramp", "steps", "time")),
                ("1e-6", Real("ramp length", lo=0.0)),
                ("control", Keyword("control")), ("kinetic", Word("control", "kinetic")),
                ("0.01", Real("control kinetic ratio", 0.0, 1.0, True, False)),
                ("every", Keyword("every")), ("5", Integer("control every", lo=1, lo_open=False)),
                ("hold", Keyword("hold")), ("1e-6", Real("control hold", lo=0.0)),
                ("law", Keyword("law")), ("scale", Word("control law", "hold", "scale")),
                ("steady", Keyword("steady")), ("2e-6", Real("control steady", lo=0.0)),
                ("smooth", Keyword("smooth")),
                ("4e-6", Real("control smooth", lo=0.0, lo_open=False))]),
    "fix sph/shrink time": dict(
        style="sph/shrink", before=PAIR + INTEGRATE, after=RUN,
        tokens=[("fix", Fixed("command")), ("dry", Fixed("ID")), ("all", Fixed("group")),
                ("sph/shrink", Fixed("style")), ("ramp", Keyword("ramp")),
                ("time", Word("ramp", "steps", "time")),
                ("1e-6", Real("ramp length", lo=0.0))]),
    "fix sph/damage softening": dict(
        style="sph/damage", before=PAIR + INTEGRATE, after=RUN,
        tokens=[("fix", Fixed("command")), ("dmg", Fixed("ID")), ("all", Fixed("group")),
                ("sph/damage", Fixed("style")),
                ("model", Keyword("model")), ("softening", Word("model", "softening", "brittle")),
                ("law", Keyword("law")), ("exponential", Word("law", "linear", "exponential")),
                ("strength", Keyword("strength")),
                ("*", Types("types")), ("4000", Real("strength", lo=0.0)),
                ("energy", Keyword("energy")),
                ("*", Types("types")), ("0.5", Real("energy", lo=0.0)),
                ("band", Keyword("band")), ("1.7", Real("band", 0.0, 100.0, True, False)),
                ("cut", Keyword("cut")),
                ("yes", Boolean("cut", "through"))]),
    "fix sph/damage split fixed": dict(
        style="sph/damage", before=PAIR + INTEGRATE, after=RUN,
        tokens=[("fix", Fixed("command")), ("dmg", Fixed("ID")), ("all", Fixed("group")),
                ("sph/damage", Fixed("style")),
                ("strength", Keyword("strength")),
                ("*", Types("types")), ("4000", Real("strength", lo=0.0)),
                ("energy", Keyword("energy")),
                ("*", Types("types")), ("0.5", Real("energy", lo=0.0)),
                ("split", Keyword("split")), ("fixed", Word("split", "fixed")),
                ("0.3", Real("retention", 0.0, 1.0, False, False)),
                ("friction", Keyword("friction")), ("0.5", Real("friction", lo=0.0, lo_open=False))]),
    "fix sph/damage brittle": dict(
        style="sph/damage", before=PAIR + INTEGRATE, after=RUN,
        tokens=[("fix", Fixed("command")), ("dmg", Fixed("ID")), ("all", Fixed("group")),
                ("sph/damage", Fixed("style")),
                ("model", Keyword("model")), ("brittle", Word("model", "softening", "brittle")),
                ("strength", Keyword("strength")),
                ("*", Types("types")), ("4000", Real("strength", lo=0.0)),
                ("residual", Keyword("residual")), ("keep", Word("residual", "keep", "release")),
                ("cut", Keyword("cut")),
                ("no", Boolean("cut", "through"))]),
    "fix sph/damage strength_field": dict(
        style="sph/damage", before=PAIR + INTEGRATE + "fix prop all property/atom d_s\n"
        "set group all d_s 4000\n", after=RUN,
        tokens=[("fix", Fixed("command")), ("dmg", Fixed("ID")), ("all", Fixed("group")),
                ("sph/damage", Fixed("style")),
                ("model", Keyword("model")), ("brittle", Word("model", "softening", "brittle")),
                ("strength_field", Keyword("strength_field")),
                ("d_s", Word("strength field", "d_s"))]),
    "fix sph/damage energy_field": dict(
        style="sph/damage", before=PAIR + INTEGRATE + "fix prop all property/atom d_g\n"
        "set group all d_g 0.5\n", after=RUN,
        tokens=[("fix", Fixed("command")), ("dmg", Fixed("ID")), ("all", Fixed("group")),
                ("sph/damage", Fixed("style")),
                ("model", Keyword("model")), ("softening", Word("model", "softening")),
                ("strength", Keyword("strength")),
                ("*", Types("types")), ("4000", Real("strength", lo=0.0)),
                ("energy_field", Keyword("energy_field")),
                ("d_g", Word("energy field", "d_g"))]),
    "fix sph/wall": dict(
        style="sph/wall", before=PAIR + "fix integrate material sph/solid\n", after=RUN,
        tokens=[("fix", Fixed("command")), ("base", Fixed("ID")), ("low", Fixed("group")),
                ("sph/wall", Fixed("style")),
                ("zlo", Word("face", "zlo")),
                ("0.0005", Real("plane", 0.0, 0.001)),
                ("velocity", Keyword("velocity")),
                ("0", Real("velocity")), ("0", Real("velocity")), ("0", Real("velocity")),
                ("beta_max", Keyword("beta_max")),
                ("1.5", Real("beta_max", lo=1.0, lo_open=False)),
                ("shear_strength", Keyword("shear_strength")),
                ("2000", Real("shear_strength", lo=0.0)),
                ("shear_stiffness", Keyword("shear_stiffness")),
                ("1e9", Real("shear_stiffness", lo=0.0))]),
    "fix sph/moisture": dict(
        style="sph/moisture", before=MOISTURE_SETUP, after=RUN,
        tokens=MOISTURE_TOKENS + [
                ("every", Keyword("every")), ("2", Integer("every", lo=1, lo_open=False)),
                ("evaporation", Keyword("evaporation")), ("flux", Word("evaporation", "flux")),
                ("1e-4", Real("evaporation flux", lo=0.0, lo_open=False)),
                ("residual", Keyword("residual")),
                ("0.05", Real("evaporation residual", lo=0.0, lo_open=False)),
                ("region", Keyword("region")), ("top", Word("evaporation region", "top")),
                ("fixed", Keyword("fixed")), ("low", Word("fixed group", "low")),
                ("sealed", Keyword("sealed")), ("no", Boolean("sealed")),
                ("crack_faces", Keyword("crack_faces")),
                ("yes", Boolean("crack_faces", "open")),
                ("shrinkage", Keyword("shrinkage")),
                ("0.2", Real("shrinkage coefficient", lo=0.0)),
                ("0.1", Real("shrinkage limit", lo=0.0, lo_open=False)),
                ("rule", Keyword("rule")), ("eigenstrain", Word("shrinkage rule", "paper", "eigenstrain")),
                ("control", Keyword("control")), ("kinetic", Word("control", "kinetic")),
                ("0.01", Real("control kinetic ratio", 0.0, 1.0, True, False)),
                ("hold", Keyword("hold")), ("5", Integer("control hold", lo=1, lo_open=False))]),
    "fix sph/moisture transfer": dict(
        style="sph/moisture", before=MOISTURE_SETUP, after=RUN,
        tokens=MOISTURE_TOKENS + [
                ("evaporation", Keyword("evaporation")),
                ("transfer", Word("evaporation", "flux", "transfer")),
                ("1e-4", Real("evaporation transfer coefficient", lo=0.0)),
                ("0.05", Real("evaporation transfer air water content", lo=0.0, lo_open=False)),
                ("region", Keyword("region")), ("top", Word("evaporation region", "top"))]),
    "compute sph/cracks": dict(
        style="sph/cracks", before=PAIR + INTEGRATE, after="thermo_style custom step c_cracks[1]\n" + RUN,
        tokens=[("compute", Fixed("command")), ("cracks", Fixed("ID")), ("all", Fixed("group")),
                ("sph/cracks", Fixed("style")), ("axis", Keyword("axis")),
                ("x", Word("axis", "x", "y")),
                ("bin", Keyword("bin")), ("0.002", Real("bin width", lo=0.0)),
                ("threshold", Keyword("threshold")),
                ("0.5", Real("threshold", 0.0, 1.0, True, False)),
                ("open", Keyword("open")), ("0.9", Real("open", 0.0, 1.0, True, False)),
                ("depth", Keyword("depth")), ("1e-3", Real("depth", lo=0.0, lo_open=False)),
                ("piece", Keyword("piece")), ("2e-3", Real("piece", lo=0.0, lo_open=False))]),
}

def variants(style):
    """(label, command tokens, expected outcome) for every wrong or edge input of one style."""
    tokens = STYLES[style]["tokens"]
    words = [t for t, _ in tokens]
    out = []
    # what a 'missing argument' error names: the keyword the value belongs to, or the command
    owner = STYLES[style]["style"]
    for k, (text, domain) in enumerate(tokens):
        if isinstance(domain, Fixed):
            continue
        if isinstance(domain, Keyword):
            owner = text
            # the keyword with nothing after it, and the keyword misspelt
            out.append((f"{domain.name} missing its value", words[:k + 1], "error", domain.name))
            out.append((f"keyword {text} misspelt", words[:k] + [text + "x"] + words[k + 1:],
                        "error", text + "x"))
            continue
        # a positional value or a keyword's value left off: the command stops before it
        if domain.optional:
            out.append((f"{domain.name} left out (optional)", words[:k], "runs", None))
        else:
            out.append((f"{domain.name} missing", words[:k], "error", owner))
        for probe in domain.probes():
            if probe == text:
                continue
            changed = words[:k] + [probe] + words[k + 1:]
            if domain.allows(probe):
                out.append((f"{domain.name} = {probe} (allowed)", changed, "runs", None))
            else:
                out.append((f"{domain.name} = {probe}", changed, "error", probe))
    out.append(("extra argument", words + ["7"], "error", "7"))
    return out


# a wrong atom style may be caught by whichever of the package's styles comes first
ALL_STYLES = ("sph/solid", "sph/shrink", "sph/damage", "sph/wall", "sph/cracks", "sph/moisture")
CASES = [(style, *v) for style in STYLES for v in variants(style)]


def script(style, command, setup=SETUP_3D):
    spec = STYLES[style]
    return SETUP.format(**setup) + spec["before"] + " ".join(command) + "\n" + spec["after"]


class Worker:
    """sweep_worker.py in its own process: a crash or hang fails the input that caused it."""

    def __init__(self):
        self.proc = None
        self.stderr = tempfile.TemporaryFile(mode="w+")

    def start(self):
        # the build's lammps module, as for lmp itself when the tests run outside CTest
        path = os.pathsep.join(filter(None, [os.environ.get("PYTHONPATH"),
                                             str(ROOT / "build" / "python")]))
        self.proc = subprocess.Popen([sys.executable, str(HERE / "sweep_worker.py")],
                                     stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                     stderr=self.stderr, text=True,
                                     env=dict(os.environ, PYTHONPATH=path))

    def run(self, text, timeout=60):
        if self.proc is None or self.proc.poll() is not None:
            self.start()
        self.proc.stdin.write(json.dumps({"script": text}) + "\n")
        self.proc.stdin.flush()
        ready, _, _ = select.select([self.proc.stdout], [], [], timeout)
        if not ready:
            self.proc.kill()
            self.proc = None
            pytest.fail(f"no answer within {timeout} s: a hang")
        line = self.proc.stdout.readline()
        if not line:
            status = self.proc.wait()
            self.proc = None
            self.stderr.seek(0)
            pytest.fail(f"LAMMPS crashed (exit status {status}):\n{self.stderr.read()[-2000:]}")
        return json.loads(line)

    def close(self):
        if self.proc is not None:
            self.proc.stdin.close()
            self.proc.wait(timeout=30)


@pytest.fixture(scope="module")
def worker():
    w = Worker()
    yield w
    w.close()


def run_on_ranks(workdir, text, nprocs):
    """lmp on nprocs MPI ranks: the error as the worker reports it, from lmp's output."""
    path = workdir / "in.sweep"
    path.write_text(text)
    cmd = mpirun(nprocs) + [LMP, "-in", str(path), "-log", "none", "-nocite"]
    proc = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True, timeout=120)
    output = proc.stdout + proc.stderr
    assert proc.returncode > 0, f"no clean exit (status {proc.returncode}):\n{output[-2000:]}"
    errors = re.findall(r"ERROR(?: on proc \d+)?: (.*)", output)
    last_line = re.search(r"Last input line: (.*)", output)
    return {"status": "error", "message": "ERROR: " + errors[0] if errors else output[-2000:],
            "command": last_line.group(1) if last_line else ""}


def check_clean_error(answer, style, naming):
    assert answer["status"] == "error", f"accepted: {answer}"
    message = answer["message"]
    assert message.startswith("ERROR"), message
    context = message + " " + answer["command"]
    names = (style,) if isinstance(style, str) else style
    assert any(n in context for n in names), f"the error does not name {names}: {message!r}"
    namings = (naming,) if isinstance(naming, str) else naming
    alternatives = set(namings) | {n.lower() for n in namings} | {n.strip("*") for n in namings}
    for n in namings:
        try:
            alternatives |= {f"{float(n):g}", repr(float(n))}
        except ValueError:
            pass
    assert any(a in message for a in alternatives), \
        f"the error does not name the argument {naming!r}: {message!r}"


def check_runs(answer):
    assert answer["status"] == "ok", f"valid input failed: {answer}"
    assert answer["thermo"] and not answer["non_finite"], f"non-finite thermo output: {answer}"


@pytest.mark.parametrize("style,label,command,expected,naming", CASES,
                         ids=[f"{c[0]}: {c[1]}" for c in CASES])
def test_sweep(worker, style, label, command, expected, naming):
    answer = worker.run(script(style, command))
    if expected == "runs":
        check_runs(answer)
    else:
        check_clean_error(answer, STYLES[style]["style"], naming)


@pytest.mark.parametrize("style", sorted(STYLES))
def test_valid_command_runs(worker, style):
    """The unchanged command runs, so each variant fails for its own reason."""
    command = [t for t, _ in STYLES[style]["tokens"]]
    check_runs(worker.run(script(style, command)))


@pytest.mark.parametrize("style", sorted(STYLES))
def test_wrong_atom_style(worker, style):
    command = [t for t, _ in STYLES[style]["tokens"]]
    setup = dict(SETUP_3D, atom_style="atomic", masses="mass 1 1e-6")
    answer = worker.run(script(style, command, setup))
    check_clean_error(answer, ALL_STYLES, "atom_style sph/solid")


@pytest.mark.parametrize("style", sorted(STYLES))
def test_two_dimensions(worker, style):
    """In 2d each style either runs or refuses what has no meaning there (a z wall)."""
    command = [t for t, _ in STYLES[style]["tokens"]]
    if style == "fix sph/wall":
        check_clean_error(worker.run(script(style, command, SETUP_2D)), "sph/wall", "zlo")
        # the same wall on the 2d y face, without a z velocity, runs
        command = [t.replace("zlo", "ylo") for t in command]
        text = script(style, command, SETUP_2D).replace(
            "region          low block INF INF INF INF INF 0.5",
            "region          low block INF INF INF 0.5 INF INF")
        check_runs(worker.run(text))
    else:
        check_runs(worker.run(script(style, command, SETUP_2D)))


@pytest.mark.parametrize("style", sorted(STYLES))
def test_error_on_two_ranks_does_not_hang(tmp_path, style):
    """Each style's first 'missing' variant on two MPI ranks: all ranks stop together."""
    label, command, _, naming = next(v for v in variants(style) if v[2] == "error")
    answer = run_on_ranks(tmp_path, script(style, command), nprocs=2)
    check_clean_error(answer, STYLES[style]["style"], naming)


def test_the_sweep_is_large():
    """The count the closing note reports, and a guard against the table shrinking."""
    errors = sum(1 for c in CASES if c[3] == "error")
    allowed = sum(1 for c in CASES if c[3] == "runs")
    print(f"{len(STYLES)} commands, {errors} wrong inputs, {allowed} allowed edges")
    assert errors >= 150
