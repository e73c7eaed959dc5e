"""--tolerance: the cheapest calibrated settings whose error stays under a requested bound.

The calibration table (diskimpact.calibration, results/calibration/calibration.csv) holds, per
base scene, ladder value and calibrated (v, T), the error of one measure against a converged
reference and the cost per impact. For a scene and a tolerance TOL on a measure:

1. The bases that cover the scene: same model, and every setting that no tunable ladder
   changes equal to the base's (the model may relax this: model A's calibration at R = 20
   covers larger disks); of several, the nearest (model A: the largest calibrated radius
   not above the scene's).
2. The calibrated velocities that bracket the scene's normal speed (the one equal to it, or
   the nearest below and above; a base is calibrated head-on, and its step taken to hold at any
   angle at the same normal speed); at T > 0 also the smallest calibrated temperature >= T with its own
   bracketing velocities. Outside that range: the paper's settings, said on stderr.
3. For each tunable ladder value, the predicted error
       safety x max(error at the bracketing rows).
   At T = 0 the error is the requested measure's. At T > 0 the per-sample COR of a hot disk
   is chaotic (a changed step changes each trajectory), so what a step can change is the
   bias of the sample mean. It grows as dt^p (p the integrator's order): the difference of
   the sample means from the reference's, fitted as b (dt^p - dt_ref^p) over the whole ladder
   at each calibrated (T, v) (bias_bound), bounds it by (|b| + 2 sigma_b) dt^p, for every
   ladder value and for the thermal reference itself. The energy excursion is no bound: at
   0.002c and T = 0.03 a step with excursion 2.5e-4 moved the mean COR by 1.2e-2 (the slow
   disk's COR is a small difference of large thermal momenta). Any bracketing row that
   stopped (unstable, contact not over) rules the value out.
4. The cheapest value (mean wall seconds at the bracketing rows) whose prediction is <= TOL.
   At T > 0 the bound may instead be a fraction F of the point's own standard error
   (`standard_error=F`, 0.25 by default in the paper profile): a bias b adds b^2 to the mean's
   squared error sigma^2, so b <= F sigma adds at most sqrt(1 + F^2) - 1 to its root-mean-square
   error (3 % at 0.25). The standard error is predicted as the calibration's sample spread at
   the bracketing velocities (the smaller, pooled over the ladder's finished rows), scaled by
   sqrt(T / T_cal) (thermal momenta go as sqrt(M k_B T)), over sqrt(the study's samples); the
   table of the sweep then checks the bound against the samples that ran.
   None (an ill-conditioned scene, e.g. a plastic impact whose COR moves by 1e-2 between the
   paper's step and half of it): the paper's settings, said on stderr.

The safety factor (DEFAULT_SAFETY, 2) covers the interpolation between
calibrated velocities (the error is not monotonic in v: the max of both neighbours is taken,
and the factor covers what lies between them) and temperatures; the verification rule reruns
a random 5 % of the paper profile at the paper's settings and checks the promise.
"""

from dataclasses import dataclass, field
import functools
import math
from pathlib import Path
import sys
from typing import NamedTuple

from . import paths
from .calibration import ERROR_COLUMNS, CalibrationTableError, read_table, read_table_and_sha256
from .models import SceneError, is_number

DEFAULT_TABLE = paths.default_calibration_table()
DEFAULT_SAFETY = 2.0
STANDARD_ERROR = "standard_error"  # the measure of a bound relative to a sample mean's standard error
# Scene fields that say what is simulated at which cost, never how accurately.
# angle: a base calibrated head-on covers every angle at the same normal speed (the velocities it
# brackets are normal speeds): exact on the rigid wall (e and the contact time do not depend on psi
# there, tests/test_oblique.py), an assumption on a deformable target that `snakemake verify` checks
_FREE_FIELDS = {"impact_velocity", "temperature", "seed", "sample_every", "max_steps", "angle"}


@dataclass(frozen=True)
class Tolerance:
    """A requested bound: measure (cor, contact_time, max_force) and its error."""

    measure: str
    error: float

    def __str__(self):
        return f"{self.measure}={self.error:g}"

    @property
    def relative(self):
        """Whether the bound is a fraction of the sample mean's standard error (T > 0 only)."""
        return self.measure == STANDARD_ERROR

    @property
    def column(self):
        """The calibration table's column of the error this bound is on."""
        return ERROR_COLUMNS["cor" if self.relative else self.measure]


