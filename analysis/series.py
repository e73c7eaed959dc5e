"""Wall force against compression from the records' time series, beside the theory curves."""

import numpy as np

from . import theory
from .base import RecordAnalysis

COLUMNS = ("model", "modes", "radius", "impact_velocity", "cor", "time", "compression", "force",
           "hertz_force", "quasistatic_force", "quasistatic_damping")


def series_path(record_path, record):
    """The .npz time series written beside a record."""
    return record_path.parent / record.outputs["series"]


class ForceCompression(RecordAnalysis):
    """results["rows"]: the sampled (h/R, F/(YR)) during contact of every record, with the
    2D Hertz force at the same h and the quasi-static force whose damping A reproduces the
    record's COR (A = 0 when the COR is 1 within 1e-9).
    """

    def _prepare(self):
        self.results["rows"] = []

    def _single_record(self, record, path):
        series = np.load(series_path(path, record))
        time, compression, force = series["time"], series["compression"], series["force"]
        touching = force >= 1e-3 * force.max()
        time, compression, force = time[touching], compression[touching], force[touching]
        velocity = record.params["impact_velocity"]
        damping = theory.damping_for_cor(velocity, record.cor) if record.cor < 1 - 1e-9 else 0.0
        quasistatic = theory.quasistatic_impact(velocity, damping)
        hertz = np.where(compression > 0, theory.hertz_force(np.clip(compression, 0, 0.6)), 0.0)
        qs_force = np.interp(time - time[0], quasistatic.time, quasistatic.force, right=0.0)
        for k in range(len(time)):
            self.results["rows"].append({
                "model": record.model, "modes": record.params.get("modes"),
                "radius": record.params.get("radius"), "impact_velocity": velocity, "cor": record.cor,
                "time": time[k], "compression": compression[k], "force": force[k],
                "hertz_force": hertz[k], "quasistatic_force": qs_force[k], "quasistatic_damping": damping,
            })
