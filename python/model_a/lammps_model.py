"""Model A: run one impact of the lattice disk through the LAMMPS deck lammps_inputs/impact_A.lmp.

The driver writes the data file and the wall table into a scratch folder, runs the deck
in-process through the `lammps` Python module (the same deck a person runs with plain
`lmp`), and turns what the deck wrote into an ImpactResult. MODEL is the registry's entry.
"""

import atexit
import functools
import hashlib
import importlib.metadata
import math
from pathlib import Path
import shutil
import tempfile

from .. import paths
from ..errors import ContactNotOverError
from ..models import Knob, RunCost, SceneError
from ..network import disks
from ..network.network_model import LATTICE, LATTICE_ANGLE, NETWORK_SEED, RADIUS, SpringNetworkModel, \
    block_trajectory, lattice_trajectory, network_result
from ..network.start_gap import gap_for
from ..trajectory import frame_steps
from .deck import deck_variables, read_result, read_series, run_deck
from .deck_files import WALL_TABLE_POINTS, write_disk_data, write_wall_table

DECK = paths.deck("impact_A.lmp")
WALL_FORMS = ("table", "lepton")
TARGETS = ("wall", "block", "held_block")


class LatticeModel(SpringNetworkModel):
    """Model A: the triangular spring-network disk, integrated by LAMMPS (velocity Verlet)."""

    name = "A"
    label = "model A"
    role = "lattice"
    description = "triangular spring-network disk in LAMMPS (lammps_inputs/impact_A.lmp)"
    knobs = (
        RADIUS,
        Knob("wall_form", "table", "", "fix wall/table or the exact exponential (lepton)", str,
             choices=WALL_FORMS),
        Knob("table_points", WALL_TABLE_POINTS, "points", "linear wall table on [0, 1] d0", int,
             minimum=10, maximum=10**7),
        LATTICE_ANGLE,
        LATTICE,
        NETWORK_SEED,
        Knob("bond_quartic", 0.0, "kappa / d0^2", "k_b of the springs V = kappa x^2/2 + k_b x^4/4 in the stretch "
             "x = r - r0 (Kuninaka and Hayakawa's nonlinear springs; 0: harmonic)", minimum=0.0, maximum=1e6),
        Knob("target", "wall", "", "wall: the rigid flat wall; block: a triangular block of the network, its sides "
             "and bottom held (lammps_inputs/impact_target_A.lmp); held_block: the same block with every site held "
             "(the same interface, rigid)", str, choices=TARGETS),
        Knob("target_lattice", "triangular", "", "target block: triangular, or random (the random network's rule, "
             "its own seed target_seed)", str, choices=("triangular", "random")),
        Knob("target_seed", 1, "1", "target block, random: the seed of its points", int, minimum=1, maximum=2**31 - 1),
        Knob("target_width", 8.0, "R", "target block: its width", minimum=2.0, maximum=50.0),
        Knob("target_thickness", 2.0, "R", "target block: its thickness", minimum=0.25, maximum=20.0),
        Knob("target_stiffness", 1.0, "kappa", "target block: its spring constant over the disk's, k_w/k_d",
             minimum=0.01, maximum=100.0),
        Knob("target_decay", 3.0, "1 / d0", "target block: a of the disk-block repulsion V0 exp(-a r) per site "
             "pair, V0 = wall_strength_ratio a (a <= 3 keeps the lattice's surface smooth: "
             "benchmarks/target_surface.py)", minimum=1.0, maximum=10.0),
        Knob("target_absorber", 0.0, "R", "target block: the width of a damped zone inside its held sides and "
             "bottom (0: none), its sites slowed by viscous damping (LAMMPS fix langevin at T = 0, the energy it "
             "takes kept in the balance) to absorb the waves that would come back", minimum=0.0, maximum=10.0),
        Knob("target_absorber_time", 10.0, "sqrt(m / kappa)", "target block, absorber: its damping time "
             "(the damping rate's inverse)", minimum=0.01, maximum=1e6),
    )
    inputs = ("lammps_inputs/impact_A.lmp", "lammps_inputs/impact_target_A.lmp")
    # benchmarks/run_cost.py: R = 4 to 30 at T = 0 (LAMMPS, its wall table, the sampling in Python)
    run_cost = RunCost(step_seconds=6.0e-6, work_seconds=8.0e-8, memory_base=68e6, memory_per_work=1400)

    def calibration_covers(self, name, calibrated, value):
        """A time step calibrated at radius R is taken to hold for larger disks (the bond and wall
        frequencies that limit it do not depend on R); the nearest calibrated radius below is
        used (calibration_distance). On a target block the same holds for the block's size and
        network seed, and a step calibrated at one k_w/k_d for every softer block. This is an assumption, and it failed once: the contact time
        at R = 60 moved by 2e-3 with a step whose R = 20 error was 2e-4, so figure 3's disks have
        their own calibration at R = 40, and the verification rule checks the rest. A step
        calibrated on one random network is taken to hold for every other network_seed."""
        if name == "radius":
            return value >= calibrated
        if name == "network_seed":   # one random network's step for any other: the same bond and wall
            return True              # statistics (an assumption like the radius's; `snakemake verify` checks it)
        if name in ("target_seed", "target_width", "target_thickness"):   # the block's network and size: the
            return True              # step is set by its bonds and the interface, not by how far its edges are
        if name == "target_stiffness":   # a block as stiff or softer: its bonds are no faster than calibrated
            return value <= calibrated * (1 + 1e-12)
        return super().calibration_covers(name, calibrated, value)

    def calibration_distance(self, calibrated, params):
        return params["radius"] - calibrated["radius"]

    press_inputs = ("lammps_inputs/static_A.lmp",)

    def prepared_files(self, settings, folder):
        return [Path(folder) / f"{_disk_name(settings)}.data", Path(folder) / "wall.table"]

    def prepare(self, settings, folder):
        from .deck_files import prepare

        return prepare(settings, *self.prepared_files(settings, folder))

    def press_provenance(self):
        from .minimize import STATIC_DECK

        return super().press_provenance() | {"deck_sha256": hashlib.sha256(STATIC_DECK.read_bytes()).hexdigest()}

    def press(self, settings, loads):
        """The static law of the harmonic network (its deck, static_A.lmp, has no quartic springs)."""
        if float(settings.get("bond_quartic", 0.0)) != 0.0:
            raise SceneError("model A: the static law takes harmonic springs, bond_quartic 0, got "
                             f"{settings['bond_quartic']!r}")
        return super().press(settings, loads)

    def press_disk(self, disk, force, wall_decay, wall_strength, scratch):
        """Nonlinear springs relaxed by LAMMPS minimize (lammps_inputs/static_A.lmp)."""
        from .minimize import press_disk

        return press_disk(disk, force, wall_decay, wall_strength, scratch)

    def plastic(self, results):
        """Inverted lattice triangles: a point went through the opposite bond."""
        return results["inverted_triangles"] > 0

    def run(self, scene, verbose=False, trajectory=None):
        """Run one impact; raises InstabilityError or ContactNotOverError (no COR then).
        trajectory: a TrajectoryRequest, the deck's own dump of every site (see the deck)."""
        if scene.target != "wall":
            return self._run_on_block(scene, verbose, trajectory)
        disk, datafile = _disk_file(scene.radius, float(scene.lattice_angle), scene.lattice, scene.network_seed,
                                    float(scene.bond_quartic))
        tablefile = _table_file(scene.wall_decay, scene.wall_strength, scene.table_points)
        with tempfile.TemporaryDirectory(prefix="diskimpact-A-") as scratch:
            work = Path(scratch)
            prefix = work / "impact"
            variables = deck_variables(scene, datafile, tablefile, prefix, trajectory)
            positions, lammps_version = run_deck(DECK, variables, work / "log.lammps", verbose,
                                                 scene.impact_velocity)
            result = read_result(work / "impact.result.txt")
            series = read_series(work / "impact.series.txt")
        if result["contact_over"] != 1:
            raise ContactNotOverError(
                f"model A, v = {scene.impact_velocity} c: contact not over after {scene.max_steps} steps")
        impact = _impact_result(scene, disk, result, series, positions, lammps_version)
        if trajectory is not None:
            impact.trajectory = lattice_trajectory(impact, len(frame_steps(result["steps"], trajectory.every)),
                                                   trajectory.every)
        return impact


    def _run_on_block(self, scene, verbose, trajectory):
        from .block_run import run_on_block

        disk = disks.disk(scene.to_dict())
        result, series, positions, settings, units, version, block = run_on_block(scene, disk, verbose, trajectory)
        impact = network_result(scene, disk, result, series, positions, settings, units,
                                {"lammps": str(version), "lammps_wheel": importlib.metadata.version("lammps")},
                                results=result.pop("results"))
        if trajectory is not None:
            impact.trajectory = block_trajectory(impact, block, len(frame_steps(result["steps"], trajectory.every)),
                                                 trajectory.every)
        return impact

    def trajectory_sites(self, scene):
        """The disk's sites, and on a target block the block's too (its sites at the lattice's
        density, W H / (sqrt(3)/2), without a build)."""
        sites = super().trajectory_sites(scene)
        if scene.target == "wall":
            return sites
        return sites + int(scene.target_width * scene.target_thickness * scene.radius ** 2 / (math.sqrt(3) / 2))

    def validate(self, scene):
        """The network's checks, and a target block that can hold the impact."""
        super().validate(scene)
        if scene.target == "wall":
            return
        if scene.temperature > 0:
            raise SceneError("model A on a target block takes T = 0 (its start leaves no room for thermal dips yet)")
        if scene.target_width * scene.radius < 2 * scene.radius + 2:
            raise SceneError("the target block must be wider than the disk")
        # the half-width is at most R (sqrt(2 R h) with h <= R/2): a block 1R thick or more without an
        # absorber needs no Hertz estimate (nor scipy)
        contact = contact_half_width(scene) if scene.target_thickness < 1.0 or scene.target_absorber > 0 else 0.0
        if scene.target_absorber > 0 and (2 * scene.target_absorber >= scene.target_width
                                          or scene.target_absorber >= scene.target_thickness - contact):
            raise SceneError(f"the target block's absorber ({scene.target_absorber:g} R) leaves no undamped block "
                             "under the contact: a narrower absorber or a larger block")
        if scene.target_thickness < contact:
            raise SceneError(f"the target block ({scene.target_thickness:g} R thick) is thinner than its contact: "
                             f"at v_n = {scene.normal_velocity:.3g} c the Hertz contact reaches {contact:.3g} R "
                             "(its half-width sqrt(2 R h)): a thicker block (target_thickness)")


