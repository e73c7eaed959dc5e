"""What model A and model L share: the spring-network disk as a registered model (its size,
orientation and network knobs, units, labels, cost) and the ImpactResult of one run built
from the time series it sampled, in lattice units (m = kappa = d0 = 1).

The network is the paper's triangular lattice or a random isotropic network (`lattice`,
diskimpact.network.disks); a scene's velocity and temperature are in its own network's c and
m c^2, and its record's times and forces in its own R / c and Y R."""

import numpy as np

from .. import contact
from .. import units as units_
from ..models import Knob, Model, SceneError
from ..oblique import oblique_results, oblique_units
from ..record import Configuration, ImpactResult
from ..trajectory import TrajectorySites
from .lattice import lattice_indices, plastic_measures, triangles
from . import disks, start_gap
from .random_network import MAX_SEED

# The paper's lattice disk (Hayakawa & Kuninaka 2001), in lattice units.
LATTICE_RADIUS = 20                 # d0; 1459 mass points
LATTICE_WALL_DECAY = 100.0          # a, 1/d0
LATTICE_DT = 1.6e-3                 # sqrt(m/kappa); the paper used RK4, models A and L velocity Verlet

RADIUS = Knob("radius", LATTICE_RADIUS, "d0", "disk radius (20: 1459 points)", int, minimum=3,
              maximum=400)
LATTICE_ANGLE = Knob("lattice_angle", 0.0, "degrees", "lattice turned by this angle (0: a bond along the wall)",
                     minimum=-180, maximum=180)
LATTICE = Knob("lattice", "triangular", "", "triangular: the paper's lattice (facets, 6-fold); random: a random "
               "isotropic network (smooth rim; velocities in its own c = 0.991, forces in its own Y R)", str,
               choices=disks.LATTICES)
NETWORK_SEED = Knob("network_seed", 1, "1", "lattice random: the seed of its points (another seed, another network)",
                    int, minimum=1, maximum=MAX_SEED)
NETWORK_KNOBS = (RADIUS, LATTICE_ANGLE, LATTICE, NETWORK_SEED)


def site_count(radius):
    """Sites of the lattice disk of `radius` (d0), counted without building its bonds."""
    return len(lattice_indices(int(radius)))


class SpringNetworkModel(Model):
    """A model of the lattice disk: lengths in d0, time in sqrt(m/kappa), the paper's step and
    wall, its radius as the size knob, velocity Verlet (second order), cost in point-steps."""

    length_unit = "d0"
    time_unit = "sqrt(m / kappa)"
    default_dt = LATTICE_DT
    default_wall_decay = LATTICE_WALL_DECAY
    size_knob = "radius"
    size_quantity = "radius"
    # The wall is cut off 1 d0 above it (the table's range): a >= 10 / d0 keeps the cut below
    # e^-10 of it; a decay length of 1e-4 d0 (a = 1e4 / d0) is a hundred times the paper's wall.
    wall_decay_limits = (10.0, 1e4)

    def wall_strength_unit(self):
        return "kappa d0^2 per mass point"

    def disk_radius(self, params):
        return float(params["radius"])

    def poisson_ratio(self, params):
        return disks.constants(params).poisson

    def curve_label(self, params):
        return f"{self.name} R{params['radius']}" + self._non_default(params)

    def legend_label(self, params):
        return f"{self.label}, R = {params['radius']} d0"

    def convergence_order(self, settings):
        return 2  # velocity Verlet

    def work(self, record):
        return record.settings["n_points"], "point-steps"

    def validate(self, scene):
        """The network's own settings (check_network); then: a thermal disk starts THERMAL_MARGIN sqrt(T) above the wall's reach, or after a free
        run of FREE_RUN_TIME (start_gap): refuse a max_steps that its free run or that approach
        alone would use up, before anything runs."""
        check_network(scene)
        steps = start_gap.free_steps(scene.temperature, scene.dt, scene.sample_every)
        if steps >= scene.max_steps:
            raise SceneError(f"a thermal disk runs free for {steps} steps before it is placed "
                             f"({start_gap.FREE_RUN_TIME:g} sqrt(m/kappa) at dt = {scene.dt:g}), not fewer than "
                             f"max_steps = {scene.max_steps}: raise max_steps or the time step")
        approach = start_gap.approach_steps(scene.temperature, scene.normal_velocity, scene.dt)
        if approach >= scene.max_steps:
            raise SceneError(f"a thermal disk cannot be placed within max_steps = {scene.max_steps}: it starts "
                             f"{start_gap.THERMAL_MARGIN:g} sqrt(T/T0) = "
                             f"{start_gap.THERMAL_MARGIN * scene.temperature ** 0.5:.3g} d0 above the wall's reach "
                             f"(room for its thermal dips), and at v = {scene.impact_velocity!r} c and "
                             f"dt = {scene.dt!r} that approach alone takes {approach:.3g} steps: raise max_steps, "
                             "the velocity or the time step")

    def step_estimate(self, scene):
        """Model's estimate (in the network's own c: divided by c in lattice units) plus a
        thermal disk's free run or its approach through the room left for its thermal dips
        (start_gap; the same in any unit of velocity)."""
        return (super().step_estimate(scene) / disks.constants(scene.to_dict()).sound_speed
                + start_gap.free_steps(scene.temperature, scene.dt, scene.sample_every)
                + start_gap.approach_steps(scene.temperature, scene.normal_velocity, scene.dt))

    def run_work(self, scene):
        """The triangular disk's sites (a random disk of the same R has as many to 2 %, without a build)."""
        return site_count(scene.radius), "points"

    def press(self, settings, loads):
        """The static contact law of the network (diskimpact.network.pressing) with this model's solver."""
        from .pressing import pressings


        return pressings(self.press_disk, settings, loads)

    def press_provenance(self):
        from .pressing import CONTACT_SHARE

        return {"deck_sha256": None, "contact_share": CONTACT_SHARE}

    def press_disk(self, disk, force, wall_decay, wall_strength, scratch):
        """(positions, h (d0), iterations, residual (kappa d0), wall force) of `disk` in equilibrium
        under the total load `force` (kappa d0); each network model solves it its own way."""
        raise NotImplementedError


