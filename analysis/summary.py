"""The numbers the figures and results/README.md quote, from the tables, as one JSON object."""

from collections import defaultdict
import math

import numpy as np

from diskimpact import models

from .fits import contact_time_fit
from .tables import size_of
from .theory import gerl_zippelius_contact_time

HIGH_VELOCITY = 0.1  # the seed: models A and B "almost identical" for v >= 0.1 c


def is_plastic(row):
    """A run its model judges plastically deformed (a lattice: inverted triangles)."""
    return bool(row.get("plastic"))


def role_of(row):
    """The role (diskimpact.models.ROLES) of the model that made a table row."""
    return models.get(row["model"]).role


def _one_model_per_role(pairs, study):
    """{role: model} of (role, model) pairs; ValueError if two models share a role, whose keys
    in the summary would then collide."""
    by_role = {}
    for role, model in pairs:
        if by_role.setdefault(role, model) != model:
            raise ValueError(f"{study}: models {by_role[role]} and {model} both have the role {role!r}; "
                             "the summary names its keys by role")
    return by_role


def compared_curves(rows):
    """(lattice curve, continuum curve) that figure 1 compares: of each role, the curve at the
    largest size (radius, mode count); None if either role has no curve."""
    best = {}
    for row in rows:
        role = role_of(row)
        key = (size_of(row), row["curve"])
        if role in ("lattice", "continuum") and (role not in best or key > best[role][0]):
            best[role] = (key, row["curve"])
    if set(best) != {"lattice", "continuum"}:
        return None
    return best["lattice"][1], best["continuum"][1]


def cor_summary(rows):
    """COR per velocity for each curve ('A R20', 'B 437': the table's curve column), and the
    differences: the lattice curve minus the continuum curve (compared_curves), and within each
    model that has several curves, its lowest against its highest resolution. Keys name roles.

    The difference at high velocity is given over all velocities and over those where the
    lattice curve stayed elastic (no inverted triangles): a continuum cannot deform plastically.
    """
    curves = defaultdict(dict)
    plastic = defaultdict(set)
    by_model = defaultdict(dict)
    can_deform = set()
    for row in rows:
        curves[row["curve"]][row["impact_velocity"]] = row["cor"]
        by_model[row["model"]][row["curve"]] = size_of(row)
        if row.get("plastic") is not None:
            can_deform.add(row["model"])
        if is_plastic(row):
            plastic[row["curve"]].add(row["impact_velocity"])
    roles = _one_model_per_role(((models.get(m).role, m) for m in by_model), "figure 1")
    role = {model: name for name, model in roles.items()}
    summary = {"cor": {label: dict(sorted(c.items())) for label, c in sorted(curves.items())}}
    for model in sorted(can_deform, key=role.get):
        summary[f"{role[model]}_plastic_at"] = sorted(set().union(*(plastic[c] for c in by_model[model])))
    compare = compared_curves(rows)
    if compare:
        first, second = compare
        a, b = curves[first], curves[second]
        shared = sorted(set(a) & set(b))
        high = [v for v in shared if v >= HIGH_VELOCITY]
        name = "lattice_minus_continuum"
        summary[name] = {v: a[v] - b[v] for v in shared}
        summary[f"max_abs_{name}_high_velocity"] = max((abs(a[v] - b[v]) for v in high), default=None)
        summary[f"max_abs_{name}_high_velocity_elastic"] = max(
            (abs(a[v] - b[v]) for v in high if v not in plastic[first]), default=None)
        summary["lattice_continuum_compared"] = [first, second]
    for model, sizes in sorted(by_model.items(), key=lambda item: role[item[0]]):
        if len(sizes) >= 2:
            ordered = sorted(sizes, key=sizes.get)
            low, high_res = curves[ordered[0]], curves[ordered[-1]]
            shared = sorted(set(low) & set(high_res))
            quantity = models.get(model).size_quantity
            summary[f"max_abs_{role[model]}_{quantity}_difference"] = max(abs(low[v] - high_res[v]) for v in shared)
    return summary


def decomposition(rows):
    """lattice - continuum = (lattice - linearised) + (linearised - continuum) against v, from the
    figure-1 table: the compared curves (compared_curves) and the linearised model's curve at the
    lattice curve's radius. Per velocity the three CORs, the three differences and the share
    (lattice - linearised) / (lattice - continuum) of the springs' nonlinearity; None without a
    matching linearised curve."""
    compare = compared_curves(rows)
    if compare is None:
        return None
    first, second = compare
    curves = defaultdict(dict)
    radius, role, model = {}, {}, {}
    for row in rows:
        curves[row["curve"]][row["impact_velocity"]] = (row["cor"], is_plastic(row))
        radius[row["curve"]] = row.get("radius")
        role[row["curve"]], model[row["curve"]] = role_of(row), row["model"]
    linear = next((c for c in sorted(curves) if role[c] == "linearised" and radius.get(c) == radius.get(first)), None)
    if linear is None:
        return None
    table = {}
    for v in sorted(set(curves[first]) & set(curves[linear]) & set(curves[second])):
        (a, plastic), (l, _), (b, _) = curves[first][v], curves[linear][v], curves[second][v]
        table[v] = {"lattice": a, "linearised": l, "continuum": b, "lattice_minus_continuum": a - b,
                    "lattice_minus_linearised": a - l, "linearised_minus_continuum": l - b,
                    "nonlinear_share": (a - l) / (a - b) if a != b else None, "lattice_plastic": plastic}
    return {"curves": [first, linear, second], "by_velocity": table,
            "models": {"lattice": model[first], "linearised": model[linear], "continuum": model[second]}}


def _radius_key(row):
    """The disk radius of a row in its model's length unit, as an int where it is one."""
    radius = row["disk_radius"]
    return int(radius) if float(radius).is_integer() else radius