def contact_half_width(scene):
    """R: the half-width sqrt(2 R h) of the Hertz contact at the scene's normal speed, h the
    quasistatic compression of the disk's mass (pi in Y = R = c = 1; R/2 beyond the estimate's reach)."""
    from ..hertz import quasistatic_compression

    try:
        compression = quasistatic_compression(scene.normal_velocity, math.pi, disks.constants(scene.to_dict()).poisson)
    except ValueError:   # faster than the 2D Hertz estimate takes
        compression = 0.5
    return math.sqrt(2.0 * compression)


MODEL = LatticeModel()


@functools.cache
def _disk_file(radius, angle, lattice, network_seed, quartic):
    """(LatticeDisk, its data file with springs of quartic coefficient k_b): built and written
    once per process and disk."""
    settings = {"radius": radius, "lattice_angle": angle, "lattice": lattice, "network_seed": network_seed}
    disk = disks.disk(settings)
    path = _input_folder() / f"{_disk_name(settings)}_rot{angle!r}_kb{quartic!r}.data"
    write_disk_data(path, disk, quartic)
    return disk, path


def _disk_name(settings):
    """disk_R20 (the triangular lattice), disk_R20_random7 (the random network of seed 7)."""
    if disks.lattice_of(settings) == "random":
        return f"disk_R{settings['radius']}_random{settings['network_seed']}"
    return f"disk_R{settings['radius']}"


