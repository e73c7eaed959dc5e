"""Table rows for the analysis' tests, as the `table` command writes them."""


def oblique_rows(tangents, oblique_cors, reference_cors, curve="A R4 target=block"):
    """Rows of the oblique study for one curve: role oblique at each tan(psi), role reference (the
    head-on impact at the same normal speed) at each tan(psi) > 0."""
    rows = []
    for tangent, e, e0 in zip(tangents, oblique_cors, reference_cors):
        rows.append({"model": "A", "curve": curve, "impact_velocity": 0.1, "cor": e, "tag_role": "oblique",
                     "tag_tan_angle": tangent, "tangential_cor": -1.0, "spin": 0.0, "surface_tilt_at_peak_force": 0.0})
        if tangent > 0:
            rows.append({"model": "A", "curve": curve, "impact_velocity": 0.1, "cor": e0, "tag_role": "reference",
                         "tag_tan_angle": tangent})
    return rows
