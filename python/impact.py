"""Run one scene with its registered model and turn the result into a record: the same call for every model."""

from pathlib import Path
import time

from .record import build_record, write_outputs


def run_impact(scene, out=None, tags=None, verbose=False, choice=None):
    """Run `scene`; return its ImpactRecord, written to `out` (FILE.json, with FILE.npz and
    FILE.final.data beside it) when out is given. tags: study labels kept in the record;
    choice: the diskimpact.tolerance.Choice that set the scene's settings, kept in the record.

    Raises InstabilityError if the run went unstable, ContactNotOverError if its step budget
    ran out; nothing is written then.
    """
    model = scene.spec
    started = time.perf_counter()
    result = model.run(scene, verbose=verbose)
    record = build_record(scene, result, time.perf_counter() - started, tags,
                          None if choice is None else choice.to_dict())
    if out is not None:
        write_outputs(record, result, Path(out))
    return record
