"""Model A pressed quasi-statically onto the wall: its nonlinear springs relaxed by LAMMPS
minimize on lammps_inputs/static_A.lmp (the exact exponential wall, stopped at a force norm of 1e-9 F).

From the disk at rest, the deck's conjugate gradients take 1000 to 7600 iterations (R = 40 and
80, F/(YR) = 1e-4 ... 1e-2): the disk's long-wavelength modes are soft, so each decade of the
force norm costs a few hundred. The driver starts closer: Newton steps on the deck's own forces
and energy (-var relax 0, evaluated by `run 0`), each solving the linearised network's
stiffness plus the wall's curvature (diskimpact.network.pressing.ContactSolver, factored once
per disk), from the rigid disk whose bottom row carries the load. The springs' nonlinearity is
all that separates such a step from an exact one, so the force norm falls 3 to 1000 times a
step, to the round-off floor in 5 to 20 steps; then the deck relaxes from there, where minimize
stops after one iteration, on the equilibrium it finds from rest (h the same to 2e-8, the
tolerance's own reach, at R = 8 to 80 up to F/(YR) = 0.04). A disk without a mirror axis (a
random network, a turned lattice) takes the same steps with ContactSolver's other pins. A load
beyond the wall's reach from the rigid start, or Newton's steps short of the deck's tolerance,
is relaxed from rest as before. The start file carries each bond type's coefficients, as the
disk's own data file does (a random network has one type per rest length).

A crushed disk (F/(YR) of 0.05 and more, h/R > 0.1) has more than one equilibrium, and the
start picks one: at R = 8 and 0.1 and at R = 16 and 0.05 the two starts end 3.5 and 5.7 % apart
in h, and a load raised by 10 % a time from 0.01 ends on the rest start's at R = 8, on
Newton's at R = 16.

The deck's conjugate gradients find the minimum by energy; on a small disk they can stall
where the energy no longer changes in its last digit (R = 5 at F/(YR) = 1e-3 from rest: a
force norm of 1.4e-10, 25 times the tolerance, "linesearch alpha is zero" in every restart).
Where that happens, the same LAMMPS instance goes on with `min_modify line forcezero` (a line
search on the force alone) to the same tolerance. A load the deck relaxes is untouched by this.
"""

import math
from pathlib import Path

import numpy as np

from .. import paths
from ..errors import ModelError
from ..network.lattice import static_compression
from ..network.pressing import contact_solver, mirror_symmetric, pinned_sites
from .deck import deck_word, lammps_class
from .deck_files import write_disk_data

STATIC_DECK = paths.deck("static_A.lmp")
STARTS = ("newton", "rest")
NEWTON_SHARE = 1e-2      # Newton's steps go on to this share of the deck's tolerance, or to round-off
MAX_NEWTON_STEPS = 50
WALL_REACH = 1.0         # d0: the deck's wall is cut off (and shifted to zero) here
ENERGY_ROUNDOFF = 1e-13  # relative: a step may raise the energy by this much (its last digits)


def press_disk(disk, force, wall_decay, wall_strength, scratch, start="newton"):
    """Relax `disk` under the total load `force` (kappa d0) with LAMMPS minimize;
    (positions, h (d0), iterations (Newton steps plus minimize's), largest force (kappa d0),
    wall force (kappa d0)). start: "newton" (Newton steps with the linearised network first,
    within the wall's reach) or "rest" (the deck's own start, the disk at rest)."""
    if start not in STARTS:
        raise ValueError(f"start must be one of {', '.join(STARTS)}, got {start!r}")
    datafile = Path(scratch) / "disk.data"
    if not datafile.exists():
        write_disk_data(datafile, disk)
    out = Path(scratch) / "static"
    variables = {"F": repr(force), "a": repr(wall_decay), "V0": repr(wall_strength),
                 "datafile": deck_word(datafile), "wall": "lepton",
                 "resultfile": deck_word(f"{out}.result.txt"), "finaldata": deck_word(f"{out}.final.data")}
    if not mirror_symmetric(disk.positions):   # held upright at its lowest and highest site (pressing.pinned_sites)
        low, high = pinned_sites(disk)
        variables |= {"pinlow": str(low + 1), "pinhigh": str(high + 1)}
    steps = 0
    if start == "newton" and _newton_applies(disk, force, wall_decay, wall_strength):
        startfile = Path(scratch) / "start.data"
        steps, reached = newton_start(disk, force, wall_decay, wall_strength, variables, startfile,
                                      Path(scratch) / "log.newton.lammps")
        if reached:
            variables |= {"datafile": deck_word(startfile), "lift": "0"}
    lmp = _deck_instance(variables, Path(scratch) / "log.lammps")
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
    h = disk.rim_depth - (ycm - ymin) if disk.rest_lengths is None else static_compression(disk, positions, positions[:, 1])
    return (positions, h, steps + int(values["iterations"]), float(values["fmax"]),
            float(values["wall_force"]))


