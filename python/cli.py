"""The `diskimpact` command line.

    diskimpact impact --model A --radius 20 --velocity 0.1 [--temperature T] [--seed S]
                      [--dt DT] [--out FILE]
    diskimpact prepare --radius 40 --dir DIR     # data file and wall table for the deck

`impact` prints one JSON record and, with --out, writes it there with the time series
beside it. Bad input gets one message on stderr, exit status 2, and nothing written.
"""

import argparse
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
    impact.add_argument("--model", required=True, help="A (LAMMPS lattice) or B (modal continuum)")
    impact.add_argument("--velocity", type=float, required=True, help="impact velocity v/c (> 0)")
    impact.add_argument("--radius", type=int, default=defaults.LATTICE_RADIUS,
                        help="model A disk radius in d0 (default %(default)s: 1459 points)")
    impact.add_argument("--modes", type=int, default=defaults.MODAL_MODES,
                        help="model B mode count (437 or 1189; default %(default)s)")
    impact.add_argument("--temperature", type=float, default=0.0, help="T/T0 (default 0)")
    impact.add_argument("--seed", type=int, default=1, help="seed of the internal motion (default 1)")
    impact.add_argument("--dt", type=float, default=None,
                        help="time step (default: the paper's, 1.6e-3 sqrt(m/kappa) for A, 5e-3 R/c for B)")
    impact.add_argument("--wall-form", default="table", help="model A wall: table (default) or lepton")
    impact.add_argument("--out", type=Path, default=None,
                        help="write the record here (FILE.json); series and final state go beside it")
    impact.add_argument("--verbose", action="store_true", help="show the run's progress on stderr")

    prepare = commands.add_parser("prepare", help="write the model A data file and wall table for the deck")
    prepare.add_argument("--radius", type=int, default=defaults.LATTICE_RADIUS, help="disk radius in d0")
    prepare.add_argument("--wall-decay", type=float, default=defaults.LATTICE_WALL_DECAY, help="a in 1/d0")
    prepare.add_argument("--table-points", type=int, default=defaults.WALL_TABLE_POINTS)
    prepare.add_argument("--dir", type=Path, required=True, help="folder to write into")
    return parser


def main(argv=None):
    try:
        args = build_parser().parse_args(argv)
        if args.command == "impact":
            return _impact(args)
        return _prepare(args)
    except SceneError as error:
        print(f"diskimpact: error: {error}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except (InstabilityError, ContactNotOverError) as error:
        print(f"diskimpact: run failed, no COR reported: {error}", file=sys.stderr)
        return EXIT_RUN_FAILED


def _impact(args):
    scene = Scene(model=args.model, impact_velocity=args.velocity, temperature=args.temperature,
                  seed=args.seed, radius=args.radius, modes=args.modes, dt=args.dt,
                  wall_form=args.wall_form)
    out = args.out
    if out is not None and out.is_dir():
        raise SceneError(f"--out must be a file path, {out} is a folder")
    prefix = out.with_suffix("") if out is not None else None
    record = run_impact(scene, prefix, verbose=args.verbose)
    if out is not None:
        record.write(out)
    print(record.to_json())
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
