"""The `diskimpact` command line.

    diskimpact models                            # the registered models, their knobs and units
    diskimpact impact --model A --radius 20 --velocity 0.1 [--temperature T] [--seed S]
                      [--dt DT | --tolerance TOL] [--tag KEY=VALUE] [--out FILE] [--trajectory EVERY]
    diskimpact sweep --model A --velocity 0.1 --temperature 0.03 --seeds 1-10 \
                     --out 'runs/v0.1_s{seed}.json'   # several samples in one process
    diskimpact impact --scene job.json           # the whole job as JSON (diskimpact.job; - reads stdin)
    diskimpact press --model L --radius 40 --loads 1e-4 1e-2 9 --out L_R40.csv   # the static contact law
    diskimpact prepare --radius 40 --dir DIR     # data file and wall table for the deck
    diskimpact movie RECORD --out impact.gif [--color strain|shear|speed] [--fps N]
                     [--max-frames N] [--dpi N]   # a run's --trajectory drawn as a GIF (or MP4)

`impact` prints one JSON record and, with --out, writes it there with the time series
beside it. Bad input gets one message on stderr, exit status 2, and nothing written.
"""

import argparse
import gc
import json
import math
from pathlib import Path
import sys

from . import budget, models, movie, paths
from .errors import ContactNotOverError, InstabilityError, ModelError, ValidityError
from .job import MAX_SEEDS, job_scene, read_job
from .output_files import unwritable
from .runner import run_impact
from .record import output_paths
from .scene import MAX_TEMPERATURE, MIN_VELOCITY, SHARED_FIELDS, Scene, SceneError, check_step_budget
from .trajectory import check_every

# The flags a --scene job (diskimpact.job) replaces.
SCENE_FLAGS = ("model", "velocity", "angle", "temperature", "seed", "dt", "wall_decay", "tolerance", "calibration", "tag",
               "trajectory")
LONG_RUN_SECONDS = 60  # a command expected to run longer says so first
EXIT_BAD_INPUT = 2
EXIT_RUN_FAILED = 1


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        raise SceneError(message)


def build_parser():
    parser = _Parser(prog="diskimpact", description="A 2D elastic disk hits a wall: measure its COR.")
    commands = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    commands.add_parser("models", help="list the registered models with their knobs, defaults and units")

    impact = commands.add_parser("impact", help="run one impact and print its JSON record")
    _add_scene_arguments(impact)
    impact.add_argument("--seed", type=int, default=None, help="seed of the internal motion (default 1)")
    impact.add_argument("--out", type=Path, default=None,
                        help="write the record here (FILE.json); series and final state go beside it")
    impact.add_argument("--force", action="store_true",
                        help="write over a record (and its side files) that exists already")

    sweep = commands.add_parser("sweep", help="run several seeds of one scene in one process")
    _add_scene_arguments(sweep)
    sweep.add_argument("--seeds", type=_seed_list, default=None,
                       help=f"e.g. 1-10 or 1,4,7: distinct seeds in 1 .. 2^31-1, at most {MAX_SEEDS}")
    sweep.add_argument("--out", required=True,
                       help="record path with {seed} in it, e.g. runs/v0.1_s{seed}.json")
    sweep.add_argument("--force", action="store_true",
                       help="write over records (and their side files) that exist already")

    press = commands.add_parser("press", help="the static contact law: h(F) of the disk pressed onto the wall")
    press.add_argument("--model", required=True, help="a model with a static contact law: "
                       + ", ".join(m.name for m in models.all_models() if m.presses))
    press.add_argument("--wall-decay", type=float, default=None,
                       help="wall decay rate a in 1/(model length unit) (default: the paper's)")
    press.add_argument("--loads", type=float, nargs=3, metavar=("FIRST", "LAST", "COUNT"), default=(1e-4, 1e-2, 9),
                       help="F/(Y R), log-spaced (default 1e-4 1e-2 9)")
    press.add_argument("--out", type=Path, required=True, help="CSV to write (a .json with its provenance beside it)")
    _add_knob_arguments(press)

    decks = [m.name for m in models.all_models() if m.prepares]
    prepare = commands.add_parser("prepare", help="write the files a model's LAMMPS deck reads, to run it with plain lmp")
    prepare.add_argument("--model", default=decks[0], help=f"a model with a deck: {', '.join(decks)} (default {decks[0]})")
    prepare.add_argument("--wall-decay", type=float, default=None,
                         help="wall decay rate a in 1/(model length unit) (default: the paper's)")
    prepare.add_argument("--dir", type=Path, required=True, help="folder to write into")
    _add_knob_arguments(prepare)

    _add_movie_arguments(commands.add_parser(
        "movie", help="draw a record's trajectory (an impact run with --trajectory) as a GIF or MP4"))
    return parser


