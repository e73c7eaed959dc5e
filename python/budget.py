"""The cost budget a command holds its runs to before the first starts, beside the step budget
(scene.max_steps): their time on one core, their memory and the size of a trajectory's dump,
each estimated from the scenes alone, and refused with the estimate and the flag that allows it.

The time is a low estimate: the model's step_estimate (below the steps a run takes, 0.5 to 0.95
of them) times the cost of a step benchmarks/run_cost.py fitted on this machine (Model.cost, a
RunCost). So a scene it refuses would have taken longer still, unless a core is more than
twice as fast as ours. The memory counts the model's own arrays and
the series it samples; the dump, its frames times its sites times DUMP_BYTES_PER_SITE.
"""

from dataclasses import dataclass
import math

from .models import SceneError
from .record.types import SERIES_KEYS

MAX_HOURS = 1.0       # --max-hours: the runs of one command, on one core
MAX_MEMORY_GB = 4.0   # --max-memory: the largest run's
MAX_DUMP_GB = 0.2     # --max-dump: the dumps of one command's runs (25 times the paper profile's)
# One site of one frame of a dump: 38.6 MB for 414 frames of 1459 sites (results/bench/trajectory_cost.json).
DUMP_BYTES_PER_SITE = 64
# A sample of the series: each key as a Python float while the run samples (24 bytes and a
# list slot), then as an array.
SERIES_BYTES_PER_SAMPLE = 40 * len(SERIES_KEYS)


@dataclass(frozen=True)
class Limits:
    """What a command may spend (the flags --max-hours, --max-memory, --max-dump)."""

    hours: float = MAX_HOURS
    memory_gb: float = MAX_MEMORY_GB
    dump_gb: float = MAX_DUMP_GB


@dataclass(frozen=True)
class Estimate:
    """One run's estimated cost: steps (at least), the work of one step, seconds on one core
    (at least), its peak memory and its dump, in bytes."""

    steps: float
    work: int
    unit: str
    seconds: float
    memory_bytes: float
    dump_bytes: float


def estimate(scene, trajectory=None):
    """The Estimate of one run of `scene`; trajectory: steps between the dump's frames, or None."""
    spec = scene.spec
    steps = min(spec.step_estimate(scene), scene.max_steps)
    work, unit = spec.run_work(scene)
    cost = spec.cost(scene)
    samples = steps / scene.sample_every
    dump = 0.0 if trajectory is None else (steps / trajectory + 1) * spec.trajectory_sites(scene) * DUMP_BYTES_PER_SITE
    return Estimate(steps=steps, work=work, unit=unit, seconds=steps * (cost.step_seconds + work * cost.work_seconds),
                    memory_bytes=spec.memory_bytes(scene) + samples * SERIES_BYTES_PER_SAMPLE,
                    dump_bytes=dump)


def check_budget(scenes, limits=Limits(), trajectory=None):
    """Raise SceneError unless the runs of `scenes` (one command's: an impact, or a sweep's
    samples, run one after the other) fit `limits`: their time together, the largest one's
    memory, their dumps together."""
    estimates = [estimate(scene, trajectory) for scene in scenes]
    first, runs = estimates[0], len(estimates)
    scene = scenes[0]
    what = (f"model {scene.model} ({scene.spec.curve_label(scene.to_dict())}), v = {scene.impact_velocity!r} c"
            + (f", {runs} runs" if runs > 1 else ""))
    cost = f"{first.steps:.3g} steps x {first.work} {first.unit}" + (f" x {runs} runs" if runs > 1 else "")
    seconds = sum(e.seconds for e in estimates)
    if not seconds <= limits.hours * 3600:
        raise SceneError(f"{what}: would take at least {_duration(seconds)} on one core ({cost}), more than "
                         f"the budget of {limits.hours:g} h: --max-hours {_above(seconds / 3600)} allows it")
    memory = max(e.memory_bytes for e in estimates)
    if not memory <= limits.memory_gb * 1e9:
        raise SceneError(f"{what}: would need about {memory / 1e9:.3g} GB of memory ({first.work} {first.unit}), more than the "
                         f"budget of {limits.memory_gb:g} GB: --max-memory {_above(memory / 1e9)} allows it")
    dump = sum(e.dump_bytes for e in estimates)
    if not dump <= limits.dump_gb * 1e9:
        frames = first.steps / trajectory + 1
        raise SceneError(f"{what}: --trajectory {trajectory} would write a dump of at least {dump / 1e9:.3g} GB "
                         f"({frames:.3g} frames of {scene.spec.trajectory_sites(scene)} sites"
                         + (f" x {runs} runs" if runs > 1 else "") + f"), more than the budget of "
                         f"{limits.dump_gb:g} GB: a larger EVERY, or --max-dump {_above(dump / 1e9)}")
    return estimates


def check_limits(limits):
    """SceneError unless each limit is a finite number > 0."""
    for flag, value in (("--max-hours", limits.hours), ("--max-memory", limits.memory_gb),
                        ("--max-dump", limits.dump_gb)):
        if not (math.isfinite(value) and value > 0):
            raise SceneError(f"{flag} must be a finite number > 0, got {value!r}")


def _duration(seconds):
    if seconds >= 3600:
        return f"{seconds / 3600:.3g} h"
    return f"{seconds / 60:.3g} min" if seconds >= 60 else f"{seconds:.3g} s"


def _above(value):
    """A round number a little above `value`, for the flag that allows it."""
    if not math.isfinite(value):
        return "a larger value"
    magnitude = 10 ** math.floor(math.log10(value))
    return f"{math.ceil(value / magnitude * 1.0001) * magnitude:g}"
