"""The calibration's tables, from the calibration table (diskimpact.calibration: one row per
base, ladder value, T and v), and what a row of it says (finished, within a level, the paper's).

    stability.csv   per base, dt ladder, T/T0 and v/c: the largest time step that finished, the
                    smallest that stopped, and the largest dt up to which every ladder dt is
                    within 1e-3 (and 1e-5) of the reference COR
    speedup.csv     per base, T/T0, v/c and COR-error level: the cheapest row within the level
                    (over the tunable ladders, and over all ladders), the paper settings' cost,
                    and paper / cheapest; an aggregate line per base, T and level (geometric mean
                    of the speed-ups over the velocities that have one)
    paired.csv      per thermal base, dt ladder, T/T0, v/c and finished step: the standard error
                    of the paired difference from the reference (same seeds) against the unpaired
                    one, sqrt(2) x the sample spread / sqrt(samples), and their ratio (<< 1: the
                    paired trajectories stay correlated; about 1: chaos decorrelates them); a line
                    per base, ladder, T and v with the median ratio, the bias bound
                    (tolerance.bias_bound) and the step --tolerance THERMAL_TOLERANCE certifies for
                    a mean of defaults.SAMPLES_PER_STATE samples

A thermal point's budget (figure 8's T > 0 panel): each step it could run at (step_options, its
bias bound and wall seconds), its total error over n samples (total_error: the bound plus
CONFIDENCE standard errors) and the least rms error a cost buys (least_rms_at_cost).

"The paper settings" are a row whose settings all equal the model's defaults (the registry's
default_dt and knob defaults, with the base scene's own knobs, e.g. modes 1189, taken as given).
Costs are wall seconds per impact; errors are absolute COR errors (T > 0: of sample means).
"""

from collections import defaultdict
import json
import math
from typing import NamedTuple

import numpy as np

from diskimpact import defaults, models, tolerance
from diskimpact.scene import Scene, SceneError

LEVELS = (1e-3, 1e-5)
ERROR_FLOOR = 1e-16          # a COR error of 0 (bit-identical to the reference) is drawn here
STOPPED = ("unstable", "not_over")
STABILITY_COLUMNS = ("base", "model", "ladder", "temperature", "impact_velocity", "ladder_values",
                     "largest_stable_dt", "smallest_failing_dt", "largest_dt_within_1e-3",
                     "largest_dt_within_1e-5")
SPEEDUP_COLUMNS = ("base", "model", "temperature", "impact_velocity", "level", "aggregate",
                   "cheapest_tunable_ladder", "cheapest_tunable_settings", "cheapest_tunable_cor_error",
                   "cheapest_tunable_cor_error_se", "cheapest_tunable_wall_seconds",
                   "cheapest_ladder", "cheapest_settings", "cheapest_reference", "cheapest_cor_error",
                   "cheapest_wall_seconds", "paper_ladder", "paper_cor_error", "paper_wall_seconds",
                   "speedup_tunable", "speedup")




# ---- what a row says -------------------------------------------------------------------------

def has_finished(row):
    """Every sample of the row finished (a failed reference does not say the row stopped)."""
    if row["status"] == "ok":
        return True
    return row["status"] == "reference_failed" and row["finished"] == row["samples"]


def has_stopped(row):
    """A sample of the row stopped: unstable, or the contact was not over in time."""
    return row["status"] in STOPPED or (row["status"] == "reference_failed" and row["finished"] < row["samples"])


def within(row, level):
    return has_finished(row) and row["cor_error"] is not None and row["cor_error"] <= level


def paper_settings(row):
    """The model's defaults (dt, wall decay, every knob), the base scene's own knobs over them."""
    return models.get(row["model"]).paper_settings() | row["base_scene"]


def is_paper_row(row):
    """Whether every setting of the row is the model's default (a knob whose default is 'the
    model's own rule', None, matches only None; a setting the model has no default for, never)."""
    paper = paper_settings(row)
    return all(name in paper and _same(paper[name], value) for name, value in row["settings"].items())


def _same(a, b):
    if models.is_number(a) and models.is_number(b):
        return math.isclose(a, b, rel_tol=1e-12, abs_tol=0.0)
    return a == b


# ---- stability.csv ---------------------------------------------------------------------------

