"""Model L's entry in the model registry: model A's lattice knobs, its own integrator."""

from .. import contact, defaults
from .. import units as units_
from ..lattice import build_disk, plastic_measures, triangles
from ..models import Knob, Model
from ..record import Configuration, ImpactResult


class LinearLatticeModel(Model):
    """Model L: model A's network with linearised springs, velocity Verlet in real space."""

    name = "L"
    label = "model L"
    description = "model A's network with linearised springs (sparse velocity Verlet, NumPy/SciPy)"
    length_unit = "d0"
    time_unit = "sqrt(m / kappa)"
    default_dt = defaults.LATTICE_DT
    default_wall_decay = defaults.LATTICE_WALL_DECAY
    knobs = (
        Knob("radius", defaults.LATTICE_RADIUS, "d0", "disk radius (20: 1459 points)", int, minimum=3,
             maximum=400),
        Knob("lattice_angle", 0.0, "degrees", "lattice turned by this angle (0: a bond along the wall)",
             minimum=-180, maximum=180),
        Knob("wall_sites", "all", "", "all: the wall acts on every site (model A's); rim: on the sites "
             "with fewer than 6 bonds only (model B's wall acts on its rim)", str, choices=("all", "rim")),
    )
    size_knob = "radius"
    size_quantity = "radius"

    def wall_strength_unit(self):
        return "kappa d0^2 per mass point"

    def disk_radius(self, params):
        return float(params["radius"])

    def curve_label(self, params):
        return f"{self.name} R{params['radius']}" + self._non_default(params)

    def legend_label(self, params):
        return f"{self.label}, R = {params['radius']} d0"

    def convergence_order(self, settings):
        return 2  # velocity Verlet

    def work(self, record):
        return record.settings["n_points"], "point-steps"

    def run(self, scene, verbose=False):
        """Run one impact; raises InstabilityError or ContactNotOverError (no COR then)."""
        from .dynamics import run

        disk = build_disk(scene.radius, float(scene.lattice_angle))
        result, series, final = run(disk, scene)
        radius = disk.radius
        lattice_contact = contact.contact_time(series["time"], series["force"])
        tris = triangles(disk)
        return ImpactResult(
            cor=result["cor"],
            contact_time=units_.lattice_time_to_reduced(lattice_contact, radius),
            max_compression=float((disk.rim_depth - series["ycm"]).max()) / radius,
            max_force=units_.lattice_force_to_reduced(float(series["force"].max()), radius),
            energy_drift=result["drift"],
            energy_drift_max=float(abs(series["drift"]).max()),
            steps=result["steps"],
            series={
                "time": units_.lattice_time_to_reduced(series["time"], radius),
                "compression": (disk.rim_depth - series["ycm"]) / radius,
                "indentation": (disk.rim_depth - (series["ycm"] - series["ymin"])) / radius,
                "rim_gap": series["ymin"] / radius,
                "force": units_.lattice_force_to_reduced(series["force"], radius),
                "velocity": series["vcm"] / scene.impact_velocity,
                "energy": series["drift"],
            },
            configuration=Configuration(disk.positions, final, disk.bonds, tris, float(radius)),
            settings={"n_points": disk.n_points, "temperature_points": disk.n_points,
                      "n_bonds": int(len(disk.bonds)), "rim_depth": disk.rim_depth, "gap": result["gap"],
                      "integrator": "velocity Verlet on the linearised network (sparse stiffness matrix)",
                      "wall_sites": int(result["wall_sites"]),
                      "wall": "V0 exp(-a y) on every site, shifted to zero at y = 1 d0",
                      "contact_force_fraction": contact.CONTACT_FORCE_FRACTION,
                      "start_height_of_centre": result["start_height"]},
            results={"contact_time_lattice": lattice_contact} | plastic_measures(disk, final, tris),
            units={"wall_sites": "sites", "rim_depth": "d0", "gap": "d0", "contact_time_lattice": "sqrt(m / kappa)",
                   "max_bond_strain": "1", "shape_residual": "d0", "inverted_triangles": "triangles",
                   "start_height_of_centre": "d0", "contact_force_fraction": "of the peak force"},
        )


MODEL = LinearLatticeModel()
