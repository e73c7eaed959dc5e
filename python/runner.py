"""Run one scene with its registered model and turn the result into a record: the same call for every model."""

from pathlib import Path
import time

from .record import build_record, staged_trajectory, write_outputs
from .trajectory import TrajectoryError, TrajectoryRequest, check_every


def run_impact(scene, out=None, tags=None, verbose=False, tolerance=None, trajectory=None):
    """Run `scene`; return its ImpactRecord, written to `out` (FILE.json, with FILE.npz and
    FILE.final.data beside it) when out is given. tags: study labels kept in the record;
    tolerance: what --tolerance chose for the scene's settings (Choice.to_dict), kept in the record;
    trajectory: steps between the frames of a dump written beside the record (FILE.dump, see
    diskimpact.trajectory), None for none (the model then runs exactly as without it).

    Raises InstabilityError if the run went unstable, ContactNotOverError if its step budget
    ran out; nothing is written then.
    """
    model = scene.spec
    if trajectory is None:
        started = time.perf_counter()
        result = model.run(scene, verbose=verbose)
        record = build_record(scene, result, time.perf_counter() - started, tags, tolerance)
        if out is not None:
            write_outputs(record, result, Path(out))
        return record
    if out is None:
        raise TrajectoryError("--trajectory writes its dump beside the record: give --out FILE.json")
    check_every(trajectory, scene.sample_every, scene.max_steps)
    dump = staged_trajectory(Path(out))
    try:
        started = time.perf_counter()
        result = model.run(scene, verbose=verbose, trajectory=TrajectoryRequest(trajectory, dump))
        elapsed = time.perf_counter() - started
        sites = result.trajectory
        result.settings = result.settings | {"trajectory_every": trajectory, "trajectory_frames": sites.frames,
                                             "trajectory_sites": sites.kind}
        result.units = result.units | {"trajectory_every": "steps", "trajectory_frames": "frames"}
        record = build_record(scene, result, elapsed, tags, tolerance)
        write_outputs(record, result, Path(out), trajectory=dump)
    finally:
        dump.unlink(missing_ok=True)
    return record
