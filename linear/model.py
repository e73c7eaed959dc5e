"""Model L's entry in the model registry: model A's lattice knobs, its own integrator."""

from ..lattice import build_disk
from ..models import Knob
from ..spring_network import LATTICE_ANGLE, RADIUS, SpringNetworkModel, network_result


class LinearLatticeModel(SpringNetworkModel):
    """Model L: model A's network with linearised springs, velocity Verlet in real space."""

    name = "L"
    label = "model L"
    description = "model A's network with linearised springs (sparse velocity Verlet, NumPy/SciPy)"
    knobs = (
        RADIUS,
        LATTICE_ANGLE,
        Knob("wall_sites", "all", "", "all: the wall acts on every site (model A's); rim: on the sites "
             "with fewer than 6 bonds only (model B's wall acts on its rim)", str, choices=("all", "rim")),
    )

    def run(self, scene, verbose=False):
        """Run one impact; raises InstabilityError or ContactNotOverError (no COR then)."""
        from .dynamics import run

        disk = build_disk(scene.radius, float(scene.lattice_angle))
        result, series, final = run(disk, scene)
        settings = {"gap": result["gap"], "wall_sites": int(result["wall_sites"]),
                    "integrator": "velocity Verlet on the linearised network (sparse stiffness matrix)",
                    "wall": "V0 exp(-a y) on every site, shifted to zero at y = 1 d0",
                    "start_height_of_centre": result["start_height"]}
        return network_result(scene, disk, result, series, final, settings,
                              {"wall_sites": "sites", "gap": "d0", "start_height_of_centre": "d0"})


MODEL = LinearLatticeModel()
