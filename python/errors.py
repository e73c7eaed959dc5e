"""Errors a run can end with. None ever comes with a COR."""


class InstabilityError(RuntimeError):
    """The run went unstable: NaN, energy drift beyond its bound, a point through the wall."""


class ContactNotOverError(RuntimeError):
    """The disk was still touching the wall when the step budget ran out."""


class ValidityError(RuntimeError):
    """The run ended, but outside the physics of its model (model L: a triangle turned inside
    out); it reports no COR."""


class ModelError(RuntimeError):
    """The model's engine stopped with an error of its own (a LAMMPS error that is no instability)."""
