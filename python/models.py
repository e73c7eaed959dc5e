"""The model registry: every model is one object looked up by name (after scipy's solve_ivp METHODS).

A model says what it is (name, label), which knobs it has beyond the shared scene fields
(each with a default, a type and a unit), its own time step and wall, how to check a scene,
and how to run one: ``run(scene) -> diskimpact.record.ImpactResult``, with no file I/O.
The CLI, the scene, the workflow and the analysis ask the registry; none of them branches on
a model's name: the analysis compares curves by the model's `role` (ROLES).

Adding a model: write a folder (or module group) with a ``Model`` subclass instance in it and
add one line to BUILTIN below, or call ``register(model)`` (tests do this).
"""

from dataclasses import dataclass
import importlib
import math


class SceneError(ValueError):
    """A scene that cannot be simulated; the message names the bad field."""


# name -> "module:attribute" of the model object; imported on first use, so that asking the
# registry does not load LAMMPS or build mode tables.
BUILTIN = {
    "A": "diskimpact.model_a.lammps_model:MODEL",
    "B": "diskimpact.modal.modal_model:MODEL",
    "L": "diskimpact.linear.linear_model:MODEL",
}

_registered = {}

# What a model is to the analysis, which names its curves and summary keys by it: the discrete
# disk (lattice), the same disk with every spring linearised (linearised: lattice minus linearised
# is the springs' nonlinearity), the elastic continuum (continuum: linearised minus continuum is
# the discreteness). A model with another role still gets its tables; only the comparisons that
# need these three look for them.
ROLES = ("lattice", "linearised", "continuum")


@dataclass(frozen=True)
class RunCost:
    """What a step costs on one core: a run of S steps with W = Model.run_work(scene) units of
    work a step takes about S (step_seconds + W work_seconds) seconds and memory_base + W
    memory_per_work bytes (as benchmarks/run_cost.py measured them, results/bench/run_cost.json)."""

    step_seconds: float = 0.0
    work_seconds: float = 0.0
    memory_base: float = 100e6
    memory_per_work: float = 0.0


@dataclass(frozen=True)
class Knob:
    """One model-specific setting: name, default, unit, help; type int, float or str.

    minimum / maximum bound numbers (inclusive), choices bound strings, optional lets None
    stand for "the model's own rule" (the help says which).
    """

    name: str
    default: object
    unit: str
    help: str
    type: type = float
    minimum: float | None = None
    maximum: float | None = None
    choices: tuple = ()
    optional: bool = False

    @property
    def option(self):
        """The command-line flag: radius -> --radius."""
        return "--" + self.name.replace("_", "-")

    def check(self, value, model):
        """Return `value` if it is a valid setting of this knob, else raise SceneError."""
        where = f"{self.name} (model {model})"
        if value is None and self.optional:
            return None
        if self.type is str:
            if not isinstance(value, str) or (self.choices and value not in self.choices):
                raise SceneError(f"{where} must be one of {', '.join(self.choices)}, got {value!r}")
            return value
        if self.type is int and not (isinstance(value, int) and not isinstance(value, bool)):
            raise SceneError(f"{where} must be an integer, got {value!r}")
        if not is_number(value):
            raise SceneError(f"{where} must be a finite number, got {value!r}")
        if (self.minimum is not None and value < self.minimum) or (
                self.maximum is not None and value > self.maximum):
            raise SceneError(f"{where} must be in [{self.minimum}, {self.maximum}] {self.unit}, got {value!r}")
        return float(value) if self.type is float else value