def _add_movie_arguments(parser):
    parser.add_argument("record", type=Path, help="a record (FILE.json) whose run wrote FILE.dump")
    parser.add_argument("--out", type=Path, required=True, help="the movie: FILE.gif, or FILE.mp4 with ffmpeg")
    parser.add_argument("--color", default="strain", choices=tuple(movie.COLOURINGS),
                        help="colour the triangles by area change det F - 1 (strain, default), shear "
                             "strain (shear) or site speed over the impact velocity (speed)")
    parser.add_argument("--fps", type=int, default=movie.DEFAULT_FPS,
                        help=f"frames per second (default {movie.DEFAULT_FPS})")
    parser.add_argument("--max-frames", type=int, default=movie.DEFAULT_MAX_FRAMES,
                        help=f"draw at most this many of the dump's frames, evenly spread, first and last "
                             f"kept (default {movie.DEFAULT_MAX_FRAMES})")
    parser.add_argument("--dpi", type=int, default=movie.DEFAULT_DPI,
                        help=f"pixels per inch of the {movie.FIGURE_INCHES[0]:g} x {movie.FIGURE_INCHES[1]:g} "
                             f"inch frame (default {movie.DEFAULT_DPI})")


def _add_scene_arguments(parser):
    parser.add_argument("--scene", default=None, metavar="FILE",
                        help="the whole job as JSON instead of the flags below (- reads stdin): "
                             '{"scene": Scene.to_dict(), "tolerance": what --tolerance chose or null, "tags": {...}, '
                             '"seeds": [...] (sweep), "trajectory": EVERY or null}; the workflow writes it')
    parser.add_argument("--model", default=None, help=f"one of {', '.join(models.names())} "
                                                      "(`diskimpact models` lists them)")
    parser.add_argument("--velocity", type=float, default=None, help="impact speed |v|/c (> 0); with --angle its "
                        "normal part is |v| cos(angle)")
    parser.add_argument("--angle", type=float, default=None, metavar="PSI",
                        help="incidence angle from the wall normal, degrees, in [0, 90) (default 0: head-on)")
    parser.add_argument("--temperature", type=float, default=None, help="T/T0 (default 0)")
    parser.add_argument("--dt", type=float, default=None,
                        help="time step in the model's time unit (default: the model's paper value)")
    parser.add_argument("--wall-decay", type=float, default=None,
                        help="wall decay rate a in 1/(model length unit) (default: the paper's)")
    parser.add_argument("--tolerance", default=None, metavar="[MEASURE=]ERROR",
                        help="choose the cheapest calibrated settings (time step, integrator) whose "
                             "predicted error stays under ERROR: the COR's absolute error, or "
                             "contact_time=ERROR / max_force=ERROR (relative); outside the "
                             "calibrated range the paper's settings, said on stderr")
    parser.add_argument("--calibration", type=Path, default=None, metavar="FILE",
                        help="the calibration table --tolerance reads (default: "
                             f"{paths.CALIBRATION_TABLE}, made by `snakemake calibrate`)")
    parser.add_argument("--tag", action="append", default=[], type=_tag, metavar="KEY=VALUE",
                        help="label kept in the record (the workflow: study, knob, value)")
    parser.add_argument("--verbose", action="store_true", help="show the run's progress on stderr")
    parser.add_argument("--trajectory", type=int, default=None, metavar="EVERY",
                        help="write every site every EVERY steps (a multiple of 20) and at the end to "
                             "FILE.dump beside the record: a LAMMPS dump that OVITO opens and MDAnalysis "
                             "reads (off by default)")
    budget_ = parser.add_argument_group("cost budget (a command whose runs would exceed one is refused before "
                                        "they start; the estimates are low ones)")
    budget_.add_argument("--max-hours", type=float, default=budget.MAX_HOURS, metavar="H",
                         help=f"time of the command's runs on one core (default {budget.MAX_HOURS:g})")
    budget_.add_argument("--max-memory", type=float, default=budget.MAX_MEMORY_GB, metavar="GB",
                         help=f"memory of its largest run (default {budget.MAX_MEMORY_GB:g})")
    budget_.add_argument("--max-dump", type=float, default=budget.MAX_DUMP_GB, metavar="GB",
                         help=f"size of its trajectory dumps (default {budget.MAX_DUMP_GB:g})")
    _add_knob_arguments(parser)


