"""Model B's entry in the model registry: its knobs, defaults and units (light to import)."""

from .. import defaults
from ..models import Knob, Model

# integrator knob value -> the description a record keeps (integrate.STEPPERS builds each)
INTEGRATORS = {
    "yoshida4": "Yoshida 4th-order composition of Strang splitting (exact free modes, wall kicks)",
    "strang": "Strang splitting, 2nd order (exact free modes, wall kicks)",
    "rk4": "classical 4th-order Runge-Kutta on the whole Hamiltonian (not symplectic: modes and "
           "wall alike; stable for omega_max dt <= 2 sqrt(2))",
}
MAX_MODES = 20_000   # a dense mode table beyond this is more memory than any scene needs


class ModalModel(Model):
    """Model B: the free modes of the elastic disk, integrated with exact free flow and wall kicks."""

    name = "B"
    label = "model B"
    description = "Gerl-Zippelius modal continuum disk (NumPy/SciPy)"
    length_unit = "R"
    time_unit = "R / c"
    default_dt = defaults.MODAL_DT
    default_wall_decay = defaults.MODAL_WALL_DECAY
    knobs = (
        Knob("modes", defaults.MODAL_MODES, "modes",
             "437 or 1189: the paper's (n, kR <= 30) or (n, kR <= 50) boxes; another N: the N lowest",
             int, minimum=1, maximum=MAX_MODES),
        Knob("integrator", "yoshida4", "",
             "yoshida4: 4th-order symplectic composition, strang: 2nd-order splitting, "
             "rk4: classical Runge-Kutta (non-symplectic baseline)", str,
             choices=tuple(INTEGRATORS)),
        Knob("quadrature_spacing", None, "rad",
             "rim quadrature spacing; None: min(0.1/sqrt(a R), pi/(8 (n_max+2)))", float,
             minimum=1e-6, maximum=1.0, optional=True),
    )
    size_knob = "modes"
    size_quantity = "mode_count"

    def wall_strength_unit(self):
        return "Y R^2 per radian of rim"

    def convergence_order(self, settings):
        return {"yoshida4": 4, "strang": 2, "rk4": 4}[settings.get("integrator", self.knob("integrator").default)]

    def work(self, record):
        return record.settings["mode_count"], "mode-steps"

    def legend_label(self, params):
        return f"{self.label}, {params['modes']} modes"

    def run(self, scene, verbose=False, table=None):
        """Run one impact; table (a modes.ModeTable) replaces the one scene.modes selects.

        Raises InstabilityError if the run goes unstable, ContactNotOverError if contact is not
        over after scene.max_steps. The integrator is imported here, so that asking the
        registry about model B costs nothing.
        """
        from .impact import run_modal_impact

        return run_modal_impact(scene, verbose, table)


MODEL = ModalModel()
