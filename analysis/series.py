"""Wall force against compression from the records' time series, beside the theory curves."""

import numpy as np

from diskimpact import models
from diskimpact.defaults import POISSON_RATIO
from diskimpact.hertz import max_compression
from diskimpact.record.side_files import read_series

from . import theory
from .base import RecordAnalysis

COLUMNS = ("model", "curve", "label", "impact_velocity", "cor", "time", "compression", "indentation",
           "force", "hertz_force", "quasistatic_force", "quasistatic_damping")


class ForceCompression(RecordAnalysis):
    """results["rows"]: the sampled compression and force F/(YR) during contact of every
    record, with the 2D Hertz force at the same compression and the quasi-static force whose
    damping A reproduces the record's COR (A = 0 when the COR is 1 within 1e-9).

    Two compressions: h = R - y0 (the seed's definition) and the indentation -u_r(R, 0), the
    disk's own compression at the contact point. They differ by the height at which the
    loaded rim floats on the soft exponential wall (about 0.03 R for model B at a R = 500), and
    are equal for a rigid wall, the case the Hertz law describes; so the theory curves are
    evaluated at the indentation where a record has one. The Hertz force takes the Poisson ratio
    a record's settings give (model B's poisson_ratio), else the lattice's 1/3.
    """

    def _prepare(self):
        self.results["rows"] = []

    def _single_record(self, record, path):
        series = read_series(path, record)
        time, compression, force = series["time"], series["compression"], series["force"]
        indentation = series["indentation"]
        touching = force >= 1e-3 * force.max()
        time, compression, force = time[touching], compression[touching], force[touching]
        indentation = indentation[touching]
        velocity = record.params["impact_velocity"]
        spec = models.get(record.model)
        damping = theory.damping_for_cor(velocity, record.cor) if record.cor < 1 - 1e-9 else 0.0
        quasistatic = theory.quasistatic_impact(velocity, damping)
        sigma = record.settings.get("poisson_ratio", POISSON_RATIO)
        # below the law's turning point, where it ends: 0.609 R at sigma = 1/3, 0.590 R at 0.289
        top = min(0.6, 0.99 * max_compression(sigma))
        hertz = np.where(indentation > 0, theory.hertz_force(np.clip(indentation, 0, top), sigma), 0.0)
        qs_force = np.interp(time - time[0], quasistatic.time, quasistatic.force, right=0.0)
        for k in range(len(time)):
            self.results["rows"].append({
                "model": record.model, "curve": spec.curve_label(record.curve_params),
                "label": spec.legend_label(record.curve_params), "impact_velocity": velocity, "cor": record.cor,
                "time": time[k], "compression": compression[k], "indentation": indentation[k],
                "force": force[k],
                "hertz_force": hertz[k], "quasistatic_force": qs_force[k], "quasistatic_damping": damping,
            })