def _add_knob_arguments(parser):
    knobs = parser.add_argument_group("model knobs (only those of the chosen model are accepted)")
    for knob in models.all_knobs().values():
        kind = knob.type
        knobs.add_argument(knob.option, dest=f"knob_{knob.name}", default=None,
                           type=(lambda text, kind=kind: _optional(text, kind)) if knob.optional else kind,
                           help=f"{knob.help} ({knob.unit or 'no unit'})")


def _optional(text, kind):
    return None if text.lower() == "none" else kind(text)


def _tag(text):
    """KEY=VALUE; a VALUE that reads as JSON (25, 0.1, true, "25") keeps its type."""
    key, sep, value = text.partition("=")
    if not sep or not key:
        raise argparse.ArgumentTypeError(f"a tag looks like KEY=VALUE, got {text!r}")
    try:
        parsed = json.loads(value)
    except ValueError:
        return key, value
    if isinstance(parsed, (dict, list)) or (isinstance(parsed, float) and not math.isfinite(parsed)):
        return key, value
    return key, parsed


def _seed_list(text):
    """1-10 or 1,4,7 (or both, 1-3,7) as a list of distinct seeds, at most MAX_SEEDS of them;
    the ranges are counted before any is spelt out."""
    try:
        ranges = []
        for part in text.split(","):
            first, _, last = part.partition("-")
            ranges.append(range(int(first), int(last or first) + 1))
    except ValueError:
        raise argparse.ArgumentTypeError(f"seeds must look like 1-10 or 1,4,7, got {_shown(text)}") from None
    count = sum(len(r) for r in ranges)
    if count > MAX_SEEDS:
        raise argparse.ArgumentTypeError(f"a sweep runs at most {MAX_SEEDS} seeds, got {count} ({_shown(text)})")
    seeds = [seed for r in ranges for seed in r]
    if not seeds or len(set(seeds)) != len(seeds) or any(not r for r in ranges):
        raise argparse.ArgumentTypeError(f"seeds must be distinct and non-empty ranges, got {_shown(text)}")
    return seeds


def _shown(text, limit=60):
    """repr of a command-line value, cut to one short line."""
    shown = repr(text)
    return shown if len(shown) <= limit else shown[:limit - 3] + "..."


def _scene(args, seed):
    """(Scene, the tolerance's choice as a record keeps it, or None): the scene the arguments
    (or the --scene file) describe, with the settings --tolerance chose for it."""
    if args.scene is not None:
        scene, choice = job_scene(args.job, seed), args.job["tolerance"]
    else:
        scene, choice = _scene_of_flags(args, seed)
    check_step_budget(scene)
    if args.trajectory is not None:
        check_every(args.trajectory, scene.sample_every, scene.max_steps)
    return scene, choice


