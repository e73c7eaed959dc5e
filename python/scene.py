"""What to simulate: one impact of one disk on the wall, as a frozen dataclass."""

from dataclasses import asdict, dataclass, replace
import math

from . import defaults


class SceneError(ValueError):
    """A scene that cannot be simulated; the message names the bad field."""


MODELS = ("A", "B")
WALL_FORMS = ("table", "lepton")
MIN_RADIUS = 3
MIN_VELOCITY = 1e-6
MODEL_A_ONLY = ("radius", "wall_form", "table_points", "lattice_angle")
MODEL_B_ONLY = ("modes",)


@dataclass(frozen=True)
class Scene:
    """One normal impact.

    model            "A" (LAMMPS lattice disk) or "B" (modal continuum disk)
    impact_velocity  v/c, > 0; the disk moves towards the wall at y = 0
    temperature      T/T0 of the initial internal motion, >= 0
    seed             random seed for the initial internal motion
    radius           model A disk radius, d0 (integer, >= 3)
    modes            model B: 437 or 1189 select the paper's (n, kR <= 30) and (n, kR <= 50)
                     boxes (424 and 1166 modes here, see diskimpact.modal.modes); any other
                     N takes the N lowest-frequency symmetric modes
    dt               time step; None takes the model's paper value
    wall_decay       a (1/d0 for A, 1/R for B); None takes the paper value
    wall_strength_ratio  V0 / a (paper: 1/2)
    wall_form        model A: "table" (fix wall/table) or "lepton" (exact exponential)
    table_points     model A: points of the linear wall table on [0, 1] d0
    lattice_angle    model A: lattice turned by this many degrees (0: a bond along the wall)
    gap_tolerance    start where the wall energy is this fraction of the kinetic energy:
                     per mass point (A, against m v^2/2) or of the whole disk (B, M v^2/2);
                     contact is over once it is back below that level
    energy_drift_bound  a run whose |E - E0|/E0 exceeds this stops with an error
    sample_every     steps between samples of the time series
    max_steps        give up (with an error) if contact has not ended by then
    """

    model: str
    impact_velocity: float
    temperature: float = 0.0
    seed: int = 1
    radius: int = defaults.LATTICE_RADIUS
    modes: int = defaults.MODAL_MODES
    dt: float | None = None
    wall_decay: float | None = None
    wall_strength_ratio: float = defaults.WALL_STRENGTH_RATIO
    wall_form: str = "table"
    table_points: int = defaults.WALL_TABLE_POINTS
    lattice_angle: float = 0.0
    gap_tolerance: float = defaults.GAP_TOLERANCE
    energy_drift_bound: float = defaults.ENERGY_DRIFT_BOUND
    sample_every: int = 20
    max_steps: int = 20_000_000

    def __post_init__(self):
        validate(self)
        if self.dt is None:
            dt = defaults.LATTICE_DT if self.model == "A" else defaults.MODAL_DT
            object.__setattr__(self, "dt", dt)
        if self.wall_decay is None:
            decay = defaults.LATTICE_WALL_DECAY if self.model == "A" else defaults.MODAL_WALL_DECAY
            object.__setattr__(self, "wall_decay", decay)

    @property
    def wall_strength(self):
        """V0, energy per mass point (A) or per unit rim angle (B)."""
        return self.wall_strength_ratio * self.wall_decay

    def with_(self, **changes):
        return replace(self, **changes)

    def to_dict(self):
        """The fields that matter for this scene's model (a rerun needs exactly these)."""
        skip = MODEL_B_ONLY if self.model == "A" else MODEL_A_ONLY
        return {key: value for key, value in asdict(self).items() if key not in skip}


def _require(condition, message):
    if not condition:
        raise SceneError(message)


def validate(scene):
    """Raise SceneError naming the first bad field of `scene`."""
    _require(scene.model in MODELS, f"model must be one of {', '.join(MODELS)}, got {scene.model!r}")
    _require(_is_number(scene.impact_velocity) and scene.impact_velocity > 0,
             f"impact_velocity must be > 0 (units of c), got {scene.impact_velocity!r}")
    _require(scene.impact_velocity >= MIN_VELOCITY,
             f"impact_velocity must be >= {MIN_VELOCITY:g} c (slower contacts are all wall), "
             f"got {scene.impact_velocity!r}")
    _require(scene.impact_velocity < 1,
             f"impact_velocity must be below the sound speed c, got {scene.impact_velocity!r}")
    _require(_is_number(scene.temperature) and scene.temperature >= 0,
             f"temperature must be a finite number >= 0 (units of T0), got {scene.temperature!r}")
    _require(isinstance(scene.seed, int) and 0 < scene.seed < 2**31,
             f"seed must be an integer in 1 .. 2^31-1, got {scene.seed!r}")
    _require(isinstance(scene.radius, int) and scene.radius >= MIN_RADIUS,
             f"radius must be an integer >= {MIN_RADIUS} (d0), got {scene.radius!r}")
    _require(isinstance(scene.modes, int) and scene.modes >= 1,
             f"modes must be a positive integer, got {scene.modes!r}")
    _require(scene.dt is None or (_is_number(scene.dt) and scene.dt > 0),
             f"dt must be a finite number > 0, got {scene.dt!r}")
    _require(scene.wall_decay is None or (_is_number(scene.wall_decay) and scene.wall_decay > 0),
             f"wall_decay must be a finite number > 0, got {scene.wall_decay!r}")
    _require(_is_number(scene.wall_strength_ratio) and scene.wall_strength_ratio > 0,
             f"wall_strength_ratio must be > 0, got {scene.wall_strength_ratio!r}")
    _require(scene.wall_form in WALL_FORMS,
             f"wall_form must be one of {', '.join(WALL_FORMS)}, got {scene.wall_form!r}")
    _require(isinstance(scene.table_points, int) and scene.table_points >= 10,
             f"table_points must be an integer >= 10, got {scene.table_points!r}")
    _require(_is_number(scene.lattice_angle) and -180 <= scene.lattice_angle <= 180,
             f"lattice_angle must be in [-180, 180] degrees, got {scene.lattice_angle!r}")
    _require(_is_number(scene.gap_tolerance) and 0 < scene.gap_tolerance < 1,
             f"gap_tolerance must be in (0, 1), got {scene.gap_tolerance!r}")
    _require(_is_number(scene.energy_drift_bound) and scene.energy_drift_bound > 0,
             f"energy_drift_bound must be > 0, got {scene.energy_drift_bound!r}")
    _require(isinstance(scene.sample_every, int) and scene.sample_every >= 1,
             f"sample_every must be a positive integer, got {scene.sample_every!r}")
    _require(isinstance(scene.max_steps, int) and scene.max_steps >= 1,
             f"max_steps must be a positive integer, got {scene.max_steps!r}")


def _is_number(value):
    """A finite int or float (not a bool, NaN or infinity)."""
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)
