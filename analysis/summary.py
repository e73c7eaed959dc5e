"""The numbers the figures and results/README.md quote, from the tables, as one JSON object."""

from collections import defaultdict

import numpy as np

from .fits import contact_time_fit

HIGH_VELOCITY = 0.1  # the seed: models A and B "almost identical" for v >= 0.1 c


def cor_summary(rows):
    """COR per velocity for each model (A: 'A R<radius>', B: 'B <modes>'), and the differences."""
    curves = defaultdict(dict)
    for row in rows:
        label = f"A R{row['radius']}" if row["model"] == "A" else f"B {row['modes']}"
        curves[label][row["impact_velocity"]] = row["cor"]
    summary = {"cor": {label: dict(sorted(c.items())) for label, c in sorted(curves.items())}}
    a_labels = [l for l in curves if l.startswith("A")]
    b_labels = sorted((l for l in curves if l.startswith("B")), key=lambda l: int(l.split()[1]))
    if a_labels and b_labels:
        a, b = curves[a_labels[0]], curves[b_labels[-1]]
        shared = sorted(set(a) & set(b))
        high = [v for v in shared if v >= HIGH_VELOCITY]
        summary["a_minus_b"] = {v: a[v] - b[v] for v in shared}
        summary["max_abs_a_minus_b_high_velocity"] = max((abs(a[v] - b[v]) for v in high), default=None)
        summary["a_b_compared"] = [a_labels[0], b_labels[-1]]
    if len(b_labels) >= 2:
        low, high_modes = curves[b_labels[0]], curves[b_labels[-1]]
        shared = sorted(set(low) & set(high_modes))
        summary["max_abs_mode_count_difference"] = max(abs(low[v] - high_modes[v]) for v in shared)
    return summary


def contact_time_summary(rows):
    """Fit of tau = alpha (pi R/c) sqrt(ln(4c/v)) over all radii together and per radius."""
    by_radius = defaultdict(list)
    for row in rows:
        by_radius[row["radius"]].append((row["impact_velocity"], row["contact_time"]))
    everything = [pair for pairs in by_radius.values() for pair in pairs]
    v, tau = zip(*everything)
    summary = {"all_radii": contact_time_fit(v, tau), "per_radius": {}}
    for radius, pairs in sorted(by_radius.items()):
        v, tau = zip(*sorted(pairs))
        summary["per_radius"][radius] = contact_time_fit(v, tau) | {
            "contact_time": dict(zip(v, tau)),
            "increases_as_velocity_falls": bool(np.all(np.diff(tau) < 0)),
        }
    radii = sorted(by_radius)
    summary["increases_with_radius"] = all(
        dict(by_radius[r1])[v] < dict(by_radius[r2])[v]
        for r1, r2 in zip(radii, radii[1:]) for v in dict(by_radius[r1]) if v in dict(by_radius[r2]))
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