def stability_rows(rows):
    """One dict per (base, dt ladder, T, v) with STABILITY_COLUMNS (None: none such)."""
    groups = defaultdict(list)
    for row in rows:
        if row["knob"] == "dt":
            groups[(row["base"], row["ladder"], row["temperature"], row["impact_velocity"])].append(row)
    table = []
    for (base, ladder, temperature, velocity), group in sorted(groups.items()):
        group.sort(key=lambda r: r["value"])
        entry = {"base": base, "model": group[0]["model"], "ladder": ladder, "temperature": temperature,
                 "impact_velocity": velocity, "ladder_values": len(group),
                 "largest_stable_dt": max((r["value"] for r in group if has_finished(r)), default=None),
                 "smallest_failing_dt": min((r["value"] for r in group if has_stopped(r)), default=None)}
        for level in LEVELS:
            entry[f"largest_dt_within_{level_text(level)}"] = largest_contiguous(group, level)
        table.append(entry)
    return table


def level_text(level):
    """1e-3, not 0.001 or 1e-03."""
    mantissa, exponent = f"{level:.0e}".split("e")
    return f"{mantissa}e{int(exponent)}"


def largest_contiguous(ladder_rows, level):
    """The largest value up to which every row of the ladder (sorted by value) is within `level`."""
    largest = None
    for row in ladder_rows:
        if not within(row, level):
            break
        largest = row["value"]
    return largest


# ---- speedup.csv -----------------------------------------------------------------------------

def speedup_rows(rows):
    """Per (base, T, v, level) the cheapest rows within the level and the paper row's cost,
    then per (base, T, level) the geometric mean of the speed-ups (SPEEDUP_COLUMNS)."""
    groups = defaultdict(list)
    for row in rows:
        groups[(row["base"], row["temperature"], row["impact_velocity"])].append(row)
    table = []
    for (base, temperature, velocity), group in sorted(groups.items()):
        paper = paper_row(group)
        for level in LEVELS:
            tunable = cheapest(group, level, tunable_only=True)
            anyone = cheapest(group, level, tunable_only=False)
            entry = {"base": base, "model": group[0]["model"], "temperature": temperature,
                     "impact_velocity": velocity, "level": level,
                     "paper_ladder": paper and paper["ladder"],
                     "paper_cor_error": paper and paper["cor_error"],
                     "paper_wall_seconds": paper and paper["wall_seconds"]}
            for prefix, row in (("cheapest_tunable", tunable), ("cheapest", anyone)):
                entry |= {f"{prefix}_ladder": row and row["ladder"],
                          f"{prefix}_settings": row and json.dumps(row["settings"], sort_keys=True),
                          f"{prefix}_cor_error": row and row["cor_error"],
                          f"{prefix}_wall_seconds": row and row["wall_seconds"]}
            entry["cheapest_tunable_cor_error_se"] = tunable and tunable["cor_error_se"]
            entry["cheapest_reference"] = anyone and json.dumps(anyone["reference"], sort_keys=True)
            paper_seconds = entry["paper_wall_seconds"]
            entry["speedup_tunable"] = ratio(paper_seconds, entry["cheapest_tunable_wall_seconds"])
            entry["speedup"] = ratio(paper_seconds, entry["cheapest_wall_seconds"])
            table.append(entry)
    return [{column: entry.get(column) for column in SPEEDUP_COLUMNS}
            for entry in table + aggregate_speedups(table)]


def cheapest(rows, level, tunable_only):
    """The finished row with the fewest wall seconds whose COR error is <= level, or None."""
    good = [r for r in rows if within(r, level) and r["wall_seconds"] is not None
            and (r["tunable"] or not tunable_only)]
    return min(good, key=lambda r: r["wall_seconds"], default=None)


def paper_row(rows):
    """The row at the paper settings (the plain dt ladder's first), or None (e.g. at T > 0 when
    the thermal ladder leaves the paper's dt out)."""
    paper = sorted((r for r in rows if is_paper_row(r)), key=lambda r: (r["ladder"] != "dt", r["ladder"]))
    return paper[0] if paper else None


def ratio(paper_seconds, cheapest_seconds):
    if paper_seconds is None or not cheapest_seconds:
        return None
    return paper_seconds / cheapest_seconds