def _deck_instance(variables, log):
    """A LAMMPS instance with the deck's -var settings, logging to `log`; the deck not yet read."""
    args = ["-nocite", "-log", str(log), "-screen", "none"]
    for name, value in variables.items():
        args += ["-var", name, value]
    return lammps_class()(cmdargs=args)


def _rigid_height(disk, force, wall_decay, wall_strength):
    """Height (d0) of the lowest row of the rigid disk whose bottom row alone carries `force`."""
    lowest = disk.positions[:, 1].min()
    bottom = int(np.sum(disk.positions[:, 1] < lowest + 1e-9))
    return math.log(wall_decay * wall_strength * bottom / force) / wall_decay


def _newton_applies(disk, force, wall_decay, wall_strength):
    """Whether Newton's start is taken: the rigid start within the wall's reach."""
    return force > 0 and 0 < _rigid_height(disk, force, wall_decay, wall_strength) < WALL_REACH


def newton_start(disk, force, wall_decay, wall_strength, variables, startfile, log):
    """Take Newton steps on the deck's forces (its -var `variables`, built with -var relax 0)
    from the rigid disk on the wall; write where they stop to `startfile` (a LAMMPS data file);
    (the number of steps, whether the force norm reached the deck's tolerance there).

    Each step solves (K + the wall's curvature) s = f with the linearised network's K; it is
    shortened so that no site goes more than half way to the wall, and halved while the energy
    rises. The steps stop at NEWTON_SHARE of the deck's tolerance, once the force norm no longer
    falls (round-off, or a load so large that the linear springs give no better step), or after
    MAX_NEWTON_STEPS."""
    solver = contact_solver(disk)
    n = disk.n_points
    lift = _rigid_height(disk, force, wall_decay, wall_strength) - disk.positions[:, 1].min()
    positions = disk.positions + np.array([0.0, lift])
    lmp = _deck_instance(variables | {"relax": "0"}, log)
    try:
        lmp.file(str(STATIC_DECK))
        tolerance = lmp.extract_variable("target")
        goal = NEWTON_SHARE * tolerance
        energy, forces = _energy_and_forces(lmp, positions)
        norms = [float(np.linalg.norm(forces))]
        while len(norms) <= MAX_NEWTON_STEPS and norms[-1] > goal and not _stalled(norms):
            step = np.zeros(2 * n)
            step[solver.free] = solver.solve(_wall_curvature(positions[:, 1], wall_decay, wall_strength),
                                             forces.ravel()[solver.free])
            trial = _line_search(lmp, positions, energy, forces, step.reshape(n, 2))
            if trial is None:
                break
            positions, energy, forces = trial
            norms.append(float(np.linalg.norm(forces)))
        _place(lmp, positions)
        lmp.command(f"write_data {deck_word(startfile)} nofix")
    except Exception as error:  # the lammps module raises a bare Exception
        raise ModelError(f"LAMMPS failed in {STATIC_DECK.name} (Newton's start): {' '.join(str(error).split())}") from None
    finally:
        lmp.close()
    return len(norms) - 1, norms[-1] <= tolerance


def _stalled(norms):
    """Whether the force norm has not fallen over the last two steps."""
    return len(norms) > 2 and norms[-1] >= norms[-3]


def _wall_curvature(heights, wall_decay, wall_strength):
    """d2V/dy2 (kappa) of the deck's wall V0 exp(-a y) at each site's height, 0 beyond its reach."""
    return np.where(heights < WALL_REACH, wall_decay ** 2 * wall_strength * np.exp(-wall_decay * heights), 0.0)


def _line_search(lmp, positions, energy, forces, step):
    """(positions, energy, forces) a share of `step` on, its energy no higher than Armijo's
    rule allows (within the energy's round-off), no site more than half way to the wall; None
    if no share down to 1e-6 lowers the energy."""
    down = step[:, 1] < 0
    scale = min(1.0, float(np.min(0.5 * positions[down, 1] / -step[down, 1]))) if down.any() else 1.0
    descent = float(np.sum(forces * step))
    while scale >= 1e-6:
        trial = positions + scale * step
        trial_energy, trial_forces = _energy_and_forces(lmp, trial)
        if trial_energy <= energy - 1e-4 * scale * descent + ENERGY_ROUNDOFF * abs(energy):
            return trial, trial_energy, trial_forces
        scale *= 0.5
    return None


def _place(lmp, positions):
    """Put the deck's atoms at `positions` (N, 2), site k being atom k + 1."""
    ids = lmp.numpy.extract_atom("id")
    lmp.numpy.extract_atom("x")[:, :2] = positions[ids - 1]


def _energy_and_forces(lmp, positions):
    """(energy (kappa d0^2), forces (N, 2) (kappa d0)) of the deck's disk at `positions`: the
    springs, the wall and the load, by `run 0`."""
    _place(lmp, positions)
    lmp.command("run 0 post no")
    ids = lmp.numpy.extract_atom("id")             # LAMMPS may have sorted its atoms
    forces = np.empty_like(positions)
    forces[ids - 1] = lmp.numpy.extract_atom("f")[:, :2]
    return float(lmp.get_thermo("pe")), forces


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