def parse_tolerance(text):
    """'1e-3' (the COR), 'contact_time=1e-3' or 'standard_error=0.25' (the COR's bias as a
    fraction of a sample mean's standard error) -> Tolerance; SceneError if it is not one."""
    measure, sep, value = str(text).rpartition("=")
    measure = measure if sep else "cor"
    try:
        error = float(value)
    except ValueError:
        error = None
    in_range = error is not None and is_number(error) and 0 < error <= 1
    if measure == STANDARD_ERROR and not in_range:
        raise SceneError(f"--tolerance standard_error=F: the fraction of the standard error must be in (0, 1], "
                         f"got {text!r}")
    if measure not in (*ERROR_COLUMNS, STANDARD_ERROR) or not in_range:
        raise SceneError(f"--tolerance must be an error in (0, 1], optionally as MEASURE=ERROR with "
                         f"MEASURE one of {', '.join(ERROR_COLUMNS)}, or standard_error=F at T > 0, got {text!r}")
    return Tolerance(measure, error)


@dataclass
class Choice:
    """What --tolerance chose: settings to apply to the scene, and what it promises."""

    tolerance: Tolerance
    settings: dict
    predicted_error: float | None
    fallback: bool
    note: str
    base: str | None = None
    ladder: str | None = None
    calibrated_velocities: list = field(default_factory=list)
    calibrated_temperature: float | None = None
    safety: float = DEFAULT_SAFETY
    table: str = ""
    table_sha256: str = ""
    standard_error: float | None = None   # the predicted standard error of the study's sample mean
    samples: int | None = None            # the samples that mean is over

    def to_dict(self):
        relative = {} if self.standard_error is None else {"standard_error_predicted": self.standard_error,
                                                             "samples": self.samples}
        return relative | {"measure": self.tolerance.measure, "tolerance": self.tolerance.error,
                "settings": self.settings, "predicted_error": self.predicted_error,
                "fallback": self.fallback, "note": self.note, "base": self.base, "ladder": self.ladder,
                "calibrated_velocities": self.calibrated_velocities,
                "calibrated_temperature": self.calibrated_temperature, "safety": self.safety,
                "calibration_table": self.table, "calibration_sha256": self.table_sha256}


@functools.cache
def _table(path):
    """(rows, sha256) of the calibration table at `path`, every cell checked; SceneError (one line
    naming the file, and the line and column where it is bad) if it is missing or bad."""
    path = Path(path)
    if not path.exists():
        raise SceneError(f"--tolerance needs the calibration table {path}; build it with "
                         "`snakemake -j2 calibrate` (or pass --calibration FILE)")
    try:
        return read_table_and_sha256(path)
    except CalibrationTableError as error:
        raise SceneError(f"--tolerance: {error}; rebuild it with `snakemake -j2 calibrate`") from None


def _bracket(values, x):
    """The calibrated values that bracket x: [x] if calibrated, else its neighbours; [] outside."""
    values = sorted(set(values))
    if not values or x < values[0] * (1 - 1e-12) or x > values[-1] * (1 + 1e-12):
        return []
    close = [v for v in values if abs(v - x) <= 1e-12 * max(abs(x), 1e-300)]
    if close:
        return close
    below = max(v for v in values if v < x)
    above = min(v for v in values if v > x)
    return [below, above]


def _covers(spec, base_params, scene, tuned):
    """Whether a base's calibration applies to `scene` (all other settings as calibrated)."""
    params = scene.to_dict()
    for name, value in base_params.items():
        if name in _FREE_FIELDS or name in tuned or name == "model":
            continue
        if not spec.calibration_covers(name, value, params[name]):
            return False
    return True


class Candidate(NamedTuple):
    """One calibrated setting that could run a scene: what it promises and what it costs.
    Ordered by its predicted error first, so min(candidates) is the most accurate."""

    predicted_error: float
    cost: float              # wall seconds of a calibration run at that setting
    base: str
    ladder: str
    settings: dict
    velocities: list         # the calibrated v/c that bracket the scene's
    temperature: float       # the calibrated T/T0 it holds for
    standard_error: float | None = None   # T > 0: the predicted standard error of the study's mean

    def bound(self, tolerance):
        """The largest predicted error `tolerance` allows this candidate."""
        return tolerance.error * self.standard_error if tolerance.relative else tolerance.error


