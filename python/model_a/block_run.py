"""Model A on a deformable target (issue 22): one run of lammps_inputs/impact_target_A.lmp.

The disk and the block (diskimpact.network.target) go into one data file, the disk lifted to
where its interaction with the block is gap_tolerance m v^2/2 per disk site (the flat wall's
start rule, summed); the deck runs them, and what it wrote becomes the run's result dict and
series, as impact_A.lmp's do, plus the block's energy at the end.
"""

import hashlib
import math
from pathlib import Path
import tempfile

import numpy as np

from .. import paths
from ..contact import contact_time
from ..errors import ContactNotOverError
from ..models import SceneError
from ..network import disks
from ..network.target import build_random_target, build_target, start_lift, wave_return_time
from .deck import SERIES_COLUMNS, deck_word, read_result, read_series, run_deck
from .deck_files import target_data_text

DECK = paths.deck("impact_target_A.lmp")
TRUNCATION = 14.0        # the cutoff reaches e^-14 of the push past the contact's heights
SMALLEST_PUSH = 1e-4     # kappa d0: the smallest per-site push whose height the cutoff must clear
HELD = "held_block"      # the target choice whose every site is held: the same interface, rigid


SURFACE_EVERY = 5        # samples between the frames of the block's surface (its tilt)


def read_surface(path):
    """{step: (n, 2) positions of the surface row, left to right} from the deck's dump."""
    frames, lines = {}, Path(path).read_text().splitlines()
    k = 0
    while k < len(lines):
        if lines[k].startswith("ITEM: TIMESTEP"):
            step, count = int(lines[k + 1]), int(lines[k + 3])
            rows = np.array([line.split() for line in lines[k + 9:k + 9 + count]], dtype=float)
            frames[step] = rows[np.argsort(rows[:, 0]), 1:3]
            k += 9 + count
        else:
            k += 1
    return frames


def surface_tilts(frames, series, radius):
    """(the largest |tilt| of a surface bond within R/4 of under the disk's centre over the frames,
    the signed tilt under the centre, between its two nearest bonds', at the frame nearest the peak
    normal force), degrees. A
    bond's tilt is atan of its rise over its run: positive where the surface rises along +x, the
    way an oblique disk moves, so that the contact's normal leans back against it."""
    steps = series["step"].astype(int)
    centre = dict(zip(steps, series["xcm"]))
    peak = int(steps[int(np.argmax(series["force"]))])
    largest, at_peak, nearest = 0.0, 0.0, None
    for step, points in frames.items():
        if step not in centre:
            continue
        middle = 0.5 * (points[1:, 0] + points[:-1, 0])
        angles = np.degrees(np.arctan2(np.diff(points[:, 1]), np.diff(points[:, 0])))
        under = np.abs(middle - centre[step]) <= radius / 4
        if under.any():
            largest = max(largest, float(np.max(np.abs(angles[under]))))
        if nearest is None or abs(step - peak) < abs(nearest - peak):   # interpolated under the centre
            nearest, at_peak = step, float(np.interp(centre[step], middle, angles))
    return largest, at_peak


def interaction_cutoff(decay):
    """d0: the height where one site alone pushes with SMALLEST_PUSH, plus TRUNCATION / a (a cutoff
    nearer corrugates the surface by itself, benchmarks/target_surface.py), plus 1 d0."""
    strength = 0.5 * decay
    return (math.log(decay * strength / SMALLEST_PUSH) + TRUNCATION) / decay + 1.0


def scene_block(scene, radius):
    """The TargetBlock of `scene` (its lattice, size in R and seed; every site held for held_block)."""
    if scene.target_lattice == "random":
        block = build_random_target(scene.target_width * radius, scene.target_thickness * radius, scene.target_seed)
    else:
        block = build_target(scene.target_width * radius, scene.target_thickness * radius)
    if scene.target == HELD:
        block = type(block)(block.width, block.thickness, block.positions, block.bonds, np.ones(block.n_points, bool),
                            block.rest_lengths)
    return block