class Model:
    """The interface every model fills in; subclass it and set the class attributes.

    name, label         "A", "model A" (tables and figure legends use label)
    role                what the analysis compares it as (ROLES, or a name of its own)
    description         one line for `diskimpact models`
    length_unit, time_unit  units of the model's own lengths and times ("d0", "R", ...)
    default_dt, default_wall_decay  the paper's settings, in time_unit and 1/length_unit
    knobs               tuple of Knob, the model's settings beyond the shared scene fields
    size_knob           the knob that sets the resolution (radius, modes) or None
    size_quantity       what that knob measures, for summary keys ("mode_count")
    inputs              files (relative to the project root) whose edit invalidates its runs
    press_inputs        the same for its static contact law (Model.press), if it has one
    wall_decay_limits   (lowest, highest) wall decay a (1/length_unit) a scene may ask for,
                        or None for any a > 0

    Every model's units have c = 1 (a length unit per time unit), as step_estimate assumes.
    """

    name = ""
    label = ""
    role = ""
    description = ""
    length_unit = "R"
    time_unit = "R / c"
    default_dt = None
    default_wall_decay = None
    knobs = ()
    size_knob = None
    size_quantity = None
    inputs = ()
    press_inputs = ()
    wall_decay_limits = None

    def knob(self, name):
        for knob in self.knobs:
            if knob.name == name:
                return knob
        raise KeyError(name)

    def validate(self, scene):
        """Checks beyond each knob's own range; raise SceneError. Default: none."""

    def run(self, scene, verbose=False):
        """Run one impact of `scene`; return an ImpactResult. No file I/O."""
        raise NotImplementedError

    def step_estimate(self, scene):
        """Time steps a run of `scene` takes at least, about (the command line refuses a scene
        whose estimate exceeds its max_steps, see scene.check_step_budget).

        The way down to where the wall's energy, eps m v^2 / 2 at the start, has risen to the
        kinetic energy (ln(1/eps) / a), and back up, both at v; plus half the 2D Hertz contact
        time, (pi R / 2 c) sqrt(ln(4 c / v)). The way at v and half the contact time make it an
        underestimate: on 2205 recorded runs of models A, B and L it stays below the steps taken
        (up to 0.95 of them, model B at v = 0.001 c). Lengths in length_unit, c = 1.
        """
        v = scene.normal_velocity   # the speed towards the wall
        way = 2.0 * math.log(1.0 / scene.gap_tolerance) / (scene.wall_decay * v)
        contact = 0.5 * math.pi * self.disk_radius(scene.to_dict()) * math.sqrt(math.log(4.0 / v))
        return (way + contact) / scene.dt

    # What a run costs (RunCost), for the command line's budget (diskimpact.budget). Default:
    # nothing but 100 MB.
    run_cost = None

    def cost(self, scene):
        """The RunCost of a run of `scene` (a model whose cost depends on a knob overrides this)."""
        return self.run_cost or RunCost()

    def run_work(self, scene):
        """(count, unit) of the work of one time step of `scene`, from the scene alone (points
        for a lattice, modes for a modal model). Default: (1, 'steps')."""
        return 1, "steps"

    def memory_bytes(self, scene):
        """The memory of the model's own arrays in a run of `scene`: by default its cost's
        memory_base + memory_per_work times run_work's count."""
        cost = self.cost(scene)
        return cost.memory_base + self.run_work(scene)[0] * cost.memory_per_work

    def trajectory_sites(self, scene):
        """Sites in each frame of a trajectory of `scene` (its dump's size). Default: run_work's count."""
        return self.run_work(scene)[0]

    def param_units(self):
        """Units of the scene fields whose unit depends on the model, and of every knob."""
        return {"dt": self.time_unit, "wall_decay": f"1 / {self.length_unit}",
                "wall_strength": self.wall_strength_unit(), **{k.name: k.unit for k in self.knobs}}

    def wall_strength_unit(self):
        return "energy per wall point"

    def disk_radius(self, params):
        """The disk radius R in the model's length unit (1 where lengths are in R)."""
        return 1.0

    def poisson_ratio(self, params):
        """The Poisson ratio of the disk `params` describe (the static law's and Hertz's sigma).
        Default: the triangular lattice's 1/3."""
        from .defaults import POISSON_RATIO

        return POISSON_RATIO

    def curve_label(self, params):
        """Short name of a curve in tables and summaries: 'B 437', then every knob (and dt, wall
        decay) that differs from its default: 'B 437 dt=0.00125 wall_decay=2000'."""
        size = "" if self.size_knob is None else f" {params[self.size_knob]}"
        return self.name + size + self._non_default(params)

    def paper_settings(self):
        """The model's own settings when a scene sets none: its time step, wall decay and
        every knob's default."""
        return {"dt": self.default_dt, "wall_decay": self.default_wall_decay,
                **{k.name: k.default for k in self.knobs}}

    def _non_default(self, params):
        """' name=value' for each setting of `params` away from the model's default."""
        defaults_ = {name: value for name, value in self.paper_settings().items() if name != self.size_knob}
        return "".join(f" {name}={params[name]:g}" if isinstance(params[name], float) else f" {name}={params[name]}"
                       for name, default in defaults_.items() if name in params and params[name] != default)

    def calibration_covers(self, name, calibrated, value):
        """Whether a calibration made with setting `name` = `calibrated` holds for `value`.
        Default: only the same value (numbers equal to 1e-12)."""
        if is_number(calibrated) and is_number(value):
            return abs(calibrated - value) <= 1e-12 * max(abs(calibrated), abs(value), 1e-300)
        return calibrated == value

    def calibration_distance(self, calibrated, params):
        """How far a covering calibration (its base params) lies from a scene's params: of
        several bases that cover a scene, --tolerance uses the nearest. Default: 0."""
        return 0.0

    def convergence_order(self, settings):
        """The order p of the integrator `settings` (a scene's knobs and dt, or part of them)
        select: its error shrinks as dt^p. Default: None (unknown)."""
        return None

    def work(self, record):
        """(count, unit) of the work per time step of a run: steps x count is its cost in the
        calibration (points for a lattice, modes for a modal model). Default: (1, 'steps')."""
        return 1, "steps"

    def press(self, settings, loads):
        """The static contact law: the disk pressed quasi-statically onto the wall by each load
        F/(Y R) of `loads`. settings: the model's knobs and wall_decay. An iterator of one dict per
        load, in order, with the compression h/R, the model's settings and its own measures
        (diskimpact.static_law names the columns). A model without one leaves this alone."""
        raise NotImplementedError(f"model {self.name} has no static contact law")

    def press_provenance(self):
        """What the static law's provenance records of this model's own rule (a deck's checksum...)."""
        return {}

    def prepared_files(self, settings, folder):
        """The files `prepare` writes into `folder` for a model run by a deck of its own."""
        raise NotImplementedError(f"model {self.name} has no deck")

    def prepare(self, settings, folder):
        """Write the files the model's deck reads for `settings` (its knobs and wall_decay) into
        `folder`; return the lines that say what was written and how to run the deck."""
        raise NotImplementedError(f"model {self.name} has no deck")

    @property
    def prepares(self):
        """Whether this model has a deck that `diskimpact prepare` writes files for."""
        return type(self).prepare is not Model.prepare

    @property
    def presses(self):
        """Whether this model has a static contact law (overrides press)."""
        return type(self).press is not Model.press

    def plastic(self, results):
        """Whether a run's own results show plastic deformation; None for a model that cannot
        deform plastically (a continuum of linear elasticity). Default: None."""
        return None

    def legend_label(self, params):
        """Name of a curve in figure legends: 'model A, R = 20 d0'."""
        if self.size_knob is None:
            return self.label
        knob = self.knob(self.size_knob)
        return f"{self.label}, {knob.name} = {params[knob.name]} {knob.unit}"


