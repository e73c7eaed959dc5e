"""Finite temperature: the critical velocity v_cr(T), its linear law, the exponent above it,
and the COR > 1 events at low v checked against Tasaki's bound.

Definition of v_cr (documented here, used everywhere): for each temperature T, take the
sample-mean COR at every impact velocity of the grid and its drop below the T = 0 curve,
d(v) = e_0(v) - <e>_T(v). v_cr(T) is the smallest v at which d reaches MARGIN, located by
linear interpolation of d in ln v between the two grid points that bracket the first
crossing. Its uncertainty comes from a bootstrap over the samples at each velocity.
"""

import math

import numpy as np

MARGIN = 0.1            # COR drop below the T = 0 curve that marks the critical velocity
BOOTSTRAP_REPLICAS = 2000
BOOTSTRAP_SEED = 20010107  # fixed, so the tables are reproducible


def crossing_velocity(velocities, drops, margin=MARGIN):
    """Smallest v where `drops` first reaches `margin`, interpolated in ln v.

    NaN if it never does, and NaN if it already does at the first velocity (the crossing is
    then below the grid and cannot be located).
    """
    v = np.asarray(velocities, dtype=float)
    d = np.asarray(drops, dtype=float)
    above = np.flatnonzero(d >= margin)
    if above.size == 0:
        return math.nan
    k = above[0]
    if k == 0:
        return math.nan
    x0, x1 = math.log(v[k - 1]), math.log(v[k])
    return float(math.exp(x0 + (margin - d[k - 1]) * (x1 - x0) / (d[k] - d[k - 1])))


def critical_velocity(velocities, reference, samples, margin=MARGIN,
                      replicas=BOOTSTRAP_REPLICAS, seed=BOOTSTRAP_SEED):
    """v_cr at one temperature with its bootstrap spread.

    velocities  (V,) sorted impact velocities, c
    reference   (V,) T = 0 COR at those velocities
    samples     (V, S) COR of S samples at each velocity (NaN where a sample is missing)
    Returns dict(v_cr, std, low, high, replicas) with a 68 % percentile interval [low, high];
    `replicas` holds every bootstrap value, for fits that propagate them.
    """
    samples = np.asarray(samples, dtype=float)
    reference = np.asarray(reference, dtype=float)
    value = crossing_velocity(velocities, reference - np.nanmean(samples, axis=1), margin)
    rng = np.random.default_rng(seed)
    n = samples.shape[1]
    boot = np.empty(replicas)
    for r in range(replicas):
        pick = rng.integers(0, n, size=samples.shape)
        resampled = np.take_along_axis(samples, pick, axis=1)
        boot[r] = crossing_velocity(velocities, reference - np.nanmean(resampled, axis=1), margin)
    finite = boot[np.isfinite(boot)]
    if finite.size < replicas // 2:
        return {"v_cr": value, "std": math.nan, "low": math.nan, "high": math.nan, "replicas": boot}
    low, high = np.percentile(finite, [16, 84])
    return {"v_cr": value, "std": float(np.std(finite, ddof=1)), "low": float(low),
            "high": float(high), "replicas": boot}


def linear_fit_with_bootstrap(temperatures, values, replicas):
    """Fit v_cr = a T + b to the central values and to each bootstrap replica.

    temperatures (K,), values (K,), replicas (K, B). Returns a, b and their 95 % intervals
    from the replicas (the replicas of different temperatures are independent).
    """
    t = np.asarray(temperatures, dtype=float)
    a, b = np.polyfit(t, np.asarray(values, dtype=float), 1)
    boot = np.asarray(replicas, dtype=float)
    good = np.all(np.isfinite(boot), axis=0)
    fits = np.array([np.polyfit(t, boot[:, r], 1) for r in np.flatnonzero(good)]).reshape(-1, 2)
    if len(fits):
        a_95 = [float(x) for x in np.percentile(fits[:, 0], [2.5, 97.5])]
        b_95 = [float(x) for x in np.percentile(fits[:, 1], [2.5, 97.5])]
    else:  # no replica has a v_cr at every temperature: no interval
        a_95 = b_95 = [math.nan, math.nan]
    residual = np.asarray(values) - (a * t + b)
    return {"a": float(a), "b": float(b), "a_95": a_95,
            "b_95": b_95, "replicas_used": int(good.sum()),
            "max_residual": float(np.max(np.abs(residual))),
            "temperatures": t.tolist()}


def power_law_exponent(scaled_velocities, cors, low=1.0, high=None):
    """x in e ~ v^-x from a straight line in log-log over low < v/v_cr (< high).

    Returns dict(x, x_std, points) with the standard error from the least-squares fit.
    """
    s = np.asarray(scaled_velocities, dtype=float)
    e = np.asarray(cors, dtype=float)
    keep = (s > low) & np.isfinite(s) & (e > 0)
    if high is not None:
        keep &= s < high
    if keep.sum() < 3:
        return {"x": math.nan, "x_std": math.nan, "points": int(keep.sum())}
    (slope, _), cov = np.polyfit(np.log(s[keep]), np.log(e[keep]), 1, cov=True)
    return {"x": float(-slope), "x_std": float(math.sqrt(cov[0, 0])), "points": int(keep.sum())}


def tasaki_ratio(cor, impact_velocity, temperature, n_points):
    """(p_final - p_initial) / sqrt(M k_B T) for a disk of n_points unit masses (k_B = 1).

    Tasaki (cond-mat/0408481): for a ball starting in thermal equilibrium the final normal
    momentum exceeds the initial one by at most O(sqrt(M k_B T)), so this ratio stays of order 1.
    """
    mass = float(n_points)
    return mass * (cor - 1.0) * impact_velocity / math.sqrt(mass * temperature)
