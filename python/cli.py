"""The `diskimpact` command line.

    diskimpact impact --model A --radius 20 --velocity 0.1 [--temperature T] [--seed S]
                      [--dt DT] [--out FILE]
    diskimpact sweep --model A --velocity 0.1 --temperature 0.03 --seeds 1-10 \
                     --out 'runs/v0.1_s{seed}.json'   # several samples in one process
    diskimpact prepare --radius 40 --dir DIR     # data file and wall table for the deck

`impact` prints one JSON record and, with --out, writes it there with the time series
beside it. Bad input gets one message on stderr, exit status 2, and nothing written.
"""

import argparse
import json
from pathlib import Path
import sys

from . import defaults
from .errors import ContactNotOverError, InstabilityError
from .scene import Scene, SceneError

EXIT_BAD_INPUT = 2
EXIT_RUN_FAILED = 1


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        raise SceneError(message)


def build_parser():
    parser = _Parser(prog="diskimpact", description="A 2D elastic disk hits a wall: measure its COR.")
    commands = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    impact = commands.add_parser("impact", help="run one impact and print its JSON record")
    _add_scene_arguments(impact)
    impact.add_argument("--seed", type=int, default=1, help="seed of the internal motion (default 1)")
    impact.add_argument("--out", type=Path, default=None,
                        help="write the record here (FILE.json); series and final state go beside it")
    impact.add_argument("--verbose", action="store_true", help="show the run's progress on stderr")

    sweep = commands.add_parser("sweep", help="run several seeds of one scene in one process")
    _add_scene_arguments(sweep)
    sweep.add_argument("--seeds", type=_seed_list, required=True, help="e.g. 1-10 or 1,4,7")
    sweep.add_argument("--out", required=True,
                       help="record path with {seed} in it, e.g. runs/v0.1_s{seed}.json")

    prepare = commands.add_parser("prepare", help="write the model A data file and wall table for the deck")
    prepare.add_argument("--radius", type=int, default=defaults.LATTICE_RADIUS, help="disk radius in d0")
    prepare.add_argument("--wall-decay", type=float, default=defaults.LATTICE_WALL_DECAY, help="a in 1/d0")
    prepare.add_argument("--table-points", type=int, default=defaults.WALL_TABLE_POINTS)
    prepare.add_argument("--dir", type=Path, required=True, help="folder to write into")
    return parser


def _add_scene_arguments(parser):
    parser.add_argument("--model", required=True, help="A (LAMMPS lattice) or B (modal continuum)")
    parser.add_argument("--velocity", type=float, required=True, help="impact velocity v/c (> 0)")
    parser.add_argument("--radius", type=int, default=defaults.LATTICE_RADIUS,
                        help="model A disk radius in d0 (default %(default)s: 1459 points)")
    parser.add_argument("--modes", type=int, default=defaults.MODAL_MODES,
                        help="model B: 437 or 1189 pick the paper's truncations (n, kR <= 30 or 50); "
                             "another N takes the N lowest modes (default %(default)s)")
    parser.add_argument("--temperature", type=float, default=0.0, help="T/T0 (default 0)")
    parser.add_argument("--dt", type=float, default=None,
                        help="time step (default: the paper's, 1.6e-3 sqrt(m/kappa) for A, 5e-3 R/c for B)")
    parser.add_argument("--wall-form", default="table", help="model A wall: table (default) or lepton")
    parser.add_argument("--wall-decay", type=float, default=None,
                        help="wall decay rate a (default: 100/d0 for A, 500/R for B)")
    parser.add_argument("--lattice-angle", type=float, default=0.0,
                        help="model A: turn the lattice by this many degrees (default 0)")


def _seed_list(text):
    try:
        seeds = []
        for part in text.split(","):
            first, _, last = part.partition("-")
            seeds += range(int(first), int(last or first) + 1)
    except ValueError:
        raise argparse.ArgumentTypeError(f"seeds must look like 1-10 or 1,4,7, got {text!r}") from None
    if not seeds or len(set(seeds)) != len(seeds):
        raise argparse.ArgumentTypeError(f"seeds must be distinct and non-empty, got {text!r}")
    return seeds


def _scene(args, seed):
    return Scene(model=args.model, impact_velocity=args.velocity, temperature=args.temperature,
                 seed=seed, radius=args.radius, modes=args.modes, dt=args.dt, wall_form=args.wall_form,
                 wall_decay=args.wall_decay, lattice_angle=args.lattice_angle)


def main(argv=None):
    try:
        args = build_parser().parse_args(argv)
        if args.command == "impact":
            return _impact(args)
        if args.command == "sweep":
            return _sweep(args)
        return _prepare(args)
    except SceneError as error:
        print(f"diskimpact: error: {error}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except (InstabilityError, ContactNotOverError) as error:
        print(f"diskimpact: run failed, no COR reported: {error}", file=sys.stderr)
        return EXIT_RUN_FAILED


def _impact(args):
    scene = _scene(args, args.seed)
    out = args.out
    if out is not None and out.is_dir():
        raise SceneError(f"--out must be a file path, {out} is a folder")
    prefix = out.with_suffix("") if out is not None else None
    record = run_impact(scene, prefix, verbose=args.verbose)
    if out is not None:
        record.write(out)
    print(record.to_json())
    return 0


def _sweep(args):
    if "{seed}" not in args.out:
        raise SceneError(f"--out must contain {{seed}}, got {args.out!r}")
    scenes = [_scene(args, seed) for seed in args.seeds]  # all validated before any run
    for number, scene in enumerate(scenes, 1):
        out = Path(args.out.replace("{seed}", str(scene.seed)))
        record = run_impact(scene, out.with_suffix(""))
        record.write(out)
        print(json.dumps({"seed": scene.seed, "cor": record.cor, "record": str(out)}))
        print(f"[{number}/{len(scenes)}] seed {scene.seed}: COR {record.cor:.6f} "
              f"({record.wall_seconds:.1f} s)", file=sys.stderr)
    return 0


def run_impact(scene, out_prefix=None, verbose=False):
    """Run `scene` with its model; the same call for A and B."""
    if scene.model == "A":
        from .lammps_driver import run_impact as run_model_a

        return run_model_a(scene, out_prefix, verbose=verbose)
    from .modal import run_impact as run_model_b

    return run_model_b(scene, out_prefix)


def _prepare(args):
    from .lammps_files import write_disk_data, write_wall_table
    from .lattice import build_disk

    Scene(model="A", impact_velocity=0.1, radius=args.radius, wall_decay=args.wall_decay,
          table_points=args.table_points)  # validates the numbers
    args.dir.mkdir(parents=True, exist_ok=True)
    disk = build_disk(args.radius)
    data = args.dir / f"disk_R{args.radius}.data"
    table = args.dir / "wall.table"
    write_disk_data(data, disk)
    write_wall_table(table, args.wall_decay, defaults.WALL_STRENGTH_RATIO * args.wall_decay,
                     args.table_points)
    print(f"wrote {data} ({disk.n_points} points, {len(disk.bonds)} bonds) and {table}")
    print(f"run: lmp -in lammps_inputs/impact_A.lmp -var datafile {data} -var tablefile {table} "
          f"-var a {args.wall_decay:g} -var ntable {args.table_points} -var v 0.1")
    return 0


if __name__ == "__main__":
    sys.exit(main())