def _scene_of_flags(args, seed):
    if args.model is None or args.velocity is None:
        raise SceneError("give --model and --velocity (or the whole job as --scene FILE)")
    knobs = _given_knobs(args)
    scene = Scene(model=args.model, impact_velocity=args.velocity, angle=0.0 if args.angle is None else args.angle,
                  temperature=0.0 if args.temperature is None else args.temperature,
                  seed=seed, dt=args.dt, wall_decay=args.wall_decay, **knobs)
    if args.tolerance is None:
        if args.calibration is not None:
            raise SceneError("--calibration is read by --tolerance only")
        choice = None
    else:
        from . import tolerance

        explicit = set(knobs) | ({"dt"} if args.dt is not None else set())
        scene, chosen = tolerance.apply(scene, args.tolerance, explicit,
                                        args.calibration or tolerance.DEFAULT_TABLE,
                                        warn=seed == getattr(args, "first_seed", seed),
                                        samples=len(args.seeds) if getattr(args, "seeds", None) else 1)
        choice = chosen.to_dict()
    return scene, choice


def main(argv=None):
    args = None
    try:
        args = build_parser().parse_args(argv)
        if args.command == "models":
            print(describe_models())
            return 0
        if args.command == "impact":
            return _impact(args)
        if args.command == "sweep":
            return _sweep(args)
        if args.command == "movie":
            return _movie(args)
        if args.command == "press":
            return _press(args)
        return _prepare(args)
    except SceneError as error:
        print(f"diskimpact: error: {_one_line(error)}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except (InstabilityError, ContactNotOverError, ModelError, ValidityError) as error:
        failed = _what_failed(args)
        print(f"diskimpact: {failed} failed, {'no COR reported' if failed == 'run' else 'nothing written'}: "
              f"{_one_line(error)}", file=sys.stderr)
        return EXIT_RUN_FAILED
    except OSError as error:  # a disk that filled up or went away while the outputs were written
        print(f"diskimpact: {_what_failed(args)} failed, nothing written: {_one_line(error)}", file=sys.stderr)
        return EXIT_RUN_FAILED


def _what_failed(args):
    """'run' for an impact or a sweep (or before the command is known), else the command's name."""
    command = getattr(args, "command", None)
    return "run" if command in ("impact", "sweep", None) else command


def describe_models():
    """The text `diskimpact models` prints: each model with its knobs, defaults, ranges and units,
    then the limits every scene shares."""
    lines = []
    for model in models.all_models():
        lines.append(f"{model.name}: {model.label} - {model.description}")
        lines.append(f"    dt                 default {model.default_dt} {model.time_unit}")
        limits = model.wall_decay_limits
        lines.append(f"    wall_decay         default {model.default_wall_decay} / {model.length_unit}"
                     + (f", in [{limits[0]:g}, {limits[1]:g}]" if limits else ""))
        for knob in model.knobs:
            default = "model's rule" if knob.default is None else f"{knob.default}"
            bounds = (f", in [{knob.minimum:g}, {knob.maximum:g}]"
                      if knob.minimum is not None and knob.maximum is not None else "")
            lines.append(f"    {knob.name:<18} default {default} {knob.unit}{bounds}  ({knob.help})")
    lines.append(f"every model: impact velocity in [{MIN_VELOCITY:g}, 1) c, temperature in [0, {MAX_TEMPERATURE:g}] T0; "
                 f"a scene whose run would take more than max_steps ({SHARED_FIELDS['max_steps'][0]:g}) steps "
                 "is refused before it starts, as is one over its cost budget (--max-hours "
                 f"{budget.MAX_HOURS:g} on one core, --max-memory {budget.MAX_MEMORY_GB:g} GB, --max-dump "
                 f"{budget.MAX_DUMP_GB:g} GB by default)")
    return "\n".join(lines)


def _one_line(error):
    return " ".join(str(error).split())


def _read_job(args):
    """Read --scene (a file, or - for stdin) into args.job and take its tags, seeds and trajectory;
    SceneError if a scene flag is given beside it (the file is the whole job)."""
    if args.scene is None:
        return
    given = sorted(f"--{name.removeprefix('knob_').replace('_', '-')}" for name, value in vars(args).items()
                   if (name in SCENE_FLAGS or name.startswith("knob_")) and value is not None and value != [])
    if given:
        raise SceneError(f"--scene holds the whole job: do not give {', '.join(given)} as well")
    try:
        text = sys.stdin.read() if args.scene == "-" else Path(args.scene).read_text()
    except (OSError, UnicodeDecodeError) as error:
        raise SceneError(f"--scene {args.scene}: cannot read it ({_one_line(error)})") from None
    job = read_job(text, f"--scene {args.scene}")
    chosen = job["tolerance"] or {}
    if chosen.get("fallback"):
        print(f"diskimpact: --tolerance {chosen.get('measure')}={chosen.get('tolerance')}: {chosen.get('note')}",
              file=sys.stderr)
    args.job, args.tag, args.trajectory = job, list((job["tags"] or {}).items()), job["trajectory"]
    if job["seeds"] is not None and getattr(args, "seeds", None) is None:
        args.seeds = job["seeds"]


def _impact(args):
    _read_job(args)
    seed = args.job["scene"].get("seed", 1) if args.scene else (1 if args.seed is None else args.seed)
    scene, choice = _scene(args, seed)
    _check_budget(args, [scene])
    out = args.out
    if out is not None:
        if out.suffix != ".json":
            raise SceneError(f"--out must be a file path ending in .json, got {out}")
        _check_writable("--out", output_paths(out, args.trajectory is not None).values())
        _refuse_existing(output_paths(out, args.trajectory is not None).values(), args.force)
    elif args.trajectory is not None:
        raise SceneError("--trajectory writes FILE.dump beside the record: give --out FILE.json")
    record = run_impact(scene, out, tags=dict(args.tag), verbose=args.verbose, tolerance=choice,
                        trajectory=args.trajectory)
    print(record.to_json())
    return 0


def _sweep(args):
    _read_job(args)
    if args.seeds is None:
        raise SceneError("give --seeds (or a --scene job with its seeds)")
    if "{seed}" not in args.out or not args.out.endswith(".json"):
        raise SceneError(f"--out must contain {{seed}} and end in .json, got {args.out!r}")
    args.first_seed = args.seeds[0]
    scenes = [_scene(args, seed) for seed in args.seeds]  # all validated before any run
    _check_budget(args, [scene for scene, _ in scenes])
    outputs = [path for seed in args.seeds
               for path in output_paths(Path(args.out.replace("{seed}", str(seed))), args.trajectory is not None).values()]
    _check_writable("--out", outputs)
    _refuse_existing(outputs, args.force)
    for number, (scene, choice) in enumerate(scenes, 1):
        out = Path(args.out.replace("{seed}", str(scene.seed)))
        record = run_impact(scene, out, tags=dict(args.tag), verbose=args.verbose, tolerance=choice,
                            trajectory=args.trajectory)
        print(json.dumps({"seed": scene.seed, "cor": record.cor, "record": str(out)}))
        print(f"[{number}/{len(scenes)}] seed {scene.seed}: COR {record.cor:.6f} "
              f"({record.wall_seconds:.1f} s)", file=sys.stderr)
    return 0


def _movie(args):
    _check_writable("--out", [args.out])
    summary = movie.render(args.record, args.out, color=args.color, fps=args.fps,
                           max_frames=args.max_frames, dpi=args.dpi)
    print(f"wrote {summary.path}: {summary.frames} frames, {summary.bytes / 1000:.0f} kB, "
          f"{summary.seconds:.1f} s")
    return 0


def _press(args):
    from . import static_law

    model = models.get(args.model)
    if not model.presses:
        raise SceneError(f"model {model.name} has no static contact law (those that have: "
                         f"{', '.join(m.name for m in models.all_models() if m.presses)})")
    settings = _model_settings(args, model)
    try:
        loads = static_law.log_spaced(*args.loads)
    except ValueError as error:
        raise SceneError(f"--{error}") from None
    if args.out.suffix != ".csv":
        raise SceneError(f"--out must be a file path ending in .csv, got {args.out}")
    _check_writable("--out", [args.out, args.out.with_suffix(".json")])

    def progress(row):
        print(f"model {row['model']}: F/(YR) = {row['load']:.3g}, h/R = {row['compression']:.5g} "
              f"(Hertz {row['deviation_hertz']:+.1%}, GZ {row['deviation_gerl_zippelius']:+.1%}), "
              f"{row['seconds']:.1f} s", file=sys.stderr)

    rows = static_law.measure(model, settings, loads, progress=progress)
    static_law.write_law(args.out, model, settings, loads, rows)
    return 0


def _given_knobs(args):
    """{knob: value} of the knob flags given."""
    return {name[len("knob_"):]: value for name, value in vars(args).items()
            if name.startswith("knob_") and value is not None}


def _model_settings(args, model):
    """The knobs of `model` (defaults where not given) and its wall_decay, from the flags, as
    Scene checks them (a knob of another model, a bad value or wall is refused there); the
    impact velocity only completes the scene and is not used."""
    scene = Scene(model=model.name, impact_velocity=0.1, wall_decay=args.wall_decay, **_given_knobs(args))
    return dict(scene.knobs) | {"wall_decay": scene.wall_decay}


def _prepare(args):
    model = models.get(args.model)
    if not model.prepares:
        raise SceneError(f"model {model.name} has no LAMMPS deck to prepare files for")
    settings = _model_settings(args, model)
    _check_writable("--dir", model.prepared_files(settings, args.dir))
    args.dir.mkdir(parents=True, exist_ok=True)
    for line in model.prepare(settings, args.dir):
        print(line)
    return 0


def _check_budget(args, scenes):
    """SceneError unless the runs of `scenes` fit the budget the flags set (diskimpact.budget)."""
    limits = budget.Limits(hours=args.max_hours, memory_gb=args.max_memory, dump_gb=args.max_dump)
    budget.check_limits(limits)
    seconds = sum(estimate.seconds for estimate in budget.check_budget(scenes, limits, args.trajectory))
    if seconds > LONG_RUN_SECONDS:
        print(f"diskimpact: the run{'s' if len(scenes) > 1 else ''} will take at least {seconds / 60:.2g} min "
              "on one core (--verbose shows the progress)", file=sys.stderr)


def _refuse_existing(paths, force):
    """SceneError naming the first of `paths` that exists, unless `force`: a run never replaces a
    record, or a file beside one, without being asked to."""
    existing = [path for path in paths if Path(path).exists()]
    if existing and not force:
        raise SceneError(f"--out {existing[0]} exists already ({len(existing)} output file(s) in the way): "
                         "pass --force to write over it, or choose another --out")


def _check_writable(option, paths):
    """Raise SceneError (naming the path) unless each of `paths` can be written
    (output_files.unwritable): a run that cannot write its outputs fails before it starts, not
    after it ran (each folder asked once: a sweep has four outputs a seed)."""
    writable = set()
    for path in paths:
        reason = unwritable(path, writable)
        if reason is not None:
            raise SceneError(f"{option} {path}: {reason}")


def command_line():
    """The `diskimpact` command (and python -m diskimpact.cli): main, then the end of its process
    without Python's last collections over every object it made (gc.freeze). By then each output
    is written and closed and no object holds a resource that needs them; they cost 35 to 45 ms,
    a tenth of an impact at a calibrated step."""
    status = main()
    gc.freeze()
    return status


if __name__ == "__main__":
    sys.exit(command_line())
