"""The linearised network: its stiffness matrix (the shared network's, diskimpact.network.springs,
named here for model L's modules) and the spring energy it gives a displacement."""

from ..network.springs import stiffness_matrix  # noqa: F401  (model L's modules import it from here)


def spring_energy(stiffness, displacement):
    """u.K u / 2 of a displacement (N, 2) from the rest lattice."""
    flat = displacement.ravel()
    return 0.5 * float(flat @ (stiffness @ flat))
