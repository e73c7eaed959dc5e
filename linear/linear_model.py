"""Model L's entry in the model registry: model A's lattice knobs, its own integrators."""

import sys

from ..errors import ValidityError
from ..models import Knob, RunCost, SceneError
from ..network import disks
from ..network.network_model import LATTICE, LATTICE_ANGLE, NETWORK_SEED, RADIUS, SpringNetworkModel, \
    lattice_trajectory, network_result
from ..trajectory import TrajectoryError

FORMS = ("verlet", "modes")
# Where a network of linearised springs stops meaning anything (LinearLatticeModel.check_validity):
# a triangle turned inside out (its springs push along directions the sites have left; at R = 8
# first at T = 0.5 T0, 12 of them, and at 0.99 c, 2), or a bond strained past this in the final
# state (a spring through zero length or past twice its own; 1.37 at T = 0.5 T0). Every run of the
# workflow stays inside: no inverted triangle in 379 paper runs, strains up to 0.74 (T = 0.05 T0).
MAX_BOND_STRAIN = 1.0
# benchmarks/run_cost.py, per form: verlet at R = 4 to 30; modes at R = 8 and 12, windows 6 and 800 d0
COSTS = {"verlet": RunCost(step_seconds=1.1e-4, work_seconds=9.9e-9, memory_base=53e6, memory_per_work=2200),
         "modes": RunCost(step_seconds=0.0, work_seconds=1.7e-9, memory_base=64e6)}   # memory: memory_bytes