def check_network(scene):
    """SceneError for network settings that do not go together: a random network has no lattice
    direction to turn (its seed draws another) and no rim of 5-bond sites for wall_sites rim."""
    if scene.lattice != "random":
        return
    if float(scene.lattice_angle) != 0.0:
        raise SceneError(f"model {scene.model}: lattice random has no lattice direction to turn, got lattice_angle "
                         f"{scene.lattice_angle!r} (another network_seed draws another network)")
    if scene.knobs.get("wall_sites", "all") != "all":
        raise SceneError(f"model {scene.model}: wall_sites {scene.wall_sites} picks the triangular lattice's rim "
                         "(its sites with fewer than 6 bonds); lattice random takes wall_sites all")


def network_result(scene, disk, run, series, final_positions, settings, units, versions=None, results=None):
    """The ImpactResult of one run of `disk`.

    run: {cor, steps, drift (final, relative), and for an oblique scene vx_after and
    omega_after, the centre's velocity along the wall and the spin after it in lattice units};
    series: arrays time, ycm, vcm, ymin (heights
    above the wall), force (on the disk from the wall), drift, in lattice units; settings and
    units: the model's own, added to those every network run has; results: the model's own
    measures beside the network's (a target's energy). Times and forces are
    reported in the network's own R / c and Y R (disks.constants).
    """
    radius = disk.radius
    elastic = disks.constants(scene.to_dict())
    if scene.lattice == "random":  # the constants its units come from (the triangular lattice's: docs/units.md)
        settings = {"network_young": elastic.young, "network_poisson": elastic.poisson,
                    "network_density": elastic.density, "network_sound_speed": elastic.sound_speed} | settings
        units = {"network_young": "kappa", "network_poisson": "1", "network_density": "m / d0^2",
                 "network_sound_speed": "d0 sqrt(kappa / m)"} | units
    lattice_contact = contact.contact_time(series["time"], series["force"])
    tris = triangles(disk)
    height_of_centre = series["ycm"] - series["ymin"]
    return ImpactResult(
        cor=run["cor"],
        contact_time=units_.lattice_time_to_reduced(lattice_contact, radius, elastic.sound_speed),
        max_compression=float((disk.centre_height - series["ycm"]).max()) / radius,
        max_force=units_.lattice_force_to_reduced(float(series["force"].max()), radius, elastic.young),
        energy_drift=run["drift"],
        energy_drift_max=float(np.max(np.abs(series["drift"]))),
        steps=run["steps"],
        series={
            "time": units_.lattice_time_to_reduced(series["time"], radius, elastic.sound_speed),
            "compression": (disk.centre_height - series["ycm"]) / radius,
            "indentation": (disk.centre_height - height_of_centre) / radius,
            "rim_gap": series["ymin"] / radius,
            "force": units_.lattice_force_to_reduced(series["force"], radius, elastic.young),
            "velocity": series["vcm"] / disks.lattice_velocity(scene),
            "energy": series["drift"],
        },
        configuration=Configuration(disk.positions, final_positions, disk.bonds, tris, float(radius)),
        settings={"n_points": disk.n_points, "temperature_points": disk.n_points, "n_bonds": int(len(disk.bonds)),
                  "rim_depth": disk.rim_depth, "contact_force_fraction": contact.CONTACT_FORCE_FRACTION}
        | settings,
        results={"contact_time_lattice": lattice_contact} | plastic_measures(disk, final_positions, tris)
        | oblique_results(scene, run["cor"], run.get("vx_after", 0.0) / elastic.sound_speed,
                          run.get("omega_after", 0.0) * radius / elastic.sound_speed) | (results or {}),
        units=oblique_units(scene) | {"rim_depth": "d0", "contact_time_lattice": "sqrt(m / kappa)", "max_bond_strain": "1",
               "shape_residual": "d0", "inverted_triangles": "triangles",
               "contact_force_fraction": "of the peak force"} | units,
        versions=versions or {},
    )


def lattice_trajectory(impact, frames, every):
    """The TrajectorySites of a network run (model A or L) that wrote `frames` frames every
    `every` steps: the lattice's sites at rest and its triangles, from the run's ImpactResult."""
    configuration = impact.configuration
    return TrajectorySites(configuration.initial, configuration.triangles,
                           "the lattice's mass points (triangles: the lattice's own)", frames, every)


def block_trajectory(impact, block, frames, every):
    """The TrajectorySites of a run on a target block: the disk's sites (ids 1 .. n), then the
    block's (diskimpact.network.target), each body's own triangles."""
    configuration = impact.configuration
    n = len(configuration.initial)
    return TrajectorySites(np.vstack((configuration.initial, block.positions)),
                           np.vstack((configuration.triangles, block.triangles() + n)),
                           f"the lattice's mass points: the disk's {n} (ids 1 to {n}), then the target block's "
                           f"{block.n_points} (triangles: each body's own)", frames, every)