def choose(scene, tolerance, table=DEFAULT_TABLE, safety=DEFAULT_SAFETY, samples=1):
    """The Choice for `scene` under `tolerance` (a Tolerance or its text): the cheapest candidate
    whose predicted error is within it, else the paper's settings and why. samples: how many
    seeds the scene's sample mean is over (a standard_error tolerance needs it)."""
    if not isinstance(tolerance, Tolerance):
        tolerance = parse_tolerance(tolerance)
    if tolerance.relative and scene.temperature <= 0:
        raise SceneError(f"--tolerance {tolerance}: a bound relative to the standard error of a sample mean "
                         "holds at T > 0 only (a T = 0 run has no spread); give an error such as 1e-3")
    rows, digest = _table(str(table))
    common = {"tolerance": tolerance, "safety": safety, "table": str(table), "table_sha256": digest}
    candidates, reasons = _candidates(scene, rows, tolerance.column, safety, samples)
    if tolerance.relative:  # a base without a calibrated spread cannot predict the standard error
        spreadless = [c for c in candidates if c.standard_error is None]
        if spreadless:
            reasons.append(f"{spreadless[0].base} has no sample spread at v/c = "
                           + ", ".join(f"{v:g}" for v in spreadless[0].velocities))
        candidates = [c for c in candidates if c.standard_error is not None]
        common |= {"samples": samples}
    if not candidates:
        note = ("no calibration covers this scene (" + "; ".join(reasons or ["no base for its model"])
                + "): running at the paper's settings")
        return Choice(settings={}, predicted_error=None, fallback=True, note=note, **common)
    good = [c for c in candidates if c.predicted_error <= c.bound(tolerance)]
    if not good:
        return _unreachable(scene, tolerance, candidates, common)
    best = min(good, key=lambda c: (c.cost, c.predicted_error))
    if tolerance.relative:
        note = (f"{_describe(best.settings)}: predicted bias {best.predicted_error:.2g} <= {tolerance.error:g} x "
                f"the predicted standard error {best.standard_error:.2g} of a {samples}-sample mean ({safety:g} x "
                f"the calibrated bias bound at v/c = {', '.join(f'{v:g}' for v in best.velocities)}, "
                f"T/T0 = {best.temperature:g}; base {best.base})")
        common |= {"standard_error": best.standard_error}
    else:
        what = "bias bound" if best.temperature > 0 else "error"
        note = (f"{_describe(best.settings)}: predicted {tolerance.measure} error {best.predicted_error:.2g} <= "
                f"{tolerance.error:g} ({safety:g} x the calibrated {what} at v/c = "
                f"{', '.join(f'{v:g}' for v in best.velocities)}, T/T0 = {best.temperature:g}; base {best.base})")
    return Choice(settings=best.settings, predicted_error=best.predicted_error, fallback=False, note=note,
                  base=best.base, ladder=best.ladder, calibrated_velocities=best.velocities,
                  calibrated_temperature=best.temperature, **common)


def _unreachable(scene, tolerance, candidates, common):
    """The Choice where no candidate reaches the tolerance: ill-conditioned here (a plastic impact:
    even the paper's settings are off the converged reference by more than it), so the paper's
    settings, and say so."""
    paper = [c for c in candidates if _is_default(scene.spec, c.settings)]
    best = min(candidates)
    if tolerance.relative:
        common = common | {"standard_error": best.standard_error}
    note = (f"no calibrated setting reaches {tolerance} at v/c = {scene.impact_velocity:g}, "
            f"T/T0 = {scene.temperature:g} (the most accurate, {_describe(best.settings)}, is predicted to "
            f"{best.predicted_error:.2g}" + (f"; the paper's to {paper[0].predicted_error:.2g}" if paper else "")
            + (f"; allowed {best.bound(tolerance):.2g}" if tolerance.relative else "")
            + "): running at the paper's settings")
    return Choice(settings={}, predicted_error=paper[0].predicted_error if paper else None, fallback=True,
                  note=note, base=best.base, calibrated_velocities=best.velocities,
                  calibrated_temperature=best.temperature, **common)


