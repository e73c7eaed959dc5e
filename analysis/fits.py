"""Fits to tables of records: the contact-time law of Gerl & Zippelius."""

import numpy as np

from . import theory


def contact_time_fit(velocities, contact_times):
    """Fit tau c/R = alpha pi sqrt(ln(4c/v)) (least squares in relative error).

    Returns a dict: alpha, its standard error, and the largest relative deviation of the data
    from the fit and from the unfitted formula (alpha = 1).
    """
    v = np.asarray(velocities, dtype=float)
    tau = np.asarray(contact_times, dtype=float)
    if v.shape != tau.shape or v.size < 2:
        raise ValueError("need at least two (velocity, contact time) pairs of equal length")
    formula = theory.gerl_zippelius_contact_time(v)
    ratio = tau / formula
    alpha = float(np.mean(ratio))
    alpha_error = float(np.std(ratio, ddof=1) / np.sqrt(ratio.size))
    return {
        "alpha": alpha,
        "alpha_error": alpha_error,
        "max_deviation_fit": float(np.max(np.abs(ratio / alpha - 1))),
        "max_deviation_formula": float(np.max(np.abs(ratio - 1))),
        "points": int(v.size),
    }
