"""The numbers the figures and results/README.md quote, from the tables, as one JSON object."""

from collections import defaultdict
import math

import numpy as np

from .fits import contact_time_fit
from .theory import gerl_zippelius_contact_time

HIGH_VELOCITY = 0.1  # the seed: models A and B "almost identical" for v >= 0.1 c


def is_plastic(row):
    """A model A run that left inverted lattice triangles behind."""
    return bool(row.get("inverted_triangles"))


def cor_summary(rows):
    """COR per velocity for each model (A: 'A R<radius>', B: 'B <modes>'), and the differences.

    The A - B difference at high velocity is given over all velocities and over those where
    model A stayed elastic (no inverted triangles), since model B cannot deform plastically.
    """
    curves = defaultdict(dict)
    plastic = set()
    for row in rows:
        label = f"A R{row['radius']}" if row["model"] == "A" else f"B {row['modes']}"
        curves[label][row["impact_velocity"]] = row["cor"]
        if is_plastic(row):
            plastic.add(row["impact_velocity"])
    summary = {"cor": {label: dict(sorted(c.items())) for label, c in sorted(curves.items())},
               "model_a_plastic_at": sorted(plastic)}
    a_labels = [l for l in curves if l.startswith("A")]
    b_labels = sorted((l for l in curves if l.startswith("B")), key=lambda l: int(l.split()[1]))
    if a_labels and b_labels:
        a, b = curves[a_labels[0]], curves[b_labels[-1]]
        shared = sorted(set(a) & set(b))
        high = [v for v in shared if v >= HIGH_VELOCITY]
        summary["a_minus_b"] = {v: a[v] - b[v] for v in shared}
        summary["max_abs_a_minus_b_high_velocity"] = max((abs(a[v] - b[v]) for v in high), default=None)
        summary["max_abs_a_minus_b_high_velocity_elastic"] = max(
            (abs(a[v] - b[v]) for v in high if v not in plastic), default=None)
        summary["a_b_compared"] = [a_labels[0], b_labels[-1]]
    if len(b_labels) >= 2:
        low, high_modes = curves[b_labels[0]], curves[b_labels[-1]]
        shared = sorted(set(low) & set(high_modes))
        summary["max_abs_mode_count_difference"] = max(abs(low[v] - high_modes[v]) for v in shared)
    return summary


def contact_time_summary(rows):
    """Fit of tau = alpha (pi R/c) sqrt(ln(4c/v)) over all radii together and per radius.

    Plastic runs (inverted triangles) are left out of the fits and listed apart; the law is
    for an elastic contact. Growth with R is checked in lattice time (in R/c it need not grow).
    """
    by_radius = defaultdict(list)
    lattice = defaultdict(dict)
    plastic = []
    for row in rows:
        if not is_plastic(row):
            lattice[row["radius"]][row["impact_velocity"]] = row["contact_time_lattice"]
        if is_plastic(row):
            plastic.append({"radius": row["radius"], "impact_velocity": row["impact_velocity"],
                            "contact_time": row["contact_time"], "cor": row["cor"]})
            continue
        by_radius[row["radius"]].append((row["impact_velocity"], row["contact_time"]))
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
    radii = sorted(lattice)
    summary["lattice_time_increases_with_radius"] = all(
        lattice[r1][v] < lattice[r2][v] for r1, r2 in zip(radii, radii[1:]) for v in lattice[r1] if v in lattice[r2])
    return summary


def force_summary(rows):
    """At the turning point (largest indentation) of each run: simulated and Hertz force."""
    runs = defaultdict(list)
    for row in rows:
        runs[(row["modes"], row["impact_velocity"])].append(row)
    summary = {}
    for (modes, velocity), run in sorted(runs.items()):
        turn = max(run, key=lambda r: r["indentation"])
        summary[f"B {modes} v={velocity:g}"] = {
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


def a_vs_b_summary(rows, default_wall_a=100.0, default_wall_b=500.0):
    """Per velocity: model A at each radius (default wall, angle 0), its linear extrapolation
    in 1/R to R -> infinity, model B at its default wall, and the effect of each other knob."""
    by_v = defaultdict(lambda: {"radius": {}, "wall_a": {}, "angle": {}, "wall_b": {}})
    reference = variant_radius(rows, default_wall_a)
    for row in rows:
        v = row["impact_velocity"]
        if row["model"] == "A":
            wall, angle = row["wall_decay"], row["lattice_angle"] or 0.0
            if wall == default_wall_a and angle == 0:
                by_v[v]["radius"][row["radius"]] = row["cor"]
            if row["radius"] == reference and angle == 0:
                by_v[v]["wall_a"][wall * row["radius"]] = row["cor"]
            if row["radius"] == reference and wall == default_wall_a:
                by_v[v]["angle"][angle] = row["cor"]
        elif row["dt"] == min(r["dt"] for r in rows if r["model"] == "B"):
            by_v[v]["wall_b"][row["wall_decay"]] = row["cor"]
        if row["model"] == "B" and row["wall_decay"] == default_wall_b:
            by_v[v].setdefault("b_default", {})[row["dt"]] = row["cor"]
    summary = {}
    for v, knobs in sorted(by_v.items()):
        radii = sorted(knobs["radius"])
        inverse = 1 / np.array(radii, dtype=float)
        cors = np.array([knobs["radius"][r] for r in radii])
        slope, limit = np.polyfit(inverse, cors, 1) if len(radii) >= 2 else (math.nan, math.nan)
        b_default = knobs.get("b_default", {})
        b_value = b_default[max(b_default)] if b_default else math.nan
        summary[v] = {
            "model_a_by_radius": dict(sorted(knobs["radius"].items())),
            "model_a_extrapolated_R_to_infinity": float(limit),
            "model_b": b_value,
            "gap_at_largest_radius": knobs["radius"][radii[-1]] - b_value if radii else None,
            "gap_extrapolated": float(limit - b_value),
            "variant_radius": reference,
            "model_a_by_wall_aR": dict(sorted(knobs["wall_a"].items())),
            "model_a_by_lattice_angle": dict(sorted(knobs["angle"].items())),
            "model_b_by_wall_aR_short_dt": dict(sorted(knobs["wall_b"].items())),
        }
    return summary


def variant_radius(rows, default_wall_a=100.0):
    """The radius at which model A's wall and lattice-angle variants were run (None if none)."""
    radii = {r["radius"] for r in rows if r["model"] == "A"
             and (r["wall_decay"] != default_wall_a or (r["lattice_angle"] or 0.0) != 0)}
    return radii.pop() if len(radii) == 1 else None
