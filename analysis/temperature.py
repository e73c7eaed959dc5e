"""The finite-temperature sweep table -> critical velocities, fits and the COR > 1 census."""

from collections import defaultdict
import math

import numpy as np

from diskimpact.tolerance import parse_tolerance

from . import critical

FIT_RANGE = (0.02, 0.05)      # T/T0 range of the linear fit, as in the seed
EXPONENT_RANGE = (1.0, 3.0)   # v/v_cr range of the power-law fit
TASAKI_LIMIT = 3.0            # a ratio above this, of "order 1", is reported as a violation


def group_samples(rows):
    """{(model, T): {v: [row, ...]}} of the samples and {model: {v: cor}} of the T = 0
    references, told apart by their tag_role."""
    samples = defaultdict(lambda: defaultdict(list))
    reference = defaultdict(dict)
    for row in rows:
        key = row["model"]
        if row["tag_role"] == "reference":
            reference[key][row["impact_velocity"]] = row["cor"]
        else:
            samples[(key, row["temperature"])][row["impact_velocity"]].append(row)
    return samples, reference


def critical_table(rows, high_velocities):
    """One row per (model, T): v_cr and its bootstrap interval, with the bootstrap replicas."""
    samples, reference = group_samples(rows)
    velocities = np.array(sorted(high_velocities))
    table, replicas = [], {}
    for (model, temperature), by_v in sorted(samples.items()):
        cors = np.array([[r["cor"] for r in sorted(by_v[v], key=lambda r: r["seed"])] for v in velocities])
        e0 = np.array([reference[model][v] for v in velocities])
        result = critical.critical_velocity(velocities, e0, cors)
        replicas[(model, temperature)] = result.pop("replicas")
        table.append({"model": model, "temperature": temperature, **result,
                      "samples": cors.shape[1], "margin": critical.MARGIN})
    return table, replicas


def models_in(rows):
    """The models of a sweep table, in order."""
    return sorted({row["model"] for row in rows})


def linear_law(table, replicas, model, fit_range=FIT_RANGE):
    rows = [r for r in table if r["model"] == model and fit_range[0] <= r["temperature"] <= fit_range[1]
            and math.isfinite(r["v_cr"])]
    if len(rows) < 2:
        return None
    t = [r["temperature"] for r in rows]
    fit = critical.linear_fit_with_bootstrap(t, [r["v_cr"] for r in rows],
                                             [replicas[(model, r["temperature"])] for r in rows])
    return fit | {"fit_range": list(fit_range)}


def exponent(rows, table, model):
    """x in e ~ (v/v_cr)^-x over EXPONENT_RANGE, all temperatures with a v_cr, sample means."""
    v_cr = {r["temperature"]: r["v_cr"] for r in table if r["model"] == model and math.isfinite(r["v_cr"])}
    samples, _ = group_samples(rows)
    scaled, means = [], []
    for (m, temperature), by_v in samples.items():
        if m != model or temperature not in v_cr:
            continue
        for v, runs in by_v.items():
            scaled.append(v / v_cr[temperature])
            means.append(np.mean([r["cor"] for r in runs]))
    return critical.power_law_exponent(scaled, means, *EXPONENT_RANGE) | {"range": list(EXPONENT_RANGE)}


def super_elastic_census(rows, low_velocities):
    """Per (model, T, v) at low v: the fraction of samples with COR > 1 and Tasaki's ratio."""
    census = []
    samples, _ = group_samples(rows)
    for (model, temperature), by_v in sorted(samples.items()):
        for v in sorted(low_velocities):
            runs = by_v.get(v, [])
            if not runs:
                continue
            ratios = [critical.tasaki_ratio(r["cor"], v, temperature, r["temperature_points"]) for r in runs]
            census.append({
                "model": model, "temperature": temperature, "impact_velocity": v,
                "samples": len(runs),
                "fraction_cor_above_1": sum(r["cor"] > 1 for r in runs) / len(runs),
                "max_cor": max(r["cor"] for r in runs),
                "max_tasaki_ratio": max(ratios),
                "violations": sum(ratio > TASAKI_LIMIT for ratio in ratios),
            })
    return census


def temperature_effect(rows, model, v_min=0.1):
    """Mean over v >= v_min of <e>_T - e_0, per T, with its standard error (from the samples)."""
    samples, reference = group_samples(rows)
    effect = {}
    for (m, temperature), by_v in sorted(samples.items()):
        if m != model:
            continue
        diffs = [np.array([r["cor"] for r in runs]) - reference[m][v]
                 for v, runs in by_v.items() if v >= v_min and v in reference[m]]
        if diffs:
            per_v = np.array([d.mean() for d in diffs])
            errors = np.array([d.std(ddof=1) / math.sqrt(d.size) for d in diffs])
            effect[temperature] = {"mean_cor_change": float(per_v.mean()),
                                   "standard_error": float(math.sqrt(np.sum(errors**2)) / errors.size),
                                   "largest_change": float(per_v[np.argmax(np.abs(per_v))])}
    return effect


def step_bias_check(rows):
    """Per (model, T, v) whose samples ran under a standard_error tolerance: the bound on the time
    step's bias (predicted_error) against the standard error the samples show, and whether the
    bound stays within the requested fraction of it. The fraction is the row's
    `tolerance` (standard_error=F); the predicted standard error came from the calibration."""
    points = []
    samples, _ = group_samples(rows)
    for (model, temperature), by_velocity in sorted(samples.items()):
        for velocity, group in sorted(by_velocity.items()):
            if not group[0].get("tolerance"):
                continue
            tolerance = parse_tolerance(group[0]["tolerance"])
            if not tolerance.relative:
                continue
            fraction = tolerance.error
            cors = np.array([r["cor"] for r in group], dtype=float)
            error = float(cors.std(ddof=1) / math.sqrt(cors.size)) if cors.size > 1 else math.nan
            bias = group[0]["predicted_error"]
            points.append({"model": model, "temperature": temperature, "impact_velocity": velocity,
                           "samples": int(cors.size), "dt": group[0]["dt"], "fraction": fraction,
                           "bias_bound": bias, "standard_error": error,
                           "standard_error_predicted": group[0].get("standard_error_predicted"),
                           "bias_over_standard_error": None if bias is None else bias / error,
                           "within": bias is not None and bias <= fraction * error})
    return {"points": points, "count": len(points), "within": sum(p["within"] for p in points),
            "largest_bias_over_standard_error": max((p["bias_over_standard_error"] for p in points
                                                     if p["bias_over_standard_error"] is not None), default=None)}


def plastic_onset(rows, model):
    """Per T: fraction of samples its model judges plastic (model A: inverted triangles) at each
    velocity; None for a model that cannot deform plastically."""
    samples, _ = group_samples(rows)
    onset = {}
    if all(row.get("plastic") is None for row in rows if row["model"] == model):
        return None
    for (m, temperature), by_v in sorted(samples.items()):
        if m == model:
            onset[temperature] = {v: sum(bool(r["plastic"]) for r in runs) / len(runs)
                                  for v, runs in sorted(by_v.items())}
    return onset
