"""What to simulate: one impact of one disk on the wall.

A scene has the fields every model shares (below) and the knobs of its model (radius for
model A, modes for model B, ...; `diskimpact models` lists them), read as attributes:
``Scene(model="A", impact_velocity=0.1, radius=6).radius``. Knob defaults, the time step
and the wall come from the model in the registry (diskimpact.models).
"""

import math
from types import MappingProxyType

from . import defaults, models
from .models import SceneError, is_number

__all__ = ["Scene", "SceneError", "MIN_VELOCITY", "MAX_TEMPERATURE", "MAX_ANGLE", "NEWER_FIELDS", "check_step_budget"]

# Shared fields added after records were written: a record without one ran at its default.
NEWER_FIELDS = ("angle",)

MIN_VELOCITY = 1e-6
MAX_TEMPERATURE = 1.0  # T0 = m c^2 / k_B: thermal speeds of c tear any disk apart
MAX_DT = 1.0           # model time units, as the config's schema bounds it (its ladders stop at 0.08)

FLOAT_FIELDS = ("impact_velocity", "angle", "temperature", "dt", "wall_decay", "wall_strength_ratio",
                "gap_tolerance", "energy_drift_bound")
MAX_ANGLE = 90.0       # degrees from the wall normal, exclusive: at 90 the disk slides past
SHARED_FIELDS = {
    # name: (default, unit, meaning)
    "impact_velocity": (None, "c", "the disk's speed |v| before the impact, > 0 (its normal part |v| cos(angle))"),
    "angle": (0.0, "degrees", "incidence angle psi from the wall normal, in [0, 90): the disk moves along +x "
              "at |v| sin(psi) and towards the wall at |v| cos(psi)"),
    "temperature": (0.0, "T0 = m c^2 / k_B", "temperature of the initial internal motion"),
    "seed": (1, "1", "seed of the initial internal motion"),
    "dt": (None, "model time unit", "time step; None takes the model's paper value"),
    "wall_decay": (None, "1 / model length unit", "wall decay rate a; None takes the paper value"),
    "wall_strength_ratio": (defaults.WALL_STRENGTH_RATIO, "1", "V0 / a (paper: 1/2)"),
    "gap_tolerance": (defaults.GAP_TOLERANCE, "1", "wall energy at the start and at the end of "
                      "contact, as a fraction of the kinetic energy"),
    "energy_drift_bound": (defaults.ENERGY_DRIFT_BOUND, "initial total energy",
                           "a run whose |E - E0| / E0 exceeds this stops with an error"),
    "sample_every": (20, "steps", "steps between samples of the time series"),
    "max_steps": (20_000_000, "steps", "give up (with an error) if contact has not ended by then"),
}


class Scene:
    """One normal impact; immutable. Unknown fields and knobs of another model are refused."""

    __slots__ = ("model", "knobs", *SHARED_FIELDS)

    def __init__(self, model, impact_velocity, **fields):
        spec = models.get(model)
        values = {name: default for name, (default, _, _) in SHARED_FIELDS.items()}
        values["impact_velocity"] = impact_velocity
        knobs = {knob.name: knob.default for knob in spec.knobs}
        for name, value in fields.items():
            if name in values:
                values[name] = value
            elif name in knobs:
                knobs[name] = value
            else:
                allowed = ", ".join(k.name for k in spec.knobs) or "none"
                raise SceneError(f"model {spec.name} has no setting {name!r} (its knobs: {allowed})")
        if values["dt"] is None:
            values["dt"] = spec.default_dt
        if values["wall_decay"] is None:
            values["wall_decay"] = spec.default_wall_decay
        for name in FLOAT_FIELDS:  # 25 and 25.0 make the same scene and the same record
            if is_number(values[name]):
                values[name] = float(values[name])
        object.__setattr__(self, "model", spec.name)
        object.__setattr__(self, "knobs", MappingProxyType(
            {k.name: k.check(knobs[k.name], spec.name) for k in spec.knobs}))
        for name, value in values.items():
            object.__setattr__(self, name, value)
        _validate_shared(self)
        spec.validate(self)

    def __reduce__(self):
        """Pickle and copy as the fields that build the scene again (and check it again)."""
        return _rebuild, (self.to_dict(),)

    def __getattr__(self, name):
        knobs = object.__getattribute__(self, "knobs")
        if name in knobs:
            return knobs[name]
        raise AttributeError(f"model {self.model} scene has no field or knob {name!r}")

    def __setattr__(self, name, value):
        raise AttributeError("a Scene is immutable; use scene.with_(...)")

    def __eq__(self, other):
        return isinstance(other, Scene) and self.to_dict() == other.to_dict()

    def __hash__(self):
        return hash(tuple(sorted(self.to_dict().items())))

    def __repr__(self):
        return "Scene(" + ", ".join(f"{k}={v!r}" for k, v in self.to_dict().items()) + ")"

    @property
    def spec(self):
        """The registered model that runs this scene."""
        return models.get(self.model)

    @property
    def normal_velocity(self):
        """|v| cos(psi): the speed towards the wall (c), the one the normal COR divides by."""
        return self.impact_velocity * math.cos(math.radians(self.angle))

    @property
    def tangential_velocity(self):
        """|v| sin(psi): the speed along the wall, +x (c)."""
        return self.impact_velocity * math.sin(math.radians(self.angle))

    @property
    def wall_strength(self):
        """V0 = wall_strength_ratio * a, in the model's energy unit per wall point."""
        return self.wall_strength_ratio * self.wall_decay

    def with_(self, **changes):
        return Scene(**(self.to_dict() | changes))

    def to_dict(self):
        """Everything a rerun needs: the model, the shared fields and the model's knobs."""
        return {"model": self.model, **{name: getattr(self, name) for name in SHARED_FIELDS}, **self.knobs}


