"""Local strain of a triangulated disk: each triangle's deformation from its rest shape.

For a triangle with rest edges dX (columns X1 - X0, X2 - X0) and current edges dx, the
deformation gradient is F = dx dX^-1 (uniform in the triangle). Its principal stretches
lambda_1 <= lambda_2 are the square roots of the eigenvalues of F^T F (a rigid rotation or
translation leaves them at 1). Reported, all dimensionless:

    principal strains  lambda - 1 (the smaller is the triangle's largest compression: < 0;
                       a bond along that direction shortens by that fraction)
    shear              (lambda_2 - lambda_1) / 2
    area change        det F - 1 (the current area over the rest area, minus 1; below -1
                       the triangle is inverted: a site went through the opposite edge)
    edge strain        |l / l0 - 1| of each edge (for the lattice: its bonds)
"""

import numpy as np


def deformation_gradients(reference, triangles, positions):
    """F, shape (K, 2, 2), of each triangle (K, 3) of sites from `reference` to `positions` (N, 2)."""
    rest = np.asarray(reference, dtype=float)[triangles]
    now = np.asarray(positions, dtype=float)[triangles]
    rest_edges = np.stack((rest[:, 1] - rest[:, 0], rest[:, 2] - rest[:, 0]), axis=2)
    edges = np.stack((now[:, 1] - now[:, 0], now[:, 2] - now[:, 0]), axis=2)
    return edges @ np.linalg.inv(rest_edges)


def triangle_strains(reference, triangles, positions):
    """{name: (K,) array}: min_strain and max_strain (principal), shear, area_change, inverted
    (bool) of each triangle; see the module docstring."""
    f = deformation_gradients(reference, triangles, positions)
    c = np.einsum("kji,kjl->kil", f, f)  # F^T F
    half_trace = 0.5 * (c[:, 0, 0] + c[:, 1, 1])
    spread = np.sqrt(0.25 * (c[:, 0, 0] - c[:, 1, 1]) ** 2 + c[:, 0, 1] ** 2)
    low = np.sqrt(np.maximum(half_trace - spread, 0.0))
    high = np.sqrt(half_trace + spread)
    determinant = f[:, 0, 0] * f[:, 1, 1] - f[:, 0, 1] * f[:, 1, 0]
    return {"min_strain": low - 1.0, "max_strain": high - 1.0, "shear": 0.5 * (high - low),
            "area_change": determinant - 1.0, "inverted": determinant <= 0}


def triangle_edges(triangles):
    """The distinct edges (E, 2) of the triangles, each once, lower index first."""
    pairs = np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]])
    return np.unique(np.sort(pairs, axis=1), axis=0)


def edge_strains(reference, edges, positions):
    """|l / l0 - 1| of each edge (E, 2) from `reference` to `positions`."""
    reference, positions = np.asarray(reference, dtype=float), np.asarray(positions, dtype=float)
    rest = np.linalg.norm(reference[edges[:, 1]] - reference[edges[:, 0]], axis=1)
    now = np.linalg.norm(positions[edges[:, 1]] - positions[edges[:, 0]], axis=1)
    return np.abs(now / rest - 1.0)
