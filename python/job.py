"""A job: one impact, or one group of samples that differ only in their seed, as the JSON object
the scene sheet writes (Row.job) and `diskimpact impact|sweep --scene FILE` reads.

    {"scene": Scene.to_dict(), "tolerance": what --tolerance chose (Choice.to_dict) or null,
     "tags": {...}, "seeds": [1, 2, ...] or null, "trajectory": steps between frames or null}

The scene carries the settings --tolerance chose, chosen once at the sheet; the job checks it
once, in Scene, and keeps what was chosen in the record.
"""

import json

from .models import SceneError
from .scene import Scene

KEYS = ("scene", "tolerance", "tags", "seeds", "trajectory")
MAX_SEEDS = 10_000  # seeds one sweep runs (the paper's sweeps take 10 a state)


def make_job(scene, tolerance=None, tags=None, seeds=None, trajectory=None):
    """The job of `scene` (a Scene; for a group, its first sample)."""
    return {"scene": scene.to_dict(), "tolerance": tolerance, "tags": dict(tags or {}),
            "seeds": None if seeds is None else list(seeds), "trajectory": trajectory}


def read_job(text, where):
    """The job in the JSON `text` (read from `where`, for messages), every key present;
    SceneError naming what is wrong. Its scene is checked by job_scene."""
    try:
        job = json.loads(text)
    except ValueError as error:
        raise SceneError(f"{where}: not a JSON job ({' '.join(str(error).split())})") from None
    if not isinstance(job, dict) or not isinstance(job.get("scene"), dict):
        raise SceneError(f'{where}: a job is a JSON object with a "scene" object')
    unknown = sorted(set(job) - set(KEYS))
    if unknown:
        raise SceneError(f"{where}: unknown key {unknown[0]!r} (a job has {', '.join(KEYS)})")
    job = {key: job.get(key) for key in KEYS}
    for key in ("tolerance", "tags"):
        if job[key] is not None and not isinstance(job[key], dict):
            raise SceneError(f"{where}: {key} must be an object or null")
    seeds = job["seeds"]
    if seeds is not None and not (isinstance(seeds, list) and seeds and all(type(s) is int for s in seeds)
                                  and len(set(seeds)) == len(seeds) <= MAX_SEEDS):
        raise SceneError(f"{where}: seeds must be a list of at most {MAX_SEEDS} distinct integers")
    if job["trajectory"] is not None and type(job["trajectory"]) is not int:
        raise SceneError(f"{where}: trajectory must be an integer (steps between frames) or null")
    return job


def job_scene(job, seed=None):
    """The Scene a job runs (with `seed`, one sample of a group); SceneError if it is no valid scene."""
    try:
        scene = Scene(**job["scene"])
    except TypeError as error:   # a missing model or impact_velocity
        raise SceneError(f"the job's scene: {error}") from None
    return scene if seed is None else scene.with_(seed=seed)
