"""The static contact law: h(F) of a lattice disk pressed quasi-statically onto the wall.

    python -m diskimpact.static_contact --model L --radius 40 --loads 1e-4 1e-2 9 --out L_R40.csv

Each point is an equilibrium of the disk under a uniform body force of total F (each site
carries F/N downward, the inertial load of a disk decelerated by the wall) balanced by the
wall V0 exp(-a y). Model L: the linearised network, solved by Newton's method
(diskimpact.linear.static). Model A: the nonlinear springs, relaxed by LAMMPS minimize on
lammps_inputs/static_A.lmp (the exact exponential wall, stopped at a force norm of 1e-9 F). The compression h is the rest distance from the centre of mass
down to the lowest site minus the loaded one (the seed's -u_r(R, 0), the centre of mass
fixed), so the wall's own softness is left out. Every row says h against the seed's 2D Hertz
law and against Gerl and Zippelius' form, and the effective constant C of
h = (F / (pi Y)) [ln(4 pi Y R / F) - C] (Hertz: 1 + ln(1 - sigma^2) = 0.882, Gerl-Zippelius:
1 + sigma = 1.333 at sigma = 1/3).
"""

import argparse
import hashlib
import json
import math
from pathlib import Path
import sys
import tempfile
import time

import numpy as np

from . import defaults, units
from .hertz import gerl_zippelius_compression, hertz_compression
from .lattice import build_disk
from .lammps_files import write_disk_data
from .record import git_commit, software_versions
from .spring_network import RADIUS

DECK = Path(__file__).resolve().parents[1] / "lammps_inputs" / "static_A.lmp"
COLUMNS = ("model", "radius", "lattice_angle", "wall_decay", "load", "compression", "hertz", "gerl_zippelius",
           "deviation_hertz", "deviation_gerl_zippelius", "log_constant", "contact_sites", "contact_width",
           "facet_width", "hertz_contact_width", "iterations", "residual", "wall_force_error", "seconds")
UNITS = {"load": "F/(Y R)", "compression": "h/R", "hertz": "h/R", "gerl_zippelius": "h/R",
         "deviation_hertz": "h / h_Hertz - 1", "deviation_gerl_zippelius": "h / h_GZ - 1",
         "log_constant": "C in h = F/(pi Y) [ln(4 pi Y R/F) - C]", "contact_sites": "sites",
         "contact_width": "d0", "facet_width": "d0", "hertz_contact_width": "d0 (2b of the 2D Hertz contact)",
         "residual": "kappa d0 (largest force imbalance)", "wall_force_error": "|F_wall / F - 1|"}
CONTACT_SHARE = 1e-3  # a site is in contact while it carries this share of the largest site's wall force
HERTZ_CONSTANT = 1.0 + math.log(1.0 - defaults.POISSON_RATIO ** 2)
GERL_ZIPPELIUS_CONSTANT = 1.0 + defaults.POISSON_RATIO


def log_constant(load, compression):
    """C of h = (F/(pi Y)) [ln(4 pi Y R/F) - C], reduced (R = Y = 1)."""
    return math.log(4.0 * math.pi / load) - math.pi * compression / load


def facet_width(disk):
    """Width (d0) of the disk's lowest row of sites."""
    bottom = disk.positions[disk.positions[:, 1] < disk.positions[:, 1].min() + 1e-9, 0]
    return float(bottom.max() - bottom.min())


def _contact(positions, wall_decay, wall_strength):
    """(sites in contact, their width d0) of an equilibrium."""
    y = positions[:, 1]
    push = np.where(y < 1.0, np.exp(-wall_decay * np.minimum(y, 1.0)), 0.0)
    touching = push > CONTACT_SHARE * push.max()
    x = positions[touching, 0]
    return int(touching.sum()), float(x.max() - x.min())


def press_L(disk, force, wall_decay, wall_strength):
    from .linear.static import press

    result = press(disk, force, wall_decay, wall_strength)
    return result["positions"], result["compression"], result["iterations"], result["residual"], result["wall_force"]


def press_A(disk, force, wall_decay, wall_strength, scratch):
    """Relax model A's disk under `force` with LAMMPS minimize; (positions, h, iterations, fmax, wall force)."""
    from .lammps_driver import deck_word, lammps_class

    datafile = Path(scratch) / "disk.data"
    if not datafile.exists():
        write_disk_data(datafile, disk)
    out = Path(scratch) / "static"
    args = ["-nocite", "-log", str(Path(scratch) / "log.lammps"), "-screen", "none"]
    for name, value in {"F": repr(force), "a": repr(wall_decay), "V0": repr(wall_strength),
                        "datafile": deck_word(datafile), "wall": "lepton",
                        "resultfile": deck_word(f"{out}.result.txt"),
                        "finaldata": deck_word(f"{out}.final.data")}.items():
        args += ["-var", name, value]
    lmp = lammps_class()(cmdargs=args)
    try:
        lmp.file(str(DECK))
        ids = lmp.numpy.extract_atom("id").copy()
        positions = lmp.numpy.extract_atom("x")[:, :2].copy()[np.argsort(ids)]
    except Exception as error:  # the lammps module raises a bare Exception
        raise RuntimeError(f"LAMMPS failed in {DECK.name}: {str(error).strip()}") from None
    finally:
        lmp.close()
    values = dict(line.split() for line in Path(f"{out}.result.txt").read_text().splitlines() if line.strip())
    if float(values["fnorm"]) > float(values["ftol"]):
        raise RuntimeError(f"{DECK.name}: minimize stopped at force norm {float(values['fnorm']):.3g} above its "
                           f"tolerance {float(values['ftol']):.3g} after {values['iterations']} iterations (load {force:g})")
    ycm, ymin = float(values["ycm"]), float(values["ymin"])
    return (positions, disk.rim_depth - (ycm - ymin), int(values["iterations"]), float(values["fmax"]),
            float(values["wall_force"]))


