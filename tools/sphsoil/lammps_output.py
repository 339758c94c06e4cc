"""Readers for the LAMMPS output the examples write: log thermo tables and text dumps."""

import pathlib
import sys

import numpy as np


def _log_file_reader():
    """LAMMPS's own log reader (lammps.formats), from the build when it is not installed."""
    try:
        from lammps.formats import LogFile
    except ImportError:
        sys.path.append(str(pathlib.Path(__file__).resolve().parents[2] / "build" / "python"))
        from lammps.formats import LogFile
    return LogFile


def thermo_runs(log_path):
    """Thermo tables of a LAMMPS log file, one dict {column: array} per run."""
    log = _log_file_reader()(str(log_path))
    return [{k: np.array(v) for k, v in run.items()} for run in log.runs]


def dump_frames(path):
    """Frames of a 'dump custom' text file: yields (step, box, {column: array})."""
    with open(path) as f:
        while True:
            line = f.readline()
            if not line:
                return
            if not line.startswith("ITEM: TIMESTEP"):
                continue
            step = int(f.readline())
            f.readline()
            natoms = int(f.readline())
            f.readline()
            box = np.array([[float(w) for w in f.readline().split()[:2]] for _ in range(3)])
            columns = f.readline().split()[2:]
            data = np.loadtxt([f.readline() for _ in range(natoms)], ndmin=2)
            yield step, box, {c: data[:, k] for k, c in enumerate(columns)}


def last_frame(path):
    """The last frame of a 'dump custom' text file, (step, box, {column: array}), holding
    one frame at a time; ValueError when it has none."""
    frame = None
    for frame in dump_frames(path):
        pass
    if frame is None:
        raise ValueError(f"{path} holds no frame")
    return frame


def loop_times(log_path):
    """Wall-clock 'Loop time' of each run in a log file, in seconds."""
    times = []
    with open(log_path) as f:
        for line in f:
            if line.startswith("Loop time of"):
                times.append(float(line.split()[3]))
    return times


def last_crack_positions(path):
    """The cracks of the last reading of a crack_positions.dat (fix ave/time mode vector on
    compute sph/cracks): an array of rows (reference position, depth, through flag), one per
    crack, in the compute's order."""
    blocks, rows = [], None
    with open(path) as f:
        for line in f:
            words = line.split()
            if not words or words[0].startswith("#"):
                continue
            if len(words) == 2:    # "step rows": a new reading
                rows = []
                blocks.append(rows)
            elif rows is not None:
                rows.append([float(w) for w in words[1:]])
    if not blocks:
        raise ValueError(f"{path} holds no reading")
    cracks = np.array(blocks[-1]).reshape(-1, 3)
    return cracks[cracks[:, 1] > 0.0]