def run_on_block(scene, disk, verbose=False, trajectory=None):
    """(result dict, series dict, final disk positions, settings, units, LAMMPS version, block) of
    one impact of `scene` on its target block. trajectory: a diskimpact.trajectory.TrajectoryRequest
    (every site, disk then block, in one dump) or None."""
    radius = disk.radius
    block = scene_block(scene, radius)
    decay = scene.target_decay
    strength = scene.wall_strength_ratio * decay
    cutoff = interaction_cutoff(decay)
    v = disks.lattice_velocity(scene)
    vt = disks.lattice_tangential_velocity(scene)
    resting = disk.positions + np.array([0.0, disk.rim_depth])
    lift = start_lift(resting, block.positions, decay, strength, cutoff,
                      scene.gap_tolerance * 0.5 * v * v * disk.n_points)
    # an oblique disk starts upstream, so that it comes down over the block's middle: it reaches the
    # surface after lift / v_n, having slid vt times that
    upstream = -vt * lift / v
    with tempfile.TemporaryDirectory(prefix="diskimpact-A-block-") as scratch:
        work = Path(scratch)
        datafile = work / "disk_and_block.data"
        absorbing = block.absorbing(scene.target_absorber * radius)
        datafile.write_text(target_data_text(disk, lift, block, scene.target_stiffness, float(scene.bond_quartic),
                                             upstream, absorbing))
        prefix = work / "impact"
        surface = block.surface()
        first = disk.n_points + 1
        assert np.array_equal(surface, np.arange(len(surface)))   # build_target lists the surface row first
        edge = 0.5 * block.width - radius   # beyond it the disk hangs over the held columns
        if abs(upstream) >= edge:
            raise SceneError(f"model A on the block: at tan(angle) = {math.tan(math.radians(scene.angle)):.3g} the disk "
                             f"starts {abs(upstream):.3g} d0 upstream, past the block's edge {edge:.3g} d0 away: "
                             "a wider block (target_width)")
        variables = {"edge": repr(edge), "surface": str(SURFACE_EVERY * scene.sample_every), "surfacefirst": str(first),
                     "surfacelast": str(first + len(surface) - 1),
                     "surfacefile": deck_word(f"{prefix}.surface.dump"), "v": repr(float(v)), "vt": repr(float(vt)), "dt": repr(float(scene.dt)), "a": repr(decay),
                     "V0": repr(strength), "cut": repr(cutoff),
                     "bonds": "harmonic" if scene.bond_quartic == 0 else "class2",
                     "datafile": deck_word(datafile), "eps": repr(float(scene.gap_tolerance)),
                     "every": str(scene.sample_every), "maxsteps": str(scene.max_steps),
                     "driftmax": repr(float(scene.energy_drift_bound)),
                     "seriesfile": deck_word(f"{prefix}.series.txt"), "resultfile": deck_word(f"{prefix}.result.txt"),
                     "finaldata": deck_word(f"{prefix}.final.data"),
                     "absorb": repr(float(scene.target_absorber_time)) if absorbing.any() else "0"}
        if trajectory is not None:
            variables |= {"trajectory": str(trajectory.every), "trajectoryfile": deck_word(trajectory.path)}
        positions, version = run_deck(DECK, variables, work / "log.lammps", verbose, scene.impact_velocity)
        result = read_result(f"{prefix}.result.txt")
        series = read_series(f"{prefix}.series.txt", SERIES_COLUMNS + ("xcm", "tangential_force"))
        frames = read_surface(Path(f"{prefix}.surface.dump"))
    if result["contact_over"] != 1:
        raise ContactNotOverError(f"model A, v = {scene.impact_velocity} c: contact with the block not over after "
                                  f"{scene.max_steps} steps")
    kinetic = 0.5 * disk.n_points * (v * v + vt * vt)
    # the block's c_l, its network's (sqrt(9/8) for the triangular lattice), springs k_w/k_d times stiffer
    longitudinal = disks.CONSTANTS[scene.target_lattice].longitudinal_speed * math.sqrt(scene.target_stiffness)
    settings = {"gap": lift, "target_sites": block.n_points, "target_held_sites": int(block.held.sum()),
                "target_absorber_sites": int(absorbing.sum()),
                "target_width_d0": block.width, "target_thickness_d0": block.thickness,
                "interaction": "V0 exp(-a r) between every disk and block site closer than the cutoff, shifted to 0 there",
                "interaction_strength": strength, "interaction_cutoff": cutoff,
                "wave_return_time": wave_return_time(block, longitudinal),
                "contact_over": "v_cm > 0, disk-block energy below gap_tolerance m v^2/2 per disk site",
                "integrator": "velocity Verlet (LAMMPS fix nve)", "deck": DECK.name,
                "deck_sha256": hashlib.sha256(DECK.read_bytes()).hexdigest()}
    units = {"gap": "d0", "target_sites": "sites", "target_held_sites": "sites", "target_absorber_sites": "sites", "target_width_d0": "d0",
             "target_thickness_d0": "d0", "interaction_strength": "kappa d0^2", "interaction_cutoff": "d0",
             "wave_return_time": "sqrt(m / kappa)", "target_energy_after": "initial kinetic energy",
             "interaction_energy_after": "initial kinetic energy", "absorbed_energy_after": "initial kinetic energy",
             "disk_translation_after": "initial kinetic energy",
             "disk_spin_after": "initial kinetic energy", "disk_internal_after": "initial kinetic energy (kinetic "
             "beside the centre's and the spin's, and spring)", "energy_balance": "start energy",
             "max_tangential_force": "Y R",
             "max_surface_tilt": "degrees", "surface_tilt_at_peak_force": "degrees", "waves_returned": "1 if the contact outlasted "
             "the wave return time"}
    contact = contact_time(series["time"], series["force"])
    tilt, tilt_at_peak = surface_tilts(frames, series, radius)
    # where the start's energy went: the disk's motion (its centre's, its spin's, the rest of its
    # kinetic energy), its springs, the block, the interface; their sum against the start is the drift
    mass = float(disk.n_points)
    centre = 0.5 * mass * (result["vx_after"] ** 2 + (result["cor"] * v) ** 2)
    spin = result.pop("disk_spin")
    disk_energy = result.pop("disk_kinetic") + result.pop("disk_bond")
    block_energy, interface = result.pop("block_energy"), result.pop("interaction_energy")
    start, end = result.pop("start_energy"), result.pop("total_energy")
    absorbed = end - (disk_energy + block_energy + interface)   # the absorber's take (the deck adds its tally to etot)
    result["results"] = {"target_energy_after": block_energy / kinetic, "interaction_energy_after": interface / kinetic,
                         "absorbed_energy_after": absorbed / kinetic,
                         "disk_translation_after": centre / kinetic, "disk_spin_after": spin / kinetic,
                         "disk_internal_after": (disk_energy - centre - spin) / kinetic,
                         "energy_balance": (end - start) / start,
                         # a wave from the contact reflected at a held edge came back before it ended
                         "waves_returned": int(contact > settings["wave_return_time"]),
                         "max_tangential_force": float(np.max(np.abs(series["tangential_force"])))
                         / (disks.constants(scene.to_dict()).young * radius),
                         "max_surface_tilt": tilt, "surface_tilt_at_peak_force": tilt_at_peak}
    return result, series, positions, settings, units, version, block
