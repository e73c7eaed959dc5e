"""Model B's entry in the model registry: its knobs, defaults and units (light to import)."""

import functools
import math

from .. import defaults
from ..models import Knob, Model, RunCost, SceneError
from .modes import MAX_MODES
from .schemes import INTEGRATORS

# The paper's modal disk (Gerl & Zippelius 1999, as Hayakawa & Kuninaka 2001 ran it), in R and R/c.
MODAL_WALL_DECAY = 500.0            # a R
MODAL_DT = 5.0e-3                   # R/c
MODAL_MODES = 437                   # the paper's n <= 30, kR <= 30 box (1189: n, kR <= 50)

# Rim quadrature entries (points x modes) one array of the wall force holds: 5e7 doubles = 400 MB.
MAX_QUADRATURE_ENTRIES = 50_000_000


class ModalModel(Model):
    """Model B: the free modes of the elastic disk, integrated with exact free flow and wall kicks."""

    name = "B"
    label = "model B"
    role = "continuum"
    description = "Gerl-Zippelius modal continuum disk (NumPy/SciPy)"
    length_unit = "R"
    time_unit = "R / c"
    default_dt = MODAL_DT
    default_wall_decay = MODAL_WALL_DECAY
    knobs = (
        Knob("modes", MODAL_MODES, "modes",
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
    # a R: below 10 the wall reaches the upper half of the rim, which the rim integral leaves
    # out (exp(-a R) at phi = pi/2); 1e5 (200 times the paper's) needs ~1e4 quadrature points.
    wall_decay_limits = (10.0, 1e5)
    # benchmarks/run_cost.py: 40 to 2000 modes, yoshida4 (the mode tables built or cached apart)
    run_cost = RunCost(step_seconds=4.5e-5, work_seconds=2.0e-7, memory_base=82e6, memory_per_work=12e3)

    def validate(self, scene):
        """The contact window needs the 2D Hertz estimate of the compression, which holds up to
        v = 0.32 c; an explicit quadrature spacing must keep the rim arrays in memory."""
        limit = _velocity_limit()
        if scene.impact_velocity >= limit:
            raise SceneError(f"impact_velocity (model B) must be below {limit:.3f} c, where the 2D Hertz "
                             f"estimate of its contact window ends (a compression of R/2), "
                             f"got {scene.impact_velocity!r}")
        spacing = scene.quadrature_spacing
        if spacing is not None and scene.modes * math.pi / spacing > MAX_QUADRATURE_ENTRIES:
            raise SceneError(f"quadrature_spacing (model B) {spacing!r} rad with {scene.modes} modes needs "
                             f"{scene.modes * math.pi / spacing:.3g} rim entries, more than "
                             f"{MAX_QUADRATURE_ENTRIES:.0e}: a coarser spacing or fewer modes")

    def wall_strength_unit(self):
        return "Y R^2 per radian of rim"

    def convergence_order(self, settings):
        return {"yoshida4": 4, "strang": 2, "rk4": 4}[settings.get("integrator", self.knob("integrator").default)]

    def work(self, record):
        return record.settings["mode_count"], "mode-steps"

    def run_work(self, scene):
        return scene.modes, "modes"

    def trajectory_sites(self, scene):
        from .sites import ring_sizes

        return int(sum(ring_sizes()))

    def legend_label(self, params):
        return f"{self.label}, {params['modes']} modes"

    def run(self, scene, verbose=False, table=None, trajectory=None):
        """Run one impact; table (a modes.ModeTable) replaces the one scene.modes selects;
        trajectory: a diskimpact.trajectory.TrajectoryRequest, the dump of a polar grid of
        points inside the disk (modal/sites.py), None for none.

        Raises InstabilityError if the run goes unstable, ContactNotOverError if contact is not
        over after scene.max_steps. The integrator is imported here, so that asking the
        registry about model B costs nothing.
        """
        from .modal_run import run_modal_impact

        return run_modal_impact(scene, verbose, table, trajectory)


@functools.cache
def _velocity_limit():
    from ..hertz import quasistatic_velocity_limit
    from .hamiltonian import disk_mass

    return quasistatic_velocity_limit(disk_mass(), defaults.POISSON_RATIO)


MODEL = ModalModel()
