"""Model A pressed quasi-statically onto the wall: its nonlinear springs relaxed by LAMMPS
minimize on lammps_inputs/static_A.lmp (the exact exponential wall, stopped at a force norm of 1e-9 F)."""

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
        ids = lmp.numpy.extract_atom("id").copy()
        positions = lmp.numpy.extract_atom("x")[:, :2].copy()[np.argsort(ids)]
    except Exception as error:  # the lammps module raises a bare Exception
        raise ModelError(f"LAMMPS failed in {STATIC_DECK.name}: {' '.join(str(error).split())}") from None
    finally:
        lmp.close()
    values = dict(line.split() for line in Path(f"{out}.result.txt").read_text().splitlines() if line.strip())
    if float(values["fnorm"]) > float(values["ftol"]):
        raise ModelError(f"{STATIC_DECK.name}: minimize stopped at force norm {float(values['fnorm']):.3g} above its "
                         f"tolerance {float(values['ftol']):.3g} after {values['iterations']} iterations "
                         f"(load {force:g})")
    ycm, ymin = float(values["ycm"]), float(values["ymin"])
    return (positions, disk.rim_depth - (ycm - ymin), int(values["iterations"]), float(values["fmax"]),
            float(values["wall_force"]))