def contact_time_summary(rows):
    """Fit of tau = alpha (pi R/c) sqrt(ln(4c/v)) over all radii together and per radius.

    Plastic runs (inverted triangles) are left out of the fits and listed apart; the law is
    for an elastic contact. Growth with R is checked in the model's own time unit (R/c times
    R in its length unit; in R/c it need not grow).
    """
    by_radius = defaultdict(list)
    own_time = defaultdict(dict)
    plastic = []
    for row in rows:
        radius = _radius_key(row)
        if is_plastic(row):
            plastic.append({"radius": radius, "impact_velocity": row["impact_velocity"],
                            "contact_time": row["contact_time"], "cor": row["cor"]})
            continue
        own_time[radius][row["impact_velocity"]] = row["contact_time"] * row["disk_radius"]
        by_radius[radius].append((row["impact_velocity"], row["contact_time"]))
    everything = [pair for pairs in by_radius.values() for pair in pairs]
    v, tau = zip(*everything)
    summary = {"all_radii": contact_time_fit(v, tau), "per_radius": {}, "plastic_runs_left_out": plastic}
    formula = {velocity: float(gerl_zippelius_contact_time(velocity)) for velocity in set(v)}
    alpha = summary["all_radii"]["alpha"]
    summary["deviation_from_fit_by_velocity"] = {
        velocity: max(abs(t / (alpha * formula[velocity]) - 1) for vv, t in everything if vv == velocity)
        for velocity in sorted(formula)}
    for radius, pairs in sorted(by_radius.items()):
        v, tau = zip(*sorted(pairs))
        summary["per_radius"][radius] = contact_time_fit(v, tau) | {
            "contact_time": dict(zip(v, tau)),
            "increases_as_velocity_falls": bool(np.all(np.diff(tau) < 0)),
        }
    radii = sorted(own_time)
    summary["lattice_time_increases_with_radius"] = all(
        own_time[r1][v] < own_time[r2][v] for r1, r2 in zip(radii, radii[1:])
        for v in own_time[r1] if v in own_time[r2])
    return summary


def force_summary(rows):
    """At the turning point (largest indentation) of each run: simulated and Hertz force."""
    runs = defaultdict(list)
    for row in rows:
        runs[(row["curve"], row["impact_velocity"])].append(row)
    summary = {}
    for (curve, velocity), run in sorted(runs.items()):
        turn = max(run, key=lambda r: r["indentation"])
        summary[f"{curve} v={velocity:g}"] = {
            "cor": turn["cor"],
            "quasistatic_damping": turn["quasistatic_damping"],
            "max_indentation": turn["indentation"],
            "compression_R_minus_y0_there": turn["compression"],
            "force_at_max_compression": turn["force"],
            "hertz_force_at_max_compression": turn["hertz_force"],
            "force_over_hertz_at_max_compression": turn["force"] / turn["hertz_force"]
            if turn["hertz_force"] > 0 else None,
            "peak_force": max(r["force"] for r in run),
        }
    return summary


def a_vs_b_summary(rows):
    """Per velocity: each model of a radius series at each radius, its linear extrapolation in
    1/R to R -> infinity and its gaps to the continuum (the continuum model at its paper
    settings: its series varies nothing), and the effect of each other knob; wall stiffness as
    a R (a times R in the model's length unit). Keys name the model's role ("lattice_by_radius",
    "linearised_gap_extrapolated", "continuum"). Runs are picked by their tags (series, knob,
    value), never by their settings."""
    by_v = defaultdict(lambda: defaultdict(dict))
    reference = variant_radius(rows)
    _one_model_per_role(((role_of(r), r["model"]) for r in rows), "a_vs_b")
    radius_series = []
    for row in sorted(rows, key=lambda r: r.get("tag_series") or 0):
        v, knob, role = row["impact_velocity"], row["tag_knob"], role_of(row)
        if knob == "radius":
            if role not in radius_series:
                radius_series.append(role)
            by_v[v][f"radius_{role}"][_radius_key(row)] = row["cor"]
        elif knob == "wall_decay":
            by_v[v][f"{role}_by_wall_aR"][row["wall_decay"] * row["disk_radius"]] = row["cor"]
        elif knob == "none":
            by_v[v][role] = row["cor"]
        else:
            by_v[v][f"{role}_by_{knob}"][row[knob]] = row["cor"]
    summary = {}
    for v, knobs in sorted(by_v.items()):
        continuum = knobs.get("continuum", math.nan)
        entry = {"continuum": continuum, "variant_radius": reference}
        for role in radius_series:
            series = knobs.get(f"radius_{role}", {})
            radii = sorted(series)
            inverse = 1 / np.array(radii, dtype=float)
            cors = np.array([series[r] for r in radii])
            slope, limit = np.polyfit(inverse, cors, 1) if len(radii) >= 2 else (math.nan, math.nan)
            entry |= {f"{role}_by_radius": dict(sorted(series.items())),
                      f"{role}_extrapolated_R_to_infinity": float(limit),
                      f"{role}_gap_at_largest_radius": series[radii[-1]] - continuum if radii else None,
                      f"{role}_gap_extrapolated": float(limit - continuum)}
        for name, values in sorted(knobs.items()):
            if isinstance(values, dict) and not name.startswith("radius_"):
                entry[name] = dict(sorted(values.items()))
            elif name not in entry and not isinstance(values, dict):
                entry[name] = values
        summary[v] = entry
    return summary


def variant_radius(rows):
    """The radius at which the lattice model's other knobs were varied (None if not one)."""
    radii = {_radius_key(r) for r in rows if r["tag_knob"] not in ("radius", "none")
             and models.get(r["model"]).size_knob == "radius"}
    return radii.pop() if len(radii) == 1 else None