@functools.cache
def _table_file(wall_decay, wall_strength, points):
    """The wall table file, written once per process and wall."""
    path = _input_folder() / f"wall_a{wall_decay!r}_V{wall_strength!r}_N{points}.table"
    write_wall_table(path, wall_decay, wall_strength, points)
    return path


@functools.cache
def _input_folder():
    """A folder for this process's deck inputs, removed when the process ends."""
    folder = Path(tempfile.mkdtemp(prefix="diskimpact-A-inputs-"))
    atexit.register(shutil.rmtree, folder, ignore_errors=True)
    return folder


def _impact_result(scene, disk, result, series, positions, lammps_version):
    if result["free_steps"] > 0:
        start = {"reach": result["reach"], "excursion": result["excursion"], "free_steps": result["free_steps"],
                 "free_time": result["free_steps"] * scene.dt,
                 "contact_over": "v_cm > 0, wall energy below its start level, centre of mass 3 sqrt(T) d0 above "
                                 "its height with the lowest rest site at the reach"}
        start_units = {"reach": "d0", "excursion": "d0", "free_steps": "steps", "free_time": "sqrt(m / kappa)"}
    else:
        start = {"gap_formula": gap_for(disks.lattice_velocity(scene), scene.wall_decay, scene.wall_strength,
                                        scene.gap_tolerance, disks.lattice_temperature(scene)),
                 "contact_over": "v_cm > 0, wall energy below its start level"
                                 + (", centre of mass back at its start height" if scene.temperature > 0 else "")}
        start_units = {"gap_formula": "d0"}
    settings = {
        "gap": result["gap"],
        **start,
        "integrator": "velocity Verlet (LAMMPS fix nve)",
        "deck": DECK.name,
        "deck_sha256": hashlib.sha256(DECK.read_bytes()).hexdigest(),
    }
    return network_result(scene, disk, result, series, positions, settings,
                          {"gap": "d0"} | start_units,
                          {"lammps": str(lammps_version), "lammps_wheel": importlib.metadata.version("lammps")})
