"""Analysis steps the workflow calls: `python -m diskimpact.analysis COMMAND ...`.

    table OUT.csv RECORD.json...            one row per record
    force-series OUT.csv RECORD.json...     force vs compression with Hertz and quasi-static
    theory OUT.csv V...                     contact times of the continuum theories
    summary OUT.json --cor CSV --contact CSV --force CSV --avb CSV
    figure1 COR.csv OUT.png                 (and OUT.pdf)
    figure2 FORCE.csv OUT.png [--static STATIC.csv]
    static-contact OUT.csv OUT.json STATIC.csv...   the static contact law's runs in one table
    figure3 CONTACT.csv THEORY.csv OUT.png
    critical SWEEP.csv OUT.csv OUT.json --high V... --low V...
    figure4 SWEEP.csv CRITICAL.csv OUT.png
    figure5 CRITICAL.csv CRITICAL.json OUT.png
    figure6 RECORD.json OUT.png             (a record with its .npz and .final.data beside it)
    figure7 A_VS_B.csv OUT.png [--summary SUMMARY.json]
    figure10 RANDOM.csv COR.csv OUT.png --summary OUT.json   the random network disk (beyond the paper)
    smooth-static OUT.csv OUT.json STATIC.csv...   static laws on smooth rims in one table (beyond the paper)
    figure11 SMOOTH.csv FACETED.csv OUT.png  the static law on smooth rims (beyond the paper)
    figure12 OBLIQUE.csv OUT.png --summary OUT.json   oblique impacts (beyond the paper)
    calibration TABLE.csv OUTDIR            figures 8 and 9 (PNG and PDF), stability.csv, speedup.csv,
                                            paired.csv
    trajectory RECORD.json OUT.csv OUT.json per frame of its dump: triangle strains, kinetic energy
                                            by ring, contact width; OUT.json: the run's extremes

Exit status 2, one line on stderr and nothing written, for bad input: two outputs on one path,
an output that is an input or cannot be written (a folder in its way, a folder that is a file,
one it cannot write in; a missing folder is made), an input that is not a file, a bad record, a
bad file beside one or a bad calibration table. Exit 1, one line, if a write fails (a full disk):
each output is written whole or not at all (diskimpact.output_files).
"""

import argparse
import json
from pathlib import Path
import sys

from diskimpact.calibration import CalibrationTableError
from diskimpact.csv_files import TableError, read_csv, write_csv
from diskimpact.output_files import staged, unwritable
from diskimpact.record import RecordError

# Each command imports what it needs when it runs: a workflow job pays for its own imports only
# (matplotlib, scipy.integrate, MDAnalysis take seconds, paid by every one of the profile's jobs).

# The columns each table's readers need as finite numbers in every row (csv_files.read_csv):
# a cut, garbled or emptied table is refused in one line, never drawn.
IMPACTS = ("impact_velocity", "cor")                  # cor_T0.csv, a_vs_b.csv
CONTACTS = IMPACTS + ("contact_time",)                 # contact_time.csv
SAMPLES = IMPACTS + ("temperature", "seed")            # temperature_sweep.csv
FORCES = ("impact_velocity", "time", "compression", "force")   # force_vs_compression.csv
STATIC = ("load", "compression")                        # static laws
CRITICAL = ("temperature",)                             # critical_velocity.csv (v_cr may be NaN: unresolved)


def _table(args):
    from . import tables

    results = tables.RecordTable(args.records).run().results
    write_csv(args.out, results["rows"], results["columns"])


def _force_series(args):
    from . import series

    rows = series.ForceCompression(args.records).run().results["rows"]
    write_csv(args.out, rows, series.COLUMNS)


def _theory(args):
    from . import theory

    rows = [{"impact_velocity": v,
             "gerl_zippelius_contact_time": float(theory.gerl_zippelius_contact_time(v)),
             "hertz_contact_time": theory.hertz_contact_time(v),
             "quasistatic_elastic_contact_time": theory.quasistatic_impact(v).contact_time}
            for v in sorted(args.velocities)]
    write_csv(args.out, rows)


