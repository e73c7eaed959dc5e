"""The record builder: a model's checked result, and the scene it ran, become an ImpactRecord."""

import numpy as np

from .provenance import git_commit, software_versions
from .types import SHARED_MEASURES, ImpactRecord, param_units
from .validation import check_result


def build_record(scene, result, wall_seconds, tags=None, tolerance=None):
    """The record of `result`, a run of `scene`; tags (str -> str/number) from the workflow;
    tolerance: what --tolerance chose (diskimpact.tolerance.Choice.to_dict()), or None."""
    check_result(scene, result)
    spec = scene.spec
    return ImpactRecord(
        model=spec.name,
        model_label=spec.label,
        params=scene.to_dict(),
        derived={"wall_strength": scene.wall_strength},
        param_units=param_units(spec),
        tags=dict(tags or {}),
        **{name: float(getattr(result, name)) for name in SHARED_MEASURES},
        steps=int(result.steps),
        wall_seconds=float(wall_seconds),
        specific={spec.name: {"settings": _plain(result.settings), "results": _plain(result.results),
                              "units": dict(result.units)}},
        versions=software_versions(result.versions),
        commit=git_commit(),
        tolerance=tolerance,
    )


def _plain(values):
    """JSON-able copy: numpy scalars to Python numbers."""
    return {key: (value.item() if isinstance(value, np.generic) else value) for key, value in values.items()}
