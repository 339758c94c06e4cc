"""The oscillating plate of Gray, Monaghan & Swift (2001): theory and tip-signal analysis."""

import math

import numpy as np

KL = 1.875    # first bending mode of a clamped-free beam


def theory_period(length=0.2, thickness=0.02, youngs=2.0e6, poisson=0.3975, density=1000.0,
                  plane_strain=True):
    """Euler-Bernoulli period of the first mode: omega^2 = E' H^2 k^4 / (12 rho)."""
    k = KL / length
    modulus = youngs / (1.0 - poisson**2) if plane_strain else youngs
    omega = math.sqrt(modulus * thickness**2 * k**4 / (12.0 * density))
    return 2.0 * math.pi / omega


def zero_crossings(t, y):
    """Times where y changes sign, linearly interpolated, after t[0]."""
    t, y = np.asarray(t), np.asarray(y)
    s = np.sign(y)
    idx = np.where(s[:-1] * s[1:] < 0)[0]
    return t[idx] - y[idx] * (t[idx + 1] - t[idx]) / (y[idx + 1] - y[idx])


def period_from_crossings(t, y, min_crossings=5):
    """Period from successive zero crossings of the tip deflection: two periods need five
    crossings.  Returns (period, crossings) or (None, crossings) when there are too few."""
    crossings = zero_crossings(t, y)
    if len(crossings) < min_crossings:
        return None, crossings
    # half periods between consecutive crossings, least-squares over all of them
    n = np.arange(len(crossings))
    slope = np.polyfit(n, crossings, 1)[0]
    return 2.0 * slope, crossings


def tip_period(tip_file):
    """Period of a tip.dat (time, deflection) file: over two periods (four crossings) where
    the run holds them, else over the one it holds.  Returns (period or None, crossings)."""
    t, y = np.loadtxt(tip_file, unpack=True)
    for crossings in (4, 3):
        period, _ = period_from_crossings(np.r_[0.0, t[1:]], np.r_[0.0, y[1:]],
                                          min_crossings=crossings)
        if period is not None:
            return period, crossings
    return None, 0