def aggregate_speedups(table):
    """Per (base, T, level) with any speed-up: the geometric mean over velocities of each."""
    groups = defaultdict(list)
    for entry in table:
        groups[(entry["base"], entry["model"], entry["temperature"], entry["level"])].append(entry)
    lines = []
    for key in sorted(groups, key=lambda k: (*k[:3], -k[3])):
        (base, model, temperature, level), group = key, groups[key]
        means = {key: geometric_mean([e[key] for e in group if e[key] is not None])
                 for key in ("speedup_tunable", "speedup")}
        if all(m is None for m in means.values()):
            continue
        counts = [sum(e[key] is not None for e in group) for key in ("speedup_tunable", "speedup")]
        lines.append({"base": base, "model": model, "temperature": temperature, "level": level,
                      "aggregate": (f"geometric mean over the velocities with a speed-up (tunable: "
                                    f"{counts[0]}, all ladders: {counts[1]}, of {len(group)})"), **means})
    return lines


def geometric_mean(values):
    return float(np.exp(np.mean(np.log(values)))) if values else None


# ---- a thermal point: the time step's bias against the samples' spread ----------------------

# The paper profile's T > 0 samples: config.yaml's temperature_sweep, its models' thermal tolerance.
THERMAL_TOLERANCE = "standard_error=0.25"
CONFIDENCE = 1.96            # a point's total error: its bias bound + CONFIDENCE standard errors


class StepOption(NamedTuple):
    """A time step a thermal point's samples could run at: its bias bound and its cost."""

    ladder: str
    settings: dict
    dt: float
    bias: float          # bound on the sample mean's COR bias, tolerance.bias_bound's upper x dt^p
    seconds: float       # wall seconds per impact


def thermal_dt_rows(rows):
    """{(base, ladder, T, v): rows} of the time-step ladders at T > 0."""
    groups = defaultdict(list)
    for row in rows:
        if row["temperature"] > 0 and row["knob"] == "dt":
            groups[(row["base"], row["ladder"], row["temperature"], row["impact_velocity"])].append(row)
    return groups


def ladder_bias(ladder_rows):
    """(order p, tolerance.bias_bound's (b, upper) or None) of one thermal dt ladder at one (T, v)."""
    first = ladder_rows[0]
    order = models.get(first["model"]).convergence_order(first["settings"])
    fit = tolerance.bias_bound(ladder_rows, order, first["reference"]["dt"]) if order else None
    return order, fit


def step_options(rows, base, temperature, velocity):
    """([StepOption] of every finished step of `base`'s dt ladders at (T, v), each ladder's
    reference too where it is a step of that ladder and no row of its own, with the bias bound
    of that ladder's fit; tolerance.sample_spread there, the spread of one COR, or None)."""
    here = [r for r in rows if (r["base"], r["temperature"], r["impact_velocity"]) == (base, temperature, velocity)
            and r["knob"] == "dt"]
    options, seen = [], {_full_settings(r, r["settings"]) for r in here if has_finished(r)}
    for ladder in sorted({r["ladder"] for r in here}):
        mine = [r for r in here if r["ladder"] == ladder]
        order, fit = ladder_bias(mine)
        finished = [r for r in mine if r["status"] == "ok" and r["wall_seconds"]]
        if fit is None or not finished:
            continue
        options += [StepOption(ladder, r["settings"], r["value"], fit[1] * r["value"] ** order, r["wall_seconds"])
                    for r in finished]
        reference = mine[0]["reference"]
        if _full_settings(mine[0], reference) not in seen and _on_ladder(mine[0], reference):
            # not in the table: it costs what tolerance prices it at, the ladder's cost scaled by the step
            seconds = max(r["wall_seconds"] * r["value"] / reference["dt"] for r in finished)
            options.append(StepOption(ladder, dict(reference), reference["dt"],
                                      fit[1] * reference["dt"] ** order, seconds))
            seen.add(_full_settings(mine[0], reference))
    return options, tolerance.sample_spread(here, [velocity])


def _full_settings(row, settings):
    return tuple(sorted((paper_settings(row) | settings).items()))


def _on_ladder(row, settings):
    """Whether `settings` differ from the row's ladder only in its knob."""
    full, own = dict(_full_settings(row, settings)), dict(_full_settings(row, row["settings"]))
    return all(full[name] == own[name] for name in own if name != row["knob"])


def total_error(option, spread, samples):
    """A point's total COR error at `option` over `samples` seeds: its bias bound plus
    CONFIDENCE standard errors of the mean (spread: of one COR)."""
    return option.bias + CONFIDENCE * spread / math.sqrt(samples)


def rms_error(option, spread, samples):
    """The root-mean-square error of the mean, sqrt(bias^2 + spread^2 / samples), its bias at the bound."""
    return math.sqrt(option.bias ** 2 + spread ** 2 / samples)