def _rebuild(fields):
    return Scene(**fields)


def _require(condition, message):
    if not condition:
        raise SceneError(message)


def _validate_shared(scene):
    """Raise SceneError naming the first bad shared field of `scene`."""
    v = scene.impact_velocity
    _require(is_number(v) and v > 0, f"impact_velocity must be a finite number > 0 (units of c), got {v!r}")
    _require(v >= MIN_VELOCITY, f"impact_velocity must be >= {MIN_VELOCITY:g} c "
                                f"(slower contacts are all wall), got {v!r}")
    _require(v < 1, f"impact_velocity must be below the sound speed c, got {v!r}")
    psi = scene.angle
    _require(is_number(psi) and 0 <= psi < MAX_ANGLE,
             f"angle must be a number in [0, {MAX_ANGLE:g}) degrees from the wall normal, got {psi!r}")
    _require(scene.normal_velocity >= MIN_VELOCITY, f"the normal speed |v| cos(angle) must be >= {MIN_VELOCITY:g} c, "
                                                   f"got {scene.normal_velocity:.3g} (v = {v!r}, angle = {psi!r})")
    _require(is_number(scene.temperature) and 0 <= scene.temperature <= MAX_TEMPERATURE,
             f"temperature must be a number in [0, {MAX_TEMPERATURE:g}] (units of T0), got {scene.temperature!r}")
    _require(isinstance(scene.seed, int) and not isinstance(scene.seed, bool) and 0 < scene.seed < 2**31,
             f"seed must be an integer in 1 .. 2^31-1, got {scene.seed!r}")
    _require(is_number(scene.dt) and 0 < scene.dt <= MAX_DT, f"dt must be a number in (0, {MAX_DT:g}] (the model's time "
             f"unit: {MAX_DT:g} is far past any step the calibration found stable), got {scene.dt!r}")
    _require(is_number(scene.wall_decay) and scene.wall_decay > 0,
             f"wall_decay must be a finite number > 0, got {scene.wall_decay!r}")
    if scene.spec.wall_decay_limits is not None:
        low, high = scene.spec.wall_decay_limits
        _require(low <= scene.wall_decay <= high, f"wall_decay (model {scene.model}) must be in [{low:g}, {high:g}] "
                                                 f"/ {scene.spec.length_unit}, got {scene.wall_decay!r}")
    _require(is_number(scene.wall_strength_ratio) and scene.wall_strength_ratio > 0,
             f"wall_strength_ratio must be a finite number > 0, got {scene.wall_strength_ratio!r}")
    _require(is_number(scene.gap_tolerance) and 0 < scene.gap_tolerance < 1,
             f"gap_tolerance must be in (0, 1), got {scene.gap_tolerance!r}")
    _require(is_number(scene.energy_drift_bound) and scene.energy_drift_bound > 0,
             f"energy_drift_bound must be a finite number > 0, got {scene.energy_drift_bound!r}")
    for name in ("sample_every", "max_steps"):
        value = getattr(scene, name)
        _require(isinstance(value, int) and not isinstance(value, bool) and value >= 1,
                 f"{name} must be a positive integer, got {value!r}")
    _require(math.isfinite(scene.wall_strength), "wall_strength_ratio * wall_decay must be finite")


def check_step_budget(scene):
    """Raise SceneError if a run of `scene` cannot end within its step budget max_steps.

    The estimate (the model's step_estimate) is a low one, so a scene it refuses would have
    run out of steps, after all of them: the command line asks this before it starts a run.
    """
    estimate = scene.spec.step_estimate(scene)
    if not estimate <= scene.max_steps:  # also a NaN or an infinite estimate
        said = f"about {estimate:.3g}" if math.isfinite(estimate) else "more than 1e308"
        raise SceneError(f"model {scene.model}, v = {scene.impact_velocity!r} c, dt = {scene.dt!r}: the run "
                         f"would take {said} steps, more than its budget max_steps = {scene.max_steps}; "
                         "a larger impact_velocity or dt needs fewer")
