"""Analysis steps the workflow calls: `python -m diskimpact.analysis COMMAND ...`.

    table OUT.csv RECORD.json...            one row per record
    force-series OUT.csv RECORD.json...     force vs compression with Hertz and quasi-static
    theory OUT.csv V...                     contact times of the continuum theories
    summary OUT.json --cor CSV --contact CSV --force CSV
    figure1 COR.csv OUT.png                 (and OUT.pdf)
    figure2 FORCE.csv OUT.png
    figure3 CONTACT.csv THEORY.csv OUT.png
"""

import argparse
import json
from pathlib import Path
import sys

from . import figures, series, summary, tables, theory
from .fits import contact_time_fit


def _table(args):
    rows = tables.RecordTable(args.records).run().results["rows"]
    tables.write_csv(args.out, rows, tables.COLUMNS)


def _force_series(args):
    rows = series.ForceCompression(args.records).run().results["rows"]
    tables.write_csv(args.out, rows, series.COLUMNS)


def _theory(args):
    rows = [{"impact_velocity": v,
             "gerl_zippelius_contact_time": float(theory.gerl_zippelius_contact_time(v)),
             "hertz_contact_time": theory.hertz_contact_time(v),
             "quasistatic_elastic_contact_time": theory.quasistatic_impact(v).contact_time}
            for v in sorted(args.velocities)]
    tables.write_csv(args.out, rows)


def _summary(args):
    result = {
        "figure1": summary.cor_summary(tables.read_csv(args.cor)),
        "figure2": summary.force_summary(tables.read_csv(args.force)),
        "figure3": summary.contact_time_summary(tables.read_csv(args.contact)),
    }
    Path(args.out).write_text(json.dumps(result, indent=2, default=str) + "\n")


def _figure1(args):
    figures.figure_cor_vs_velocity(tables.read_csv(args.table), args.out)


def _figure2(args):
    figures.figure_force_vs_compression(tables.read_csv(args.table), args.out)


def _figure3(args):
    rows = tables.read_csv(args.table)
    fit = contact_time_fit([r["impact_velocity"] for r in rows], [r["contact_time"] for r in rows])
    figures.figure_contact_time(rows, tables.read_csv(args.theory), fit, args.out)


def build_parser():
    parser = argparse.ArgumentParser(prog="python -m diskimpact.analysis", description=__doc__)
    commands = parser.add_subparsers(dest="command", required=True)
    for name, func in (("table", _table), ("force-series", _force_series)):
        p = commands.add_parser(name)
        p.add_argument("out", type=Path)
        p.add_argument("records", nargs="+", type=Path)
        p.set_defaults(func=func)
    p = commands.add_parser("theory")
    p.add_argument("out", type=Path)
    p.add_argument("velocities", nargs="+", type=float)
    p.set_defaults(func=_theory)
    p = commands.add_parser("summary")
    p.add_argument("out", type=Path)
    for name in ("--cor", "--contact", "--force"):
        p.add_argument(name, type=Path, required=True)
    p.set_defaults(func=_summary)
    for name, func, inputs in (("figure1", _figure1, ["table"]), ("figure2", _figure2, ["table"]),
                               ("figure3", _figure3, ["table", "theory"])):
        p = commands.add_parser(name)
        for item in inputs:
            p.add_argument(item, type=Path)
        p.add_argument("out", type=Path)
        p.set_defaults(func=func)
    return parser


def main(argv=None):
    args = build_parser().parse_args(argv)
    args.func(args)
    return 0


if __name__ == "__main__":
    sys.exit(main())