def budget_points(options, spread, sample_counts):
    """[(cost in core-seconds, total error, option, samples)] of every option and sample count."""
    return [(n * option.seconds, total_error(option, spread, n), option, n)
            for option in options for n in sample_counts]


def least_rms_at_cost(options, spread, cost):
    """(option, samples, rms error) of the least rms error a point can have for `cost`
    core-seconds: at each step the most samples that cost buys (at least one), then the least of
    bias^2 + spread^2 / samples over the steps. None without options."""
    best = None
    for option in options:
        samples = max(1, math.floor(cost / option.seconds * (1 + 1e-12)))
        error = rms_error(option, spread, samples)
        if best is None or error < best[2]:
            best = (option, samples, error)
    return best


def thermal_choice(row, table, samples=defaults.SAMPLES_PER_STATE):
    """tolerance.choose's Choice under THERMAL_TOLERANCE for the scene of `row`'s base at its
    (T, v) and a mean of `samples`, or None where the base makes no scene of its own."""
    try:
        scene = Scene(model=row["model"], **row["base_scene"], temperature=row["temperature"],
                      impact_velocity=row["impact_velocity"])
        return tolerance.choose(scene, THERMAL_TOLERANCE, table, samples=samples)
    except SceneError:
        return None


# ---- paired.csv ------------------------------------------------------------------------------

PAIRED_COLUMNS = ("base", "model", "ladder", "temperature", "impact_velocity", "aggregate", "dt", "finished",
                  "cor_std", "cor_error_se", "unpaired_se", "ratio", "median_ratio", "order", "bias_slope",
                  "bias_bound", "chosen_ladder", "chosen_settings", "chosen_predicted_bias",
                  "chosen_standard_error", "chosen_fallback")


def paired_ratio(row):
    """(unpaired standard error of the difference from the reference, sqrt(2) x cor_std /
    sqrt(finished); the paired one over it), (None, None) where either is missing or 0."""
    if not has_finished(row) or not row["cor_std"] or not row["finished"] or row["cor_error_se"] is None:
        return None, None
    unpaired = math.sqrt(2) * row["cor_std"] / math.sqrt(row["finished"])
    return unpaired, row["cor_error_se"] / unpaired


def is_reference_step(row):
    """Whether the row ran the reference's own settings (its difference is 0 by construction)."""
    return _full_settings(row, row["settings"]) == _full_settings(row, row["reference"])


def paired_rows(rows, table):
    """PAIRED_COLUMNS: per thermal (base, dt ladder, T, v) a line per finished step (but the
    reference's own), then its aggregate line: the median ratio, the ladder's bias fit (slope b
    and bound upper, tolerance.bias_bound) and the step tolerance.choose certifies at THERMAL_TOLERANCE
    for that (T, v) and defaults.SAMPLES_PER_STATE samples (the table at path `table`)."""
    lines, choices = [], {}
    for (base, ladder, temperature, velocity), group in sorted(thermal_dt_rows(rows).items()):
        group.sort(key=lambda r: r["value"])
        common = {"base": base, "model": group[0]["model"], "ladder": ladder, "temperature": temperature,
                  "impact_velocity": velocity}
        ratios = []
        for row in group:
            unpaired, ratio_ = paired_ratio(row)
            if ratio_ is None or is_reference_step(row):
                continue
            ratios.append(ratio_)
            lines.append(common | {"dt": row["value"], "finished": row["finished"], "cor_std": row["cor_std"],
                                   "cor_error_se": row["cor_error_se"], "unpaired_se": unpaired, "ratio": ratio_})
        order, fit = ladder_bias(group)
        key = (base, temperature, velocity)
        if key not in choices:
            choices[key] = thermal_choice(group[0], table)
        choice = choices[key]
        lines.append(common | {
            "aggregate": f"median over the {len(ratios)} finished steps but the reference's",
            "median_ratio": float(np.median(ratios)) if ratios else None, "order": order,
            "bias_slope": fit and fit[0], "bias_bound": fit and fit[1],
            "chosen_ladder": choice and choice.ladder,
            "chosen_settings": choice and json.dumps(choice.settings, sort_keys=True),
            "chosen_predicted_bias": choice and choice.predicted_error,
            "chosen_standard_error": choice and choice.standard_error,
            "chosen_fallback": choice and choice.fallback})
    return [{column: line.get(column) for column in PAIRED_COLUMNS} for line in lines]