def _summary(args):
    from . import summary

    cor = read_csv(args.cor, IMPACTS)
    result = {
        "figure1": summary.cor_summary(cor),
        "decomposition": summary.decomposition(cor),
        "figure2": summary.force_summary(read_csv(args.force, FORCES)),
        "figure3": summary.contact_time_summary(read_csv(args.contact, CONTACTS)),
        "a_vs_b": summary.a_vs_b_summary(read_csv(args.avb, IMPACTS)),
    }
    _write_json(args.out, result)


def _figure1(args):
    from . import figures

    figures.figure_cor_vs_velocity(read_csv(args.table, IMPACTS), args.out)


def _figure2(args):
    from . import figures

    static_rows = read_csv(args.static, STATIC) if args.static else None
    figures.figure_force_vs_compression(read_csv(args.table, FORCES), args.out, static_rows)


def _static_contact(args):
    from . import static_summary

    rows = [row for path in args.runs for row in read_csv(path, STATIC)]
    write_csv(args.out, rows)
    _write_json(args.summary, static_summary.static_summary(rows))


def _smooth_static(args):
    from . import smooth_static

    rows = [row for path in args.runs for row in read_csv(path, STATIC)]
    columns = list(dict.fromkeys(name for row in rows for name in row))   # a random disk's and a circular rim's own
    write_csv(args.out, rows, columns)
    _write_json(args.summary, smooth_static.smooth_static_summary(rows))


def _figure12(args):
    from . import oblique_impacts

    rows = read_csv(args.table, IMPACTS)
    _write_json(args.summary, oblique_impacts.oblique_summary(rows))
    oblique_impacts.figure_oblique(rows, args.out)


def _figure11(args):
    from . import smooth_static

    smooth_static.figure_smooth_static(read_csv(args.smooth, STATIC), read_csv(args.faceted, STATIC), args.out)


def _figure3(args):
    from . import figures, summary
    from .fits import contact_time_fit

    rows = read_csv(args.table, CONTACTS)
    elastic = [r for r in rows if not summary.is_plastic(r)]
    fit = contact_time_fit([r["impact_velocity"] for r in elastic], [r["contact_time"] for r in elastic])
    figures.figure_contact_time(rows, read_csv(args.theory, ("impact_velocity",)), fit, args.out)


def _figure10(args):
    from . import random_disk

    random_rows, triangular_rows = read_csv(args.random, IMPACTS), read_csv(args.triangular, IMPACTS)
    _write_json(args.summary, random_disk.random_network_summary(random_rows, triangular_rows))
    random_disk.figure_random_network(random_rows, triangular_rows, args.out)


def _critical(args):
    from diskimpact import models

    from . import temperature

    rows = read_csv(args.sweep, SAMPLES)
    table, replicas = temperature.critical_table(rows, args.high)
    write_csv(args.out, table)
    names = temperature.models_in(rows)
    role = {m: models.get(m).role for m in names}   # the keys name each model's role, never the model
    laws = {m: temperature.linear_law(table, replicas, m) for m in names}
    onsets = {m: temperature.plastic_onset(rows, m) for m in names}
    result = {
        "definition": (f"smallest v where the sample-mean COR falls {temperature.critical.MARGIN} "
                       "below the T = 0 curve, interpolated in ln v; 68 % bootstrap interval"),
        "critical_velocity": table,
        **{f"linear_law_{role[m]}": law | {"model": m} for m, law in laws.items() if law is not None},
        **{f"exponent_{role[m]}": temperature.exponent(rows, table, m) for m, law in laws.items()
           if law is not None},
        "super_elastic": temperature.super_elastic_census(rows, args.low),
        "tasaki_limit": temperature.TASAKI_LIMIT,
        "temperature_effect_high_velocity": {m: temperature.temperature_effect(rows, m) for m in names},
        **{f"plastic_fraction_{role[m]}": onset for m, onset in onsets.items() if onset is not None},
        "step_bias_check": temperature.step_bias_check(rows),
    }
    _write_json(args.summary, result)