def measure(model, radius, loads, lattice_angle=0.0, wall_decay=defaults.LATTICE_WALL_DECAY, progress=None):
    """One row (COLUMNS) per load F/(Y R) of `model` (A or L) at `radius` d0."""
    if model not in ("A", "L"):
        raise ValueError(f"the static contact law is measured for the lattice models A and L, not {model!r}")
    disk = build_disk(radius, lattice_angle)
    wall_strength = wall_decay / 2.0
    rows = []
    with tempfile.TemporaryDirectory(prefix="diskimpact-static-") as scratch:
        for load in loads:
            force = load * units.LATTICE_YOUNG * radius
            start = time.perf_counter()
            if model == "L":
                positions, h, iterations, residual, wall_force = press_L(disk, force, wall_decay, wall_strength)
            else:
                positions, h, iterations, residual, wall_force = press_A(disk, force, wall_decay, wall_strength,
                                                                        scratch)
            seconds = time.perf_counter() - start
            compression = h / radius
            hertz, gz = hertz_compression(load), gerl_zippelius_compression(load)
            sites, width = _contact(positions, wall_decay, wall_strength)
            rows.append({
                "model": model, "radius": radius, "lattice_angle": lattice_angle, "wall_decay": wall_decay,
                "load": load, "compression": compression, "hertz": hertz, "gerl_zippelius": gz,
                "deviation_hertz": compression / hertz - 1.0, "deviation_gerl_zippelius": compression / gz - 1.0,
                "log_constant": log_constant(load, compression), "contact_sites": sites, "contact_width": width,
                "facet_width": facet_width(disk), "hertz_contact_width": 2.0 * radius * math.sqrt(4.0 * load / math.pi),
                "iterations": iterations, "residual": residual, "wall_force_error": abs(wall_force / force - 1.0),
                "seconds": seconds,
            })
            if progress:
                progress(rows[-1])
    return rows


def log_spaced(first, last, count):
    if not (0 < first <= last and count >= 1):
        raise ValueError(f"loads: need 0 < first <= last and count >= 1, got {first}, {last}, {count}")
    return [float(x) for x in np.geomspace(first, last, int(count))]


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m diskimpact.static_contact", description=__doc__.split("\n\n")[0])
    parser.add_argument("--model", choices=("A", "L"), required=True)
    parser.add_argument("--radius", type=int, required=True, help="disk radius, d0")
    parser.add_argument("--loads", type=float, nargs=3, metavar=("FIRST", "LAST", "COUNT"), default=(1e-4, 1e-2, 9),
                        help="F/(Y R), log-spaced (default 1e-4 1e-2 9)")
    parser.add_argument("--out", type=Path, required=True, help="CSV to write (a .json with its provenance beside it)")
    args = parser.parse_args(argv)
    try:
        loads = log_spaced(*args.loads)
        if not RADIUS.minimum <= args.radius <= RADIUS.maximum:
            raise ValueError(f"--radius must lie in [{RADIUS.minimum}, {RADIUS.maximum}] d0, got {args.radius}")
    except ValueError as error:
        parser.exit(2, f"{parser.prog}: error: {error}\n")

    def progress(row):
        print(f"model {row['model']}, R = {row['radius']}: F/(YR) = {row['load']:.3g}, h/R = {row['compression']:.5g} "
              f"(Hertz {row['deviation_hertz']:+.1%}, GZ {row['deviation_gerl_zippelius']:+.1%}), "
              f"{row['contact_sites']} sites in contact, {row['seconds']:.1f} s", file=sys.stderr)

    rows = measure(args.model, args.radius, loads, progress=progress)
    from .analysis.tables import write_csv

    args.out.parent.mkdir(parents=True, exist_ok=True)
    write_csv(args.out, rows, COLUMNS)
    meta = {"model": args.model, "radius": args.radius, "loads": loads, "columns": list(COLUMNS), "units": UNITS,
            "commit": git_commit(), "versions": software_versions(),
            "deck_sha256": hashlib.sha256(DECK.read_bytes()).hexdigest() if args.model == "A" else None,
            "contact_share": CONTACT_SHARE}
    args.out.with_suffix(".json").write_text(json.dumps(meta, indent=1) + "\n")


if __name__ == "__main__":
    main()
