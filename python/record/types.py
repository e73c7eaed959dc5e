"""What a run returns (ImpactResult), the record every model's result becomes (ImpactRecord),
and the units the record states.

A model's run returns an ImpactResult: the shared measures in reduced units (R, c, Y R), the
time series with one fixed set of keys, the configuration before and after, and its own
settings and results with their units. diskimpact.record.build_record turns it into the
record, the same schema for every model.

Record schema diskimpact.impact/2 (its structure: schemas/record.schema.json):
    model, model_label, params (the scene: Scene(**params) runs it again), derived (wall_strength
    V0 = ratio * a), param_units (of params and derived), tags (which
    study, knob and value the workflow ran it for), the shared measures (cor, contact_time,
    max_compression, max_force, energy_drift, energy_drift_max, steps, wall_seconds) with
    their units in `units`, specific = {model: {settings, results, units}}, versions, commit,
    outputs (file names beside the record), tolerance (null, or what --tolerance chose: the
    measure and bound, the settings, the predicted error, the calibration table and its sha256).
"""

from dataclasses import asdict, dataclass, field
import json

import numpy as np

from .. import models
from ..scene import SHARED_FIELDS

SCHEMA = "diskimpact.impact/2"
OLD_SCHEMAS = ("diskimpact.impact/1",)

SHARED_MEASURES = ("cor", "contact_time", "max_compression", "max_force", "energy_drift",
                   "energy_drift_max")
RECORD_UNITS = {
    "cor": "1",
    "contact_time": "R / c",
    "max_compression": "R",
    "max_force": "Y R (per unit thickness)",
    "energy_drift": "initial total energy",
    "energy_drift_max": "initial total energy",
    "steps": "time steps",
    "wall_seconds": "s",
    "impact_velocity": "c",
    "temperature": "T0 = m c^2 / k_B",
}
# The time series every model writes, in reduced units (one sample every scene.sample_every steps).
SERIES_UNITS = {
    "time": "R / c",
    "compression": "R (h = R - height of the centre of mass)",
    "indentation": "R (the disk's own compression at its lowest point)",
    "rim_gap": "R (height of the lowest point of the disk)",
    "force": "Y R",
    "velocity": "impact velocity (v_cm,y / v)",
    "energy": "initial total energy ((E - E0) / E0)",
}
SERIES_KEYS = tuple(SERIES_UNITS)
CONFIGURATION_KEYS = ("initial_positions", "final_positions", "bonds", "triangles", "disk_radius")


def param_units(spec):
    """{field: unit} of a record of model `spec`: the shared scene fields, the model's own and derived."""
    return {name: unit for name, (_, unit, _) in SHARED_FIELDS.items()} | spec.param_units()


@dataclass
class Configuration:
    """Points of the disk before and after the impact, in the model's length unit.

    initial, final: (N, 2); bonds (M, 2) and triangles (K, 3): 0-based point indices (empty
    for a model without a network); radius: the disk radius in the same unit.
    """

    initial: np.ndarray
    final: np.ndarray
    bonds: np.ndarray = field(default_factory=lambda: np.zeros((0, 2), dtype=np.int64))
    triangles: np.ndarray = field(default_factory=lambda: np.zeros((0, 3), dtype=np.int64))
    radius: float = 1.0


@dataclass
class Measures:
    """What every model measures, in the units of RECORD_UNITS (the fields of SHARED_MEASURES and steps)."""

    cor: float
    contact_time: float
    max_compression: float
    max_force: float
    energy_drift: float
    energy_drift_max: float
    steps: int


@dataclass
class ImpactResult(Measures):
    """What a model's run returns: the shared Measures, and

    series: {SERIES_KEYS: 1D arrays}; configuration: the points before and after; settings:
    what the model derived from the scene (gap, point count, integrator, ...); results: its
    own measures; units: of settings and results; versions: of the software it ran.
    """

    series: dict
    configuration: Configuration
    settings: dict = field(default_factory=dict)
    results: dict = field(default_factory=dict)
    units: dict = field(default_factory=dict)
    versions: dict = field(default_factory=dict)
    trajectory: object = None  # a diskimpact.trajectory.TrajectorySites when the run wrote one


class RecordError(ValueError):
    """A record file that cannot be read or does not hold a valid record; names the file."""


@dataclass
class ImpactRecord(Measures):
    """One impact, as written to JSON (see the module docstring)."""

    model: str
    model_label: str
    params: dict
    derived: dict
    param_units: dict
    tags: dict
    wall_seconds: float
    specific: dict
    versions: dict
    commit: str | None
    tolerance: dict | None = None
    outputs: dict = field(default_factory=dict)
    units: dict = field(default_factory=lambda: dict(RECORD_UNITS))
    schema: str = SCHEMA

    @property
    def curve_params(self):
        """params with the settings --tolerance chose put back to the model's defaults (what
        the scene asked for): the records of one curve share one label whatever each run's
        time step was."""
        if not self.tolerance or not self.tolerance.get("settings"):
            return self.params
        defaults = models.get(self.model).paper_settings()
        return self.params | {name: defaults[name] for name in self.tolerance["settings"] if name in defaults}

    @property
    def tolerance_text(self):
        """'cor=0.001' if --tolerance chose this run's settings, else ''."""
        if not self.tolerance:
            return ""
        return f"{self.tolerance['measure']}={self.tolerance['tolerance']:g}"

    @property
    def settings(self):
        """The model's derived settings (its part of `specific`)."""
        return self.specific[self.model]["settings"]

    @property
    def results(self):
        """The model's own results (its part of `specific`)."""
        return self.specific[self.model]["results"]

    def to_dict(self):
        return asdict(self)

    def to_json(self):
        return json.dumps(self.to_dict(), indent=2, sort_keys=True, allow_nan=False)


# The keys every record has (a record may lack tolerance; schema is checked on its own, first).
REQUIRED_KEYS = tuple(name for name in ImpactRecord.__dataclass_fields__ if name not in ("schema", "tolerance"))
