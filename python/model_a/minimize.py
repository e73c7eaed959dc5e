"""Model A pressed quasi-statically onto the wall: its nonlinear springs relaxed by LAMMPS
minimize on lammps_inputs/static_A.lmp (the exact exponential wall, stopped at a force norm of 1e-9 F).

The deck's conjugate gradients find the minimum by energy; on a small disk they can stall
where the energy no longer changes in its last digit (R = 5 at F/(YR) = 1e-3: a force norm of
1.4e-10, 25 times the tolerance, "linesearch alpha is zero" in every restart). Where that
happens, the same LAMMPS instance goes on with `min_modify line forcezero` (a line search on
the force alone) to the same tolerance. A load the deck relaxes is untouched by this.
"""

from pathlib import Path

import numpy as np

from .. import paths
from ..errors import ModelError
from .deck import deck_word, lammps_class
from .deck_files import write_disk_data

STATIC_DECK = paths.deck("static_A.lmp")


def press_disk(disk, force, wall_decay, wall_strength, scratch):
    """Relax `disk` under the total load `force` (kappa d0) with LAMMPS minimize;
    (positions, h (d0), iterations, largest force (kappa d0), wall force (kappa d0))."""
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
        lmp.file(str(STATIC_DECK))
        values = _results(Path(f"{out}.result.txt"))
        if float(values["fnorm"]) > float(values["ftol"]):
            values = _finish_by_force(lmp, Path(f"{out}.final.data"))
        ids = lmp.numpy.extract_atom("id").copy()
        positions = lmp.numpy.extract_atom("x")[:, :2].copy()[np.argsort(ids)]
    except Exception as error:  # the lammps module raises a bare Exception
        raise ModelError(f"LAMMPS failed in {STATIC_DECK.name}: {' '.join(str(error).split())}") from None
    finally:
        lmp.close()
    if float(values["fnorm"]) > float(values["ftol"]):
        raise ModelError(f"{STATIC_DECK.name}: minimize stopped at force norm {float(values['fnorm']):.3g} above its "
                         f"tolerance {float(values['ftol']):.3g} after {values['iterations']} iterations "
                         f"(load {force:g})")
    ycm, ymin = float(values["ycm"]), float(values["ymin"])
    return (positions, disk.rim_depth - (ycm - ymin), int(values["iterations"]), float(values["fmax"]),
            float(values["wall_force"]))


def _results(path):
    """{name: text} of the deck's result file (ycm, ymin, wall_force, fnorm, fmax, ftol, iterations)."""
    return dict(line.split() for line in path.read_text().splitlines() if line.strip())


def _finish_by_force(lmp, final_data):
    """Go on from where the deck's minimize stalled with a force-only line search, to the
    deck's own tolerance; rewrite its final data file; the result file's values, measured again."""
    lmp.commands_list(["min_modify line forcezero",
                       "minimize 0.0 ${target} ${maxiter} $(10*v_maxiter)",
                       f"write_data {deck_word(final_data)} nocoeff nofix"])
    measured = {"ycm": lmp.extract_variable("ycm"), "ymin": lmp.extract_variable("ymin"),
                "wall_force": lmp.extract_variable("fwall"), "fnorm": lmp.get_thermo("fnorm"),
                "fmax": lmp.get_thermo("fmax"), "ftol": lmp.extract_variable("target")}
    return {name: repr(float(value)) for name, value in measured.items()} | {"iterations": str(int(lmp.get_thermo("step")))}