# Names a knob may not take: the shared scene fields, the workflow's entry keys, Scene attributes.
RESERVED = {"model", "velocity", "impact_velocity", "angle", "normal_velocity", "tangential_velocity", "temperature", "seed", "dt", "wall_decay",
            "wall_strength", "wall_strength_ratio", "gap_tolerance", "energy_drift_bound",
            "sample_every", "max_steps", "knobs", "spec", "with_", "to_dict", "vary", "thermal",
            "tag", "out", "seeds", "verbose", "none"}


def register(model):
    """Add `model` (a Model) to the registry under model.name; returns it.

    Refuses a knob whose name is a shared field or flag, or which another model has with
    another type: the command line offers every model's knobs as flags.
    """
    if not isinstance(model, Model) or not model.name or not model.name.isidentifier():
        raise TypeError(f"register needs a Model whose name is an identifier, got {model!r}")
    if not model.role.isidentifier():
        raise TypeError(f"model {model.name}: its role must be an identifier (one of {', '.join(ROLES)}, or its own)")
    others = {k.name: k for m in _registered.values() if m.name != model.name for k in m.knobs}
    for knob in model.knobs:
        if knob.name in RESERVED or not knob.name.isidentifier():
            raise TypeError(f"model {model.name}: knob name {knob.name!r} is reserved or not an identifier")
        if knob.name in others and others[knob.name].type is not knob.type:
            raise TypeError(f"model {model.name}: knob {knob.name} has type {knob.type.__name__}, "
                            f"another model's has {others[knob.name].type.__name__}")
    _registered[model.name] = model
    return model


def unregister(name):
    """Remove a model registered with `register` (the built-in ones stay)."""
    _registered.pop(name, None)


def names():
    """Every registered model name, built-in first."""
    return list(BUILTIN) + [name for name in _registered if name not in BUILTIN]


def get(name):
    """The model called `name`; SceneError naming the registered ones if there is none."""
    if name in _registered:
        return _registered[name]
    if name in BUILTIN:
        module, attribute = BUILTIN[name].split(":")
        return register(getattr(importlib.import_module(module), attribute))
    raise SceneError(f"model must be one of {', '.join(names())}, got {name!r}")


def all_models():
    return [get(name) for name in names()]


def all_knobs():
    """{knob name: Knob} over every model (register made sure a shared name has one type)."""
    knobs = {}
    for model in all_models():
        for knob in model.knobs:
            knobs.setdefault(knob.name, knob)
    return knobs


def is_number(value):
    """A finite int or float (not a bool, NaN or infinity)."""
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)