def _candidates(scene, rows, error_column, safety, samples=1):
    """(the candidates of the nearest base that covers `scene`, why the other bases offer none)."""
    from .scene import Scene

    spec = scene.spec
    candidates, reasons = [], []
    nearest = None  # the distance of the nearest covering base: only its candidates count
    for base in sorted({r["base"] for r in rows if r["model"] == scene.model}):
        mine = [r for r in rows if r["base"] == base]
        tunable = [r for r in mine if r["tunable"]]
        tuned = {name for r in tunable for name in r["settings"]}
        base_scene = Scene(**_base_fields(mine[0]), impact_velocity=scene.impact_velocity)
        if not _covers(spec, base_scene.to_dict(), scene, tuned):
            reasons.append(f"{base} is calibrated for other settings")
            continue
        distance = spec.calibration_distance(base_scene.to_dict(), scene.to_dict())
        if nearest is not None and distance > nearest:
            continue
        if nearest is None or distance < nearest:
            nearest, candidates = distance, []
        found = _base_candidates(scene, base, tunable, error_column, safety, samples)
        if isinstance(found, str):
            reasons.append(found)
        else:
            candidates += found
    return candidates, reasons


def _base_candidates(scene, base, tunable, error_column, safety, samples=1):
    """The candidates one covering base offers `scene` (its tunable rows), or why it offers none."""
    if scene.temperature > 0:
        temperatures = sorted({r["temperature"] for r in tunable if r["temperature"] > 0})
        above = [t for t in temperatures if t >= scene.temperature * (1 - 1e-12)]
        if not above:
            return f"{base} is calibrated for T/T0 <= {max(temperatures, default=0):g}"
        calibrated_temperature = above[0]
    else:
        calibrated_temperature = 0.0
    at = [r for r in tunable if r["temperature"] == calibrated_temperature]
    velocities = _bracket([r["impact_velocity"] for r in at], scene.normal_velocity)
    if not velocities:
        return (f"{base} at T/T0 = {calibrated_temperature:g} is calibrated for v/c in "
                f"[{min(r['impact_velocity'] for r in at):g}, {max(r['impact_velocity'] for r in at):g}]")
    if calibrated_temperature > 0:
        spread = sample_spread(at, velocities)
        error = (None if spread is None
                 else spread * math.sqrt(scene.temperature / calibrated_temperature) / math.sqrt(samples))
        return [c._replace(standard_error=error)
                for c in _thermal_candidates(scene.spec, base, at, velocities, calibrated_temperature, safety)]
    found = []
    for ladder, settings_key in sorted({(r["ladder"], _key(r["settings"])) for r in at}, key=str):
        needed = [r for r in at if r["ladder"] == ladder and _key(r["settings"]) == settings_key
                  and r["impact_velocity"] in velocities]
        if len(needed) != len(velocities) or any(r["status"] != "ok" or r[error_column] is None for r in needed):
            continue
        cost = sum(r["wall_seconds"] for r in needed) / len(needed)
        found.append(Candidate(safety * max(r[error_column] for r in needed), cost, base, ladder,
                               needed[0]["settings"], velocities, calibrated_temperature))
    return found


def bias_bound(rows, order, reference):
    """(b, upper) of the time-step bias of a sample-mean COR at one (T, v): the weighted fit
    mean(dt) - mean(dt_ref) = b (dt^p - dt_ref^p) over the ladder's finished rows (weights 1/SE^2,
    p the integrator's order), and upper = |b| + 2 sigma_b (sigma_b scaled up by the fit's
    reduced chi^2 when above 1). The bias of a setting against the converged ensemble is then
    at most upper x dt^p. None without two rows with a standard error."""
    points = [(r["value"] ** order - reference ** order, r["cor"] - r["cor_reference"], r["cor_error_se"])
              for r in rows if r["status"] == "ok" and r["cor_error_se"]]
    if len(points) < 2:
        return None
    weight = sum(x * x / se ** 2 for x, _, se in points)
    b = sum(x * y / se ** 2 for x, y, se in points) / weight
    chi2 = sum((y - b * x) ** 2 / se ** 2 for x, y, se in points) / (len(points) - 1)
    return b, abs(b) + 2 * max(1.0, math.sqrt(chi2)) / math.sqrt(weight)


