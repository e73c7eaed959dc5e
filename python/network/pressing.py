"""A network disk pressed quasi-statically onto the wall: what models A and L share of the static
contact law (diskimpact.static_law). Lattice units: m = kappa = d0 = 1.

Each load is an equilibrium of the disk under a uniform body force of total F (each site
carries F/N downward, the inertial load of a disk decelerated by the wall) balanced by the wall
V0 exp(-a y), V0 = a/2. The compression h is the rest distance from the centre of mass down to
the lowest site minus the loaded one (the seed's -u_r(R, 0), the centre of mass fixed), so the
wall's own softness is left out.
"""

import tempfile

import numpy as np

from .. import defaults, units
from .lattice import build_disk

CONTACT_SHARE = 1e-3  # a site is in contact while it carries this share of the largest site's wall force


def facet_width(disk):
    """Width (d0) of the disk's lowest row of sites."""
    bottom = disk.positions[disk.positions[:, 1] < disk.positions[:, 1].min() + 1e-9, 0]
    return float(bottom.max() - bottom.min())


def contact(positions, wall_decay):
    """(sites in contact, their width d0) of an equilibrium."""
    y = positions[:, 1]
    push = np.where(y < 1.0, np.exp(-wall_decay * np.minimum(y, 1.0)), 0.0)
    touching = push > CONTACT_SHARE * push.max()
    x = positions[touching, 0]
    return int(touching.sum()), float(x.max() - x.min())


def pressings(press_disk, settings, loads):
    """Per load F/(Y R) the equilibrium's columns of the static law's table, in load order.

    press_disk(disk, force, wall_decay, wall_strength, scratch) -> (positions, h (d0),
    iterations, residual (kappa d0), wall force (kappa d0)) is the model's own solver;
    settings: radius, lattice_angle, wall_decay."""
    radius, angle, wall_decay = settings["radius"], float(settings["lattice_angle"]), settings["wall_decay"]
    disk = build_disk(radius, angle)
    wall_strength = defaults.WALL_STRENGTH_RATIO * wall_decay
    with tempfile.TemporaryDirectory(prefix="diskimpact-static-") as scratch:
        for load in loads:
            force = load * units.LATTICE_YOUNG * radius
            positions, h, iterations, residual, wall_force = press_disk(disk, force, wall_decay, wall_strength,
                                                                        scratch)
            sites, width = contact(positions, wall_decay)
            yield {"radius": radius, "lattice_angle": angle, "wall_decay": wall_decay, "compression": h / radius,
                   "contact_sites": sites, "contact_width": width, "facet_width": facet_width(disk),
                   "iterations": iterations, "residual": residual, "wall_force_error": abs(wall_force / force - 1.0)}
