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

# Poisson ratios sigma model B takes. Plane stress is stable for -1 < sigma < 1, but the N-lowest
# mode rule (mode_tables.lowest_modes) searches the orders n <= 2 kR + 4, which holds the
# Rayleigh-like modes (n / kR -> c_L / c_R at large n) only while c_L / c_R < 2: for
# -0.70 < sigma < 0.418 in plane stress (c_L / c_R = 1.68 at -0.5, 1.83 at 0.289, 1.88 at 1/3,
# 1.97 at 0.4); outside, 100 modes fail already (measured at sigma = -0.9 and 0.6). Within the
# limits below, the paper's boxes keep the same roots under a 5 times finer root scan and the
# 4000 lowest modes build (measured at the two ends).
POISSON_RATIO_LIMITS = (-0.5, 0.4)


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
        Knob("poisson_ratio", defaults.POISSON_RATIO, "1",
             "Poisson ratio sigma of the plane-stress disk: its modes and the Hertz estimate of the "
             "contact window (1/3: the triangular lattice's; 0.289: the random network's)", float,
             minimum=POISSON_RATIO_LIMITS[0], maximum=POISSON_RATIO_LIMITS[1]),
    )
    def poisson_ratio(self, params):
        return params.get("poisson_ratio", defaults.POISSON_RATIO)

    size_knob = "modes"
    size_quantity = "mode_count"
    # a R: below 10 the wall reaches the upper half of the rim, which the rim integral leaves
    # out (exp(-a R) at phi = pi/2); 1e5 (200 times the paper's) needs ~1e4 quadrature points.
    wall_decay_limits = (10.0, 1e5)
    # benchmarks/run_cost.py: 40 to 2000 modes, yoshida4 (the mode tables built or cached apart)
    run_cost = RunCost(step_seconds=4.5e-5, work_seconds=2.0e-7, memory_base=82e6, memory_per_work=12e3)

    def validate(self, scene):
        """The contact window needs the 2D Hertz estimate of the compression, which holds up to
        v = 0.319 c at sigma = 1/3 (0.323 c at 0.289); an explicit quadrature spacing must keep
        the rim arrays in memory."""
        limit = _velocity_limit(scene.poisson_ratio)
        if scene.normal_velocity >= limit:
            raise SceneError(f"impact_velocity (model B){' times cos(angle)' if scene.angle else ''} must be below "
                             f"{limit:.3f} c, where the 2D Hertz estimate of its contact window ends (a compression "
                             f"of R/2), got {scene.normal_velocity!r}")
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
def _velocity_limit(sigma):
    """The fastest impact (c) whose contact window the 2D Hertz estimate gives, at Poisson ratio sigma."""
    from ..hertz import quasistatic_velocity_limit
    from .hamiltonian import disk_mass

    return quasistatic_velocity_limit(disk_mass(), sigma)


MODEL = ModalModel()