def sample_spread(rows, velocities):
    """The sample standard deviation of one COR at the calibrated (T, v): at each of `velocities`
    the root-mean-square of the finished rows' spreads (every ladder value is a sample set of its
    own), and of the bracketing velocities the smaller. None where a velocity has none."""
    spreads = []
    for v in velocities:
        found = [r["cor_std"] for r in rows if r["impact_velocity"] == v and r["status"] == "ok" and r["cor_std"]]
        if not found:
            return None
        spreads.append(math.sqrt(sum(s * s for s in found) / len(found)))
    return min(spreads)


def _thermal_candidates(spec, base, rows, velocities, temperature, safety):
    """Candidates at T > 0: each time-step ladder's values and its reference, predicted from the
    bias fit at every bracketing velocity (rows of other knobs: |difference| + 2 SE)."""
    candidates = []
    for ladder in sorted({r["ladder"] for r in rows}):
        mine = [r for r in rows if r["ladder"] == ladder]
        reference = mine[0]["reference"]
        order = spec.convergence_order(mine[0]["settings"]) if mine[0]["knob"] == "dt" else None
        bounds = {}
        for v in velocities:
            at_v = [r for r in mine if r["impact_velocity"] == v]
            fit = bias_bound(at_v, order, reference["dt"]) if order else None
            bounds[v] = None if fit is None else fit[1]
        options = [(r["settings"], r["value"]) for r in mine]
        options = list({_key(s): (s, value) for s, value in options}.values())
        for settings, value in options + ([(reference, reference.get(mine[0]["knob"]))] if order else []):
            needed = [r for r in mine if _key(r["settings"]) == _key(settings) and r["impact_velocity"] in velocities]
            is_reference = settings is reference
            if not is_reference and (len(needed) != len(velocities) or any(r["status"] != "ok" for r in needed)):
                continue
            if order:
                if any(bounds[v] is None for v in velocities):
                    continue
                prediction = max(bounds[v] for v in velocities) * value ** order
            else:
                if any(r["cor_error"] is None or r["cor_error_se"] is None for r in needed):
                    continue
                prediction = max(r["cor_error"] + 2 * r["cor_error_se"] for r in needed)
            if is_reference:  # not in the table: it costs about what its step says against the ladder's
                finished = [r for r in mine if r["status"] == "ok" and r["impact_velocity"] in velocities]
                cost = max(r["wall_seconds"] * r["value"] / value for r in finished) if finished else math.inf
            else:
                cost = sum(r["wall_seconds"] for r in needed) / len(needed)
            candidates.append(Candidate(safety * prediction, cost, base, ladder, dict(settings), velocities,
                                        temperature))
    return candidates


def _is_default(spec, settings):
    """Whether `settings` are the model's paper settings (its default time step and knobs)."""
    defaults = spec.paper_settings()
    return all(name in defaults and defaults[name] == value for name, value in settings.items())


def _key(settings):
    return tuple(sorted(settings.items()))


def _describe(settings):
    return ", ".join(f"{k} = {v:g}" if isinstance(v, float) else f"{k} = {v}" for k, v in sorted(settings.items()))


def _base_fields(row):
    """The scene fields of a calibration row's base (its model and fixed settings)."""
    return {"model": row["model"], **row.get("base_scene", {})}


def apply(scene, tolerance, explicit=(), table=DEFAULT_TABLE, safety=DEFAULT_SAFETY, warn=True, samples=1):
    """(scene with the chosen settings, Choice). explicit: settings the user set by hand,
    which --tolerance may not override (SceneError); samples: the seeds of the scene's sample mean."""
    rows, _ = _table(str(table))
    tuned = {name for r in rows if r["model"] == scene.model and r["tunable"] for name in r["settings"]}
    clash = sorted(set(explicit) & tuned)
    if clash:
        raise SceneError(f"--tolerance chooses {', '.join(clash)}; do not set it as well")
    choice = choose(scene, tolerance, table, safety, samples)
    if choice.fallback and warn:
        print(f"diskimpact: --tolerance {choice.tolerance}: {choice.note}", file=sys.stderr)
    return scene.with_(**choice.settings), choice


