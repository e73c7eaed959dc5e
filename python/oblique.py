"""What an oblique impact measures beyond the normal COR, the same for every model.

The disk comes in at the angle psi from the wall normal with speed |v|: along the wall (+x) at
v_t = |v| sin(psi), towards it at v_n = |v| cos(psi), without spin. The normal COR is the
record's `cor`, e = v_n' / v_n of the centre of mass. Signs: x along the incoming tangential
motion, the spin w counter-clockwise positive (z out of the plane). The contact point is the
disk's point at -R y-hat from its centre, so its velocity along the wall is v_x + w R.

    tangential_cor    beta = -(v_x' + w' R) / (v_x + w R) = -(v_x' + w' R) / v_t: -1 for a
                      smooth (frictionless) contact, +1 for one that reverses the slip
    spin              w' R / |v| after the impact
    rebound_angle     atan(v_x' / v_n') from the normal, degrees (psi for a frictionless wall at e = 1)
    tangential_after  v_x' / v_t

A head-on impact (psi = 0) has none of these (beta is undefined there), and its record is unchanged.
"""

import math

UNITS = {"tangential_cor": "1", "spin": "|v| / R", "rebound_angle": "degrees", "tangential_after": "v_t"}


def oblique_results(scene, cor, tangential_after, spin_rate):
    """{measure: value} of an oblique run of `scene`: cor its normal COR, tangential_after v_x'
    and spin_rate w' R after the impact, both in c (the model converts from its own units);
    {} for a head-on one."""
    if scene.angle == 0:
        return {}
    v_t = scene.tangential_velocity
    return {"tangential_cor": -(tangential_after + spin_rate) / v_t,
            "spin": spin_rate / scene.impact_velocity,
            "rebound_angle": math.degrees(math.atan2(tangential_after, cor * scene.normal_velocity)),
            "tangential_after": tangential_after / v_t}


def oblique_units(scene):
    return dict(UNITS) if scene.angle else {}


def tilted_plane_cor(angle, head_on_cor, tilt):
    """The normal COR e(psi) of a smooth contact whose plane is tilted by `tilt` (degrees, rising
    along +x, the disk's way): in that plane the normal velocity comes back times the head-on COR
    e0 and the tangential one is kept; projected back onto the wall's normal,

        e = [e0 cos(psi - phi) cos(phi) + sin(psi - phi) sin(phi)] / cos(psi)
          = e0 + (1 + e0) phi tan(psi) + O(phi^2),

    linear in tan(psi) for a small tilt (Louge and Adams' rise), and above 1 once
    phi tan(psi) > (1 - e0) / (1 + e0)."""
    psi, phi = math.radians(angle), math.radians(tilt)
    return (head_on_cor * math.cos(psi - phi) * math.cos(phi) + math.sin(psi - phi) * math.sin(phi)) / math.cos(psi)