def _read_json(path):
    """A JSON object the workflow wrote (a summary); TableError if it is none."""
    try:
        value = json.loads(Path(path).read_text(encoding="utf-8"))
    except (UnicodeDecodeError, ValueError) as error:
        raise TableError(f"{path}: not a JSON summary ({_one_line(error)[:100]})") from None
    if not isinstance(value, dict):
        raise TableError(f"{path}: not a JSON object")
    return value


def _write_json(path, value):
    """`value` as indented JSON at `path`, a non-finite number as null, whole or not at all."""
    with staged(path) as temporary:
        temporary.write_text(json.dumps(_finite_or_null(value), indent=2) + "\n")


def _finite_or_null(value):
    """JSON has no NaN: write null for a number that could not be determined."""
    import math

    if isinstance(value, dict):
        return {str(k): _finite_or_null(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_finite_or_null(v) for v in value]
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def _figure4(args):
    from . import figures

    figures.figure_cor_vs_scaled_velocity(read_csv(args.sweep, SAMPLES), read_csv(args.critical, CRITICAL),
                                          args.out)


def _figure5(args):
    from . import figures

    summary_ = _read_json(args.summary)
    fits = {value["model"]: value for key, value in summary_.items() if key.startswith("linear_law_")}
    figures.figure_critical_velocity(read_csv(args.critical, CRITICAL), fits, args.out)


def _figure6(args):
    from diskimpact import models

    from . import figures
    from .configuration import inverted_corners, read_final_configuration

    record, final, initial, triangles, radius = read_final_configuration(args.record)
    p = record.params
    spec = models.get(record.model)
    corners = inverted_corners(final, triangles)
    flipped = record.results.get("inverted_triangles")
    title = (f"{spec.legend_label(p)}, $v$ = {p['impact_velocity']:g} c, "
             f"$T/T_0$ = {p['temperature']:g}, seed {p['seed']}: e = {record.cor:.3f}"
             + (f", {flipped} inverted triangles" if flipped is not None else ""))
    figures.figure_deformed_disk(final, initial, radius, corners, title, args.out,
                                 length_unit=spec.length_unit)


def _figure7(args):
    from . import figures

    decomposition = _read_json(args.summary).get("decomposition") if args.summary else None
    figures.figure_a_vs_b(read_csv(args.table, IMPACTS), args.out, decomposition)


def _calibration(args):
    from . import calibration_figures

    calibration_figures.write_outputs(args.table, args.outdir)


def _trajectory(args):
    from .strain_table import COLUMNS, trajectory_table  # MDAnalysis: loaded for this command only

    rows, summary_ = trajectory_table(args.record)
    write_csv(args.out, rows, COLUMNS)
    _write_json(args.summary, summary_)


def build_parser():
    parser = argparse.ArgumentParser(prog="python -m diskimpact.analysis", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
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
    for name in ("--cor", "--contact", "--force", "--avb"):
        p.add_argument(name, type=Path, required=True)
    p.set_defaults(func=_summary)
    p = commands.add_parser("critical")
    p.add_argument("sweep", type=Path)
    p.add_argument("out", type=Path)
    p.add_argument("summary", type=Path)
    p.add_argument("--high", nargs="+", type=float, required=True, help="velocities for v_cr")
    p.add_argument("--low", nargs="+", type=float, required=True, help="velocities for COR > 1")
    p.set_defaults(func=_critical)
    p = commands.add_parser("static-contact")
    p.add_argument("out", type=Path)
    p.add_argument("summary", type=Path)
    p.add_argument("runs", nargs="+", type=Path)
    p.set_defaults(func=_static_contact)
    p = commands.add_parser("smooth-static")
    p.add_argument("out", type=Path)
    p.add_argument("summary", type=Path)
    p.add_argument("runs", nargs="+", type=Path)
    p.set_defaults(func=_smooth_static)
    p = commands.add_parser("trajectory")
    p.add_argument("record", type=Path)
    p.add_argument("out", type=Path)
    p.add_argument("summary", type=Path)
    p.set_defaults(func=_trajectory)
    p = commands.add_parser("calibration")
    p.add_argument("table", type=Path)
    p.add_argument("outdir", type=Path)
    p.set_defaults(func=_calibration)
    for name, func, inputs in (("figure1", _figure1, ["table"]), ("figure2", _figure2, ["table"]),
                               ("figure3", _figure3, ["table", "theory"]),
                               ("figure4", _figure4, ["sweep", "critical"]),
                               ("figure5", _figure5, ["critical", "summary"]),
                               ("figure6", _figure6, ["record"]),
                               ("figure7", _figure7, ["table"]),
                               ("figure10", _figure10, ["random", "triangular"]),
                               ("figure11", _figure11, ["smooth", "faceted"]),
                               ("figure12", _figure12, ["table"])):
        p = commands.add_parser(name)
        for item in inputs:
            p.add_argument(item, type=Path)
        p.add_argument("out", type=Path)
        if name == "figure2":
            p.add_argument("--static", type=Path, help="the static contact law's table (static-contact)")
        if name == "figure7":
            p.add_argument("--summary", type=Path, help="summary.json: its decomposition A - B = (A - L) + (L - B) against v")
        if name in ("figure10", "figure12"):
            p.add_argument("--summary", type=Path, required=True, help="where its numbers go (JSON)")
        p.set_defaults(func=func)
    return parser


# The arguments a command writes (all others it reads); a figure also writes OUT with .pdf.
OUTPUT_ARGUMENTS = {"critical": ("out", "summary"), "static-contact": ("out", "summary"), "figure10": ("out", "summary"), "figure12": ("out", "summary"), "smooth-static": ("out", "summary"),
                    "trajectory": ("out", "summary"), "calibration": ("outdir",)}


def outputs_and_inputs(args):
    """(the files the command `args` will write, the files it names to read), as given."""
    from diskimpact import paths

    names = OUTPUT_ARGUMENTS.get(args.command, ("out",))
    outputs = [getattr(args, name) for name in names]
    if args.command == "calibration":
        outputs = [args.outdir / name for name in paths.CALIBRATION_OUTPUTS]
    elif args.command.startswith("figure"):
        outputs.append(Path(args.out).with_suffix(".pdf"))
    inputs = []
    for name, value in vars(args).items():
        if name not in names:
            inputs += [v for v in (value if isinstance(value, list) else [value]) if isinstance(v, Path)]
    return outputs, inputs


def check_outputs(args):
    """The one-line reason the command cannot do what it is asked to, or None, before anything is
    read or written: two outputs on one path, an output that is one of its inputs (either would
    lose data), an input that is not a file, an output that cannot be written
    (diskimpact.output_files.unwritable; a folder that does not exist yet is made)."""
    outputs, inputs = outputs_and_inputs(args)
    seen = {}
    for path in outputs:
        key = Path(path).resolve()
        if key in seen:
            return f"two outputs on one path: {seen[key]} and {path}"
        seen[key] = path
    read = {Path(path).resolve(): path for path in inputs}
    clash = next((path for path in outputs if Path(path).resolve() in read), None)
    if clash is not None:
        return f"the output {clash} is one of the inputs: it would be overwritten"
    for path in inputs:
        if not Path(path).is_file():
            return f"the input {path} " + ("is a folder, not a file" if Path(path).is_dir() else "does not exist")
    for path in outputs:
        reason = unwritable(path)
        if reason:
            return f"the output {path}: {reason}"
    return None


def main(argv=None):
    """Run one command: exit 0; 2, one line on stderr, for bad input (arguments, outputs, or an
    input file that is not what it should be: a record, a file beside it, a calibration table),
    nothing written; 1, one line, if writing an output failed (a full disk), the outputs
    there were before kept."""
    args = build_parser().parse_args(argv)
    problem = check_outputs(args)
    if problem:
        print(f"diskimpact.analysis: error: {problem}", file=sys.stderr)
        return 2
    try:
        args.func(args)
    except (RecordError, CalibrationTableError, TableError) as error:
        print(f"diskimpact.analysis: error: {_one_line(error)}", file=sys.stderr)
        return 2
    except OSError as error:
        print(f"diskimpact.analysis: write failed: {_one_line(error)}", file=sys.stderr)
        return 1
    return 0


def _one_line(error):
    return " ".join(str(error).split())


if __name__ == "__main__":
    sys.exit(main())