class LinearLatticeModel(SpringNetworkModel):
    """Model L: model A's network with linearised springs, in real space or in normal modes."""

    name = "L"
    label = "model L"
    role = "linearised"
    description = "model A's network with linearised springs (sparse velocity Verlet or normal modes, NumPy/SciPy)"
    knobs = (
        RADIUS,
        LATTICE_ANGLE,
        LATTICE,
        NETWORK_SEED,
        Knob("wall_sites", "all", "", "all: the wall acts on every site (model A's); rim: on the sites "
             "with fewer than 6 bonds only (model B's wall acts on its rim)", str, choices=("all", "rim")),
        Knob("rim_gap", "sites", "", "sites: the wall meets each site at its own height; circle: each surface "
             "site (fewer than 6 bonds) at the height of the circle of radius R at its x, the triangular lattice "
             "with a smooth rim (its elasticity without its facets)", str, choices=("sites", "circle")),
        Knob("form", "verlet", "", "verlet: velocity Verlet in real space, sparse (any T, any size); modes: "
             "the network's normal modes, exact free flow and wall kicks on a contact window "
             "(T = 0, lattice angle 0 or 30, R <= 25, wall on every site)", str, choices=FORMS),
        Knob("window", 6.0, "d0", "form modes: the wall acts on the sites within this rest height of the lowest "
             "(a run stops with an error if another site comes within the wall's reach)", minimum=0.5, maximum=800),
    )

    def cost(self, scene):
        return COSTS[scene.form]

    def run_work(self, scene):
        """Verlet: its points; modes: the window's sites times the modes (the wall's kicks
        project onto every mode each step)."""
        if scene.form != "modes":
            return super().run_work(scene)
        rest = disks.disk(scene.to_dict()).positions[:, 1]
        window_sites = int(((rest - rest.min()) <= scene.window).sum())
        return window_sites * (2 * len(rest) - 3), "window site-modes"

    def memory_bytes(self, scene):
        """Verlet: per point; modes: the dense stiffness matrix of the 2N coordinates and its
        eigenvectors, with LAPACK's work space (four 2N x 2N arrays)."""
        if scene.form != "modes":
            return super().memory_bytes(scene)
        coordinates = 2 * super().run_work(scene)[0]
        return COSTS["modes"].memory_base + 4 * 8 * coordinates ** 2

    def trajectory_sites(self, scene):
        return super().run_work(scene)[0]

    def validate(self, scene):
        super().validate(scene)
        if scene.rim_gap == "circle" and scene.lattice != "triangular":
            raise SceneError("model L: rim_gap circle gives the triangular lattice a smooth rim; a random network's "
                             "rim lies on its circle already (rim_gap sites)")
        if scene.form != "modes":
            return
        if scene.rim_gap != "sites":
            raise SceneError("model L, form modes takes rim_gap sites: use form verlet")
        from .normal_modes import MAX_RADIUS

        problems = []
        if scene.temperature > 0:
            problems.append("T = 0 (it leaves out the rotation)")
        if scene.angle > 0:
            problems.append("a head-on impact, angle 0 (it leaves out the translation along the wall)")
        if scene.lattice != "triangular":
            problems.append("the triangular lattice (a random network has no mirror axis)")
        elif float(scene.lattice_angle) % 30 != 0:
            problems.append("a lattice mirror-symmetric about the vertical (lattice angle a multiple of 30)")
        if scene.radius > MAX_RADIUS:
            problems.append(f"R <= {MAX_RADIUS} d0 (a dense eigendecomposition)")
        if scene.wall_sites != "all":
            problems.append("wall_sites all (its contact window is the wall's reach)")
        if problems:
            raise SceneError("model L, form modes needs " + "; ".join(problems) + ": use form verlet")

    def press_disk(self, disk, force, wall_decay, wall_strength, scratch, offsets=None):
        """The linearised network's equilibrium by Newton's method (diskimpact.linear.equilibrium);
        offsets: the heights rim_gap circle adds where the wall meets the sites (pressing.circle_offsets)."""
        from .equilibrium import press

        result = press(disk, force, wall_decay, wall_strength, offsets)
        return (result["positions"], result["compression"], result["iterations"], result["residual"],
                result["wall_force"])

    def run(self, scene, verbose=False, trajectory=None):
        """Run one impact; raises InstabilityError or ContactNotOverError (no COR then).
        trajectory: a TrajectoryRequest, written by the Verlet form (the modal form has none)."""
        if trajectory is not None and scene.form == "modes":
            raise TrajectoryError("model L writes a trajectory in form verlet only (the modal form is the check)")
        disk = disks.disk(scene.to_dict())
        if verbose:
            print(f"model L: R = {scene.radius} d0 ({disk.n_points} points), dt = {scene.dt:g}, "
                  f"v = {scene.impact_velocity:g} c, T = {scene.temperature:g} T0: integrating ({scene.form})",
                  file=sys.stderr)
        if scene.form == "modes":
            from .normal_modes import run

            result, series, final = run(disk, scene, window=float(scene.window))
            integrator = ("normal modes of the linearised network, exact free flow, Strang-split wall kicks "
                          f"on the {result['wall_sites']} sites within {scene.window:g} d0 of the lowest")
            extra = {"modes": int(result["modes"])}
        else:
            from .dynamics import run

            result, series, final = run(disk, scene, trajectory)
            integrator = "velocity Verlet on the linearised network (sparse stiffness matrix)"
            extra = {}
        if verbose:
            print(f"model L: contact over after {result['steps']} steps, COR {result['cor']:.6f}", file=sys.stderr)
        settings = {"gap": result["gap"], "wall_sites": int(result["wall_sites"]), "integrator": integrator,
                    "wall": "V0 exp(-a y) on every site, shifted to zero at y = 1 d0",
                    "start_height_of_centre": result["start_height"]} | extra
        units = {"wall_sites": "sites", "gap": "d0", "start_height_of_centre": "d0", "modes": "modes"}
        if result.get("free_steps"):  # the free-run start (off by default, network.start_gap)
            settings |= {"reach": result["reach"], "excursion": result["excursion"],
                         "free_steps": result["free_steps"], "free_time": result["free_steps"] * scene.dt}
            units |= {"reach": "d0", "excursion": "d0", "free_steps": "steps", "free_time": "sqrt(m / kappa)"}
        impact = network_result(scene, disk, result, series, final, settings, units)
        check_validity(scene, impact.results)
        if trajectory is not None:
            impact.trajectory = lattice_trajectory(impact, result["frames"], trajectory.every)
        return impact


def check_validity(scene, results):
    """ValidityError if the run's final state (results: network_result's plastic measures) lies
    where linearised springs mean nothing: model L refuses its COR there rather than flag it,
    since no study of ours runs there and model A is the model for it."""
    problems = []
    if results["inverted_triangles"] > 0:
        problems.append(f"{results['inverted_triangles']} triangles turned inside out")
    if results["max_bond_strain"] > MAX_BOND_STRAIN:
        problems.append(f"a bond strain of {results['max_bond_strain']:.3g} (beyond {MAX_BOND_STRAIN:g})")
    if problems:
        raise ValidityError(f"model L, v = {scene.impact_velocity!r} c, T = {scene.temperature!r} T0: "
                            f"{' and '.join(problems)} at the end of the run: linearised springs mean nothing "
                            "there (model A is the nonlinear network)")


MODEL = LinearLatticeModel()
